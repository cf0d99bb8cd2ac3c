#pragma once
// The fixed-period loop: absolute deadlines, one tick per deadline, and the miss
// policy. A tick that wakes more than a period late skips every deadline already
// past (no catch-up burst) and tells its handler how many periods simulated time
// must advance, so that simulated time stays locked to the monotonic clock.
#include <atomic>
#include <cstdint>

#include "hil/rt/clock.hpp"
#include "hil/rt/snapshot.hpp"

namespace hil::rt {

struct LoopConfig {
  std::int64_t period_ns = 1'000'000;
  // This many deadlines missed in a row latch the fault state (cleared by a reset).
  std::uint32_t fault_after_consecutive_misses = 10;
};

struct TickContext {
  std::uint64_t tick = 0;        // index of the deadline this tick stands for (0 at start)
  std::uint32_t periods = 1;     // periods simulated time advances now: 1 + deadlines skipped
  std::int64_t deadline_ns = 0;  // monotonic time of deadline `tick`
  std::int64_t wake_ns = 0;
  std::int64_t wall_ns = 0;  // CLOCK_REALTIME at wake-up
  std::int64_t period_ns = 0;
};

struct TickResult {
  bool clear_fault = false;  // the handler executed a reset
};

class TickHandler {
 public:
  virtual ~TickHandler() = default;
  virtual TickResult on_tick(const TickContext& context, const LoopStats& stats) = 0;
};

class PeriodicLoop {
 public:
  PeriodicLoop(Clock& clock, const LoopConfig& config);

  // Runs ticks until `stop` is set or the tick index reaches tick_limit (0: no limit).
  // Allocates nothing, locks nothing.
  void run(TickHandler& handler, const std::atomic<bool>& stop, std::uint64_t tick_limit = 0);

  const LoopStats& stats() const { return stats_; }
  const LoopConfig& config() const { return config_; }
  std::int64_t start_ns() const { return start_ns_; }  // deadline of tick 0 minus one period

 private:
  void record_wake(std::int64_t latency_ns, std::uint64_t skipped);

  Clock& clock_;
  LoopConfig config_;
  LoopStats stats_{};
  std::int64_t start_ns_ = 0;
};

}  // namespace hil::rt
