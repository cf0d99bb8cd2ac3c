#pragma once
// The loop's notion of time, behind an interface so that tests can drive the
// loop and the engine on a simulated clock in lock-step.
#include <cstdint>

namespace hil::rt {

class Clock {
 public:
  virtual ~Clock() = default;
  virtual std::int64_t now_ns() = 0;  // CLOCK_MONOTONIC (or its simulation)
  // Sleeps until the absolute monotonic time deadline_ns (returns at once if past).
  virtual void sleep_until(std::int64_t deadline_ns) = 0;
  virtual std::int64_t wall_ns() = 0;  // CLOCK_REALTIME: time stamps, command sequences
};

// The real clocks: clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME), EINTR retried
// with the same deadline.
class MonotonicClock final : public Clock {
 public:
  std::int64_t now_ns() override;
  void sleep_until(std::int64_t deadline_ns) override;
  std::int64_t wall_ns() override;
};

// A clock that only moves when slept on: sleep_until() jumps to the deadline plus
// the configured wake-up latency, plus a one-shot stall if one was injected.
class SimulatedClock final : public Clock {
 public:
  explicit SimulatedClock(std::int64_t start_ns = 1'000'000'000) : now_(start_ns) {}
  std::int64_t now_ns() override { return now_; }
  void sleep_until(std::int64_t deadline_ns) override;
  std::int64_t wall_ns() override { return now_; }

  void set_wake_latency_ns(std::int64_t latency_ns) { wake_latency_ = latency_ns; }
  void inject_stall_ns(std::int64_t stall_ns) { pending_stall_ += stall_ns; }
  void advance_ns(std::int64_t ns) { now_ += ns; }  // time spent computing

 private:
  std::int64_t now_;
  std::int64_t wake_latency_ = 0;
  std::int64_t pending_stall_ = 0;
};

}  // namespace hil::rt
