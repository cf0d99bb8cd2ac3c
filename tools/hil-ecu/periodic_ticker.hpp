#pragma once
// Wakes on absolute CLOCK_MONOTONIC deadlines (clock_nanosleep TIMER_ABSTIME, EINTR
// retried with the same deadline), so periods do not drift with the work done in them.
// A wake-up later than a whole period skips to the next future deadline and counts
// the skipped ticks: never a burst of catch-up ticks (and of frames).
#include <cstdint>

namespace hil::ecu {

std::int64_t monotonic_now_ns() noexcept;

class PeriodicTicker {
 public:
  PeriodicTicker(std::int64_t period_ns, std::int64_t start_ns);
  // Sleeps until the next deadline; returns the tick index since the start.
  std::int64_t wait() noexcept;
  std::int64_t deadline_ns() const noexcept { return deadline_ns_; }
  std::uint64_t missed_ticks() const noexcept { return missed_; }
  std::int64_t max_lateness_ns() const noexcept { return max_lateness_ns_; }

 private:
  std::int64_t period_ns_, start_ns_, deadline_ns_;
  std::uint64_t missed_ = 0;
  std::int64_t max_lateness_ns_ = 0;
};

}  // namespace hil::ecu
