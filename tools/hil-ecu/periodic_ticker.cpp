#include "periodic_ticker.hpp"

#include <cerrno>
#include <ctime>

namespace hil::ecu {

namespace {
constexpr std::int64_t kNsPerS = 1'000'000'000;

timespec to_timespec(std::int64_t ns) {
  return timespec{static_cast<time_t>(ns / kNsPerS), static_cast<long>(ns % kNsPerS)};
}
}  // namespace

std::int64_t monotonic_now_ns() noexcept {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  return static_cast<std::int64_t>(now.tv_sec) * kNsPerS + now.tv_nsec;
}

PeriodicTicker::PeriodicTicker(std::int64_t period_ns, std::int64_t start_ns)
    : period_ns_(period_ns), start_ns_(start_ns), deadline_ns_(start_ns - period_ns) {}

std::int64_t PeriodicTicker::wait() noexcept {
  deadline_ns_ += period_ns_;
  const timespec deadline = to_timespec(deadline_ns_);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &deadline, nullptr) == EINTR) {
  }
  const std::int64_t lateness = monotonic_now_ns() - deadline_ns_;
  if (lateness > max_lateness_ns_) max_lateness_ns_ = lateness;
  if (lateness >= period_ns_) {
    const std::int64_t skipped = lateness / period_ns_;
    missed_ += static_cast<std::uint64_t>(skipped);
    deadline_ns_ += skipped * period_ns_;
  }
  return (deadline_ns_ - start_ns_) / period_ns_;
}

}  // namespace hil::ecu
