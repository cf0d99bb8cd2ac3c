// The loop on a simulated clock: deadlines, the miss policy and the time lock.
#include <gtest/gtest.h>

#include <atomic>
#include <vector>

#include "hil/rt/periodic_loop.hpp"

namespace hil::rt {
namespace {

constexpr std::int64_t kPeriod = 1'000'000;

// Records every tick and can stall the clock before a chosen tick index.
class Recorder : public TickHandler {
 public:
  explicit Recorder(SimulatedClock& clock) : clock_(clock) {}
  TickResult on_tick(const TickContext& context, const LoopStats& stats) override {
    ticks.push_back(context);
    sim_time_ns += static_cast<std::int64_t>(context.periods) * context.period_ns;
    // Simulated time after this tick's step minus elapsed monotonic time since start.
    lead_ns.push_back(sim_time_ns - (clock_.now_ns() - start_ns));
    fault_seen.push_back(stats.fault);
    clock_.advance_ns(compute_ns);
    if (stall_at_executed == ticks.size()) clock_.inject_stall_ns(stall_ns);
    TickResult result;
    result.clear_fault = clear_fault_at == ticks.size();
    return result;
  }
  SimulatedClock& clock_;
  std::int64_t start_ns = 0;
  std::int64_t sim_time_ns = 0;
  std::int64_t compute_ns = 10'000;
  std::size_t stall_at_executed = 0;  // 0: never
  std::int64_t stall_ns = 0;
  std::size_t clear_fault_at = 0;
  std::vector<TickContext> ticks;
  std::vector<std::int64_t> lead_ns;
  std::vector<bool> fault_seen;
};

TEST(PeriodicLoop, OnTimeTicksAdvanceOnePeriodEach) {
  SimulatedClock clock;
  clock.set_wake_latency_ns(3'500);
  Recorder recorder(clock);
  recorder.start_ns = clock.now_ns();
  PeriodicLoop loop(clock, LoopConfig{});
  std::atomic<bool> stop{false};
  loop.run(recorder, stop, 100);
  ASSERT_EQ(recorder.ticks.size(), 100U);
  for (std::size_t i = 0; i < recorder.ticks.size(); ++i) {
    EXPECT_EQ(recorder.ticks[i].tick, i);
    EXPECT_EQ(recorder.ticks[i].periods, 1U);
    EXPECT_EQ(recorder.ticks[i].deadline_ns,
              recorder.start_ns + static_cast<std::int64_t>(i + 1) * kPeriod);
  }
  EXPECT_EQ(loop.stats().ticks, 100U);
  EXPECT_EQ(loop.stats().missed_ticks, 0U);
  // 3.5 us latency lands in the 3 us bin, every time.
  EXPECT_EQ(loop.stats().latency_histogram_us[3], 100U);
  EXPECT_EQ(loop.stats().latency_max_ns, 3'500);
  EXPECT_EQ(loop.stats().compute_max_ns, 10'000);
}

TEST(PeriodicLoop, StallSkipsPastDeadlinesWithoutBurstAndKeepsTimeLock) {
  SimulatedClock clock;
  Recorder recorder(clock);
  recorder.start_ns = clock.now_ns();
  recorder.stall_at_executed = 10;            // after the 10th tick (index 9)
  recorder.stall_ns = 5 * kPeriod + 300'000;  // wakes 5.3 periods late at deadline 10
  PeriodicLoop loop(clock, LoopConfig{});
  std::atomic<bool> stop{false};
  loop.run(recorder, stop, 30);
  // Deadlines 10..14 pass during the stall; the late tick stands for deadline 15.
  ASSERT_EQ(recorder.ticks[10].tick, 15U);
  EXPECT_EQ(recorder.ticks[10].periods, 6U);
  EXPECT_EQ(recorder.ticks[11].tick, 16U);
  EXPECT_EQ(recorder.ticks[11].periods, 1U);
  EXPECT_EQ(loop.stats().missed_ticks, 5U);
  EXPECT_EQ(loop.stats().ticks, 25U);  // 30 deadlines, 5 of them skipped
  // No catch-up burst: after the late tick, the next wake is the next future deadline.
  EXPECT_GT(recorder.ticks[11].wake_ns, recorder.ticks[10].wake_ns + kPeriod / 2);
  // Simulated time leads elapsed time by at most one period, never lags.
  for (const std::int64_t lead : recorder.lead_ns) {
    EXPECT_GT(lead, -kPeriod);
    EXPECT_LE(lead, kPeriod);
  }
  // A 5.3-period stall costs 5.3 periods of latency in the histogram's 5300 us bin.
  EXPECT_EQ(loop.stats().latency_max_ns, 5 * kPeriod + 300'000);
}

TEST(PeriodicLoop, ComputeOverrunCountsMissesAndKeepsTimeLock) {
  SimulatedClock clock;
  Recorder recorder(clock);
  recorder.start_ns = clock.now_ns();
  recorder.compute_ns = 2 * kPeriod + 100'000;  // every tick takes 2.1 periods
  PeriodicLoop loop(clock, LoopConfig{});
  std::atomic<bool> stop{false};
  loop.run(recorder, stop, 31);
  // Tick 0 on time, then each tick wakes 1.1 periods late (relative to the next
  // deadline after the previous tick): 2 deadlines skipped per tick after the first.
  EXPECT_EQ(loop.stats().ticks + loop.stats().missed_ticks, 31U);
  std::uint64_t periods = 0;
  for (const TickContext& t : recorder.ticks) periods += t.periods;
  EXPECT_EQ(periods, 31U);  // simulated time advanced by every deadline, none lost
  // (The run's last tick is clamped to the tick limit, so it is left out.)
  for (std::size_t i = 1; i + 1 < recorder.lead_ns.size(); ++i) {
    EXPECT_GT(recorder.lead_ns[i], -kPeriod);
    EXPECT_LE(recorder.lead_ns[i], kPeriod);
  }
}

TEST(PeriodicLoop, ConsecutiveMissesLatchFaultUntilReset) {
  SimulatedClock clock;
  Recorder recorder(clock);
  recorder.start_ns = clock.now_ns();
  recorder.stall_at_executed = 5;
  recorder.stall_ns = 3 * kPeriod;  // 3 deadlines skipped at once
  recorder.clear_fault_at = 20;
  LoopConfig config;
  config.fault_after_consecutive_misses = 3;
  PeriodicLoop loop(clock, config);
  std::atomic<bool> stop{false};
  loop.run(recorder, stop, 40);
  EXPECT_FALSE(recorder.fault_seen[4]);
  EXPECT_TRUE(recorder.fault_seen[5]);    // the late tick sees the fault
  EXPECT_TRUE(recorder.fault_seen[15]);   // on-time ticks do not clear the latch
  EXPECT_FALSE(recorder.fault_seen[20]);  // cleared by the reset of the 20th tick
  EXPECT_FALSE(loop.stats().fault);
}

TEST(PeriodicLoop, TwoMissesBelowLimitDoNotFault) {
  SimulatedClock clock;
  Recorder recorder(clock);
  recorder.stall_at_executed = 5;
  recorder.stall_ns = 2 * kPeriod;
  LoopConfig config;
  config.fault_after_consecutive_misses = 3;
  PeriodicLoop loop(clock, config);
  std::atomic<bool> stop{false};
  loop.run(recorder, stop, 20);
  EXPECT_EQ(loop.stats().missed_ticks, 2U);
  EXPECT_FALSE(loop.stats().fault);
}

TEST(PeriodicLoop, StopFlagEndsTheLoop) {
  SimulatedClock clock;
  Recorder recorder(clock);
  PeriodicLoop loop(clock, LoopConfig{});
  std::atomic<bool> stop{true};
  loop.run(recorder, stop, 0);
  EXPECT_TRUE(recorder.ticks.empty());
}

TEST(PeriodicLoop, RejectsNonPositivePeriod) {
  SimulatedClock clock;
  LoopConfig config;
  config.period_ns = 0;
  EXPECT_THROW(PeriodicLoop(clock, config), std::invalid_argument);
}

}  // namespace
}  // namespace hil::rt
