#include "hil/rt/periodic_loop.hpp"

#include <algorithm>
#include <stdexcept>

namespace hil::rt {

PeriodicLoop::PeriodicLoop(Clock& clock, const LoopConfig& config)
    : clock_(clock), config_(config) {
  if (config_.period_ns <= 0) throw std::invalid_argument("loop period must be positive");
  if (config_.fault_after_consecutive_misses == 0) {
    throw std::invalid_argument("fault_after_consecutive_misses must be at least 1");
  }
}

void PeriodicLoop::record_wake(std::int64_t latency_ns, std::uint64_t skipped) {
  const std::int64_t latency = std::max<std::int64_t>(latency_ns, 0);
  const auto bin =
      std::min<std::size_t>(static_cast<std::size_t>(latency / 1000), kLatencyBins - 1);
  ++stats_.latency_histogram_us[bin];
  if (stats_.ticks == 0 || latency < stats_.latency_min_ns) stats_.latency_min_ns = latency;
  stats_.latency_max_ns = std::max(stats_.latency_max_ns, latency);
  stats_.latency_last_ns = latency;
  ++stats_.ticks;
  if (skipped > 0) {
    stats_.missed_ticks += skipped;
    stats_.consecutive_misses += skipped;
    if (stats_.consecutive_misses >= config_.fault_after_consecutive_misses) stats_.fault = true;
  } else {
    stats_.consecutive_misses = 0;
  }
}

void PeriodicLoop::run(TickHandler& handler, const std::atomic<bool>& stop,
                       std::uint64_t tick_limit) {
  const std::int64_t period = config_.period_ns;
  start_ns_ = clock_.now_ns();
  std::uint64_t tick = 0;
  std::int64_t deadline = start_ns_ + period;
  while (!stop.load(std::memory_order_relaxed) && (tick_limit == 0 || tick < tick_limit)) {
    clock_.sleep_until(deadline);
    const std::int64_t wake = clock_.now_ns();
    const std::int64_t latency = wake - deadline;
    // Deadlines already past when we woke are skipped, not caught up one by one.
    auto skipped = latency >= period ? static_cast<std::uint64_t>(latency / period) : 0U;
    // The last tick of a bounded run stands for the last deadline, not beyond it.
    if (tick_limit != 0) skipped = std::min(skipped, tick_limit - 1 - tick);
    tick += skipped;
    deadline += static_cast<std::int64_t>(skipped) * period;
    record_wake(latency, skipped);

    TickContext context;
    context.tick = tick;
    context.periods = static_cast<std::uint32_t>(std::min<std::uint64_t>(skipped + 1, UINT32_MAX));
    context.deadline_ns = deadline;
    context.wake_ns = wake;
    context.wall_ns = clock_.wall_ns();
    context.period_ns = period;
    const TickResult result = handler.on_tick(context, stats_);
    if (result.clear_fault) {
      stats_.fault = false;
      stats_.consecutive_misses = 0;
    }

    const std::int64_t compute = clock_.now_ns() - wake;
    stats_.compute_last_ns = compute;
    stats_.compute_max_ns = std::max(stats_.compute_max_ns, compute);
    if (2 * compute >= period) ++stats_.compute_over_half_period;
    ++tick;
    deadline += period;
  }
}

}  // namespace hil::rt
