// The loop on the real monotonic clock at SCHED_FIFO, next to cyclictest at the
// same priority in the same run. Reports both latency distributions; asserts only
// what holds on a shared VM: simulated time stays locked to the monotonic clock
// (within one period) through any stall, and every missed deadline is counted.
#include <gtest/gtest.h>
#include <time.h>

#include <cstdio>
#include <cstring>
#include <future>
#include <iostream>
#include <sstream>

#include "engine_rig.hpp"
#include "fixed_queue_bus.hpp"
#include "hil/model/vehicle_factory.hpp"
#include "hil/rt/latency_summary.hpp"
#include "hil/rt/periodic_loop.hpp"
#include "hil/rt/realtime_setup.hpp"

namespace hil::rt::test {
namespace {

constexpr int kPriority = 80;
constexpr std::uint64_t kTicks = 20'000;

struct Distribution {
  LatencySummary summary;
  bool valid = false;
};

// cyclictest -h: "NNNNNN CCCCCC" per 1 us bin, then "# Histogram Overflows: N"
// and "# Max Latencies: NNNNN".
Distribution run_cyclictest(std::uint64_t loops) {
  const std::string command = "cyclictest -m -q -p " + std::to_string(kPriority) +
                              " -i 1000 -h 1000 -l " + std::to_string(loops) + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  Distribution d;
  if (pipe == nullptr) return d;
  LoopStats stats;
  char line[256];
  // The bins come first, up to "# Total:"; after it cyclictest lists the cycle numbers of
  // every overflow, lines that fgets may split and that must not be read as bins.
  bool in_bins = true;
  while (std::fgets(line, sizeof(line), pipe) != nullptr) {
    unsigned bin = 0;
    unsigned long count = 0;
    unsigned max_us = 0;
    unsigned long overflows = 0;
    if (std::strncmp(line, "# Total:", 8) == 0) in_bins = false;
    if (in_bins && std::sscanf(line, "%u %lu", &bin, &count) == 2 && bin < kLatencyBins) {
      stats.latency_histogram_us[bin] += static_cast<std::uint32_t>(count);
      stats.ticks += count;
    } else if (std::sscanf(line, "# Histogram Overflows: %lu", &overflows) == 1) {
      stats.latency_histogram_us[kLatencyBins - 1] += static_cast<std::uint32_t>(overflows);
      stats.ticks += overflows;  // like our loop: at or beyond 999 us lands in the last bin
    } else if (std::sscanf(line, "# Max Latencies: %u", &max_us) == 1) {
      stats.latency_max_ns = static_cast<std::int64_t>(max_us) * 1000;
    }
  }
  d.valid = pclose(pipe) == 0 && stats.ticks == loops;
  d.summary = summarize_latency(stats);
  return d;
}

// The engine with the real model, plus the checks of every tick.
class CheckedTick final : public TickHandler {
 public:
  CheckedTick(Engine& engine, const model::VehicleModel& model, PeriodicLoop& loop,
              std::uint64_t tick_limit)
      : engine_(engine), model_(model), loop_(loop), tick_limit_(tick_limit) {}
  TickResult on_tick(const TickContext& context, const LoopStats& stats) override {
    const std::int64_t entered_ns = clock_.now_ns();
    const TickResult result = engine_.on_tick(context, stats);
    check_deadline(context, entered_ns);
    // Model time after this tick's step against the monotonic time of the wake-up. The
    // last tick of a bounded run stands for the last deadline only (the loop clamps its
    // skip there), so a late final wake-up says nothing about the time lock.
    if (context.tick + 1 < tick_limit_) {
      const double elapsed_s = static_cast<double>(context.wake_ns - loop_.start_ns()) * 1e-9;
      const double lead_s = model_.outputs().time_s - elapsed_s;
      worst_lag_s_ = std::min(worst_lag_s_, lead_s);
      worst_lead_s_ = std::max(worst_lead_s_, lead_s);
    }
    if (stall_at_ != 0 && context.tick >= stall_at_ && !stalled_) {
      stalled_ = true;
      const timespec stall{0, stall_ns_};
      nanosleep(&stall, nullptr);  // the tick overruns by many periods
    }
    return result;
  }
  void stall_at(std::uint64_t tick, long ns) {
    stall_at_ = tick;
    stall_ns_ = ns;
  }
  std::uint64_t calls() const { return calls_; }
  std::uint64_t deadlines_without_tick() const { return deadlines_without_tick_; }
  std::uint64_t wrong_deadlines() const { return wrong_deadlines_; }
  std::uint64_t last_tick() const { return last_tick_; }
  double worst_lag_s() const { return worst_lag_s_; }
  double worst_lead_s() const { return worst_lead_s_; }

 private:
  Engine& engine_;
  const model::VehicleModel& model_;
  PeriodicLoop& loop_;
  // Against the clock, not the loop's own counters: each tick stands for the latest
  // deadline already past at its wake-up (none skipped that could still be met, none
  // caught up late), and the deadlines between two ticks are the ones missed.
  void check_deadline(const TickContext& context, std::int64_t entered_ns) {
    const std::int64_t period = context.period_ns;
    const std::int64_t deadline =
        loop_.start_ns() + static_cast<std::int64_t>(context.tick + 1) * period;
    const bool final_tick = context.tick + 1 == tick_limit_;  // clamped: may wake later
    if (context.deadline_ns != deadline || entered_ns < deadline ||
        (!final_tick && context.wake_ns >= deadline + period) ||
        (calls_ > 0 && context.tick <= last_tick_)) {
      ++wrong_deadlines_;
    }
    deadlines_without_tick_ += calls_ == 0 ? context.tick : context.tick - last_tick_ - 1;
    last_tick_ = context.tick;
    ++calls_;
  }

  MonotonicClock clock_;  // its own reading, not the loop's
  std::uint64_t tick_limit_;
  std::uint64_t calls_ = 0;
  std::uint64_t deadlines_without_tick_ = 0;
  std::uint64_t wrong_deadlines_ = 0;
  std::uint64_t last_tick_ = 0;
  double worst_lag_s_ = 0.0;
  double worst_lead_s_ = 0.0;
  std::uint64_t stall_at_ = 0;
  long stall_ns_ = 0;
  bool stalled_ = false;
};

struct LoopRun {
  LoopStats stats;
  std::uint64_t calls = 0;
  std::uint64_t deadlines_without_tick = 0;
  std::uint64_t wrong_deadlines = 0;
  std::uint64_t last_tick = 0;
  double worst_lag_s = 0.0;
  double worst_lead_s = 0.0;
  bool fifo = false;
};

LoopRun run_loop(std::uint64_t ticks, std::uint64_t stall_tick, long stall_ns) {
  // On its own thread: SCHED_FIFO and affinity stay off the test's main thread.
  return std::async(std::launch::async,
                    [=] {
                      SimConfig config = load_sim_config(source_dir() / "config" / "hil.yaml");
                      const dbc::Database database = dbc::parse_file(config.dbc_file);
                      std::unique_ptr<model::VehicleModel> model =
                          model::load_vehicle_model(config.vehicle_file);
                      model->reset(model::InitialCondition{15.0, 0.0});
                      FixedQueueBus bus;
                      auto handoff = std::make_unique<Handoff>();
                      Engine engine(config, database, *model, bus, *handoff);
                      RealtimeOptions options;
                      options.priority = kPriority;
                      LoopRun run;
                      run.fifo = apply_realtime(options).fifo;
                      MonotonicClock clock;
                      LoopConfig loop_config;
                      loop_config.period_ns = config.loop.period_ns;
                      PeriodicLoop loop(clock, loop_config);
                      CheckedTick handler(engine, *model, loop, ticks);
                      if (stall_tick != 0) handler.stall_at(stall_tick, stall_ns);
                      std::atomic<bool> stop{false};
                      loop.run(handler, stop, ticks);
                      run.stats = loop.stats();
                      run.calls = handler.calls();
                      run.deadlines_without_tick = handler.deadlines_without_tick();
                      run.wrong_deadlines = handler.wrong_deadlines();
                      run.last_tick = handler.last_tick();
                      run.worst_lag_s = handler.worst_lag_s();
                      run.worst_lead_s = handler.worst_lead_s();
                      return run;
                    })
      .get();
}

// The loop's counters against what the handler saw of the clock.
void expect_every_deadline_accounted_for(const LoopRun& run, std::uint64_t ticks) {
  EXPECT_EQ(run.wrong_deadlines, 0U);
  EXPECT_EQ(run.last_tick, ticks - 1);
  EXPECT_EQ(run.stats.ticks, run.calls);
  EXPECT_EQ(run.stats.missed_ticks, run.deadlines_without_tick);
}

void print(const char* name, const LatencySummary& s) {
  std::printf("%-12s samples %7llu  p50 %4u us  p99 %4u us  p99.9 %4u us  max %8.1f us\n", name,
              static_cast<unsigned long long>(s.samples), s.p50_us, s.p99_us, s.p999_us, s.max_us);
}

TEST(LoopTiming, NextToCyclictestAtTheSamePriority) {
  auto cyclic = std::async(std::launch::async, [] { return run_cyclictest(kTicks); });
  const LoopRun ours = run_loop(kTicks, 0, 0);
  const Distribution reference = cyclic.get();
  const LatencySummary loop_summary = summarize_latency(ours.stats);
  std::printf("wake-up latency, %llu ticks at 1 ms, SCHED_FIFO %d (%s), both at once:\n",
              static_cast<unsigned long long>(kTicks), kPriority,
              ours.fifo ? "granted" : "NOT granted");
  print("hil-sim loop", loop_summary);
  ASSERT_TRUE(reference.valid) << "cyclictest (rt-tests) did not run";
  print("cyclictest", reference.summary);
  std::printf("ratio loop/cyclictest: p50 %.2f  p99 %.2f  max %.2f\n",
              static_cast<double>(loop_summary.p50_us) / std::max(1U, reference.summary.p50_us),
              static_cast<double>(loop_summary.p99_us) / std::max(1U, reference.summary.p99_us),
              loop_summary.max_us / std::max(1.0, reference.summary.max_us));
  std::printf(
      "misses %llu, compute max %.1f us, model time vs monotonic: lag %.1f us, lead %.1f us\n",
      static_cast<unsigned long long>(ours.stats.missed_ticks),
      static_cast<double>(ours.stats.compute_max_ns) / 1000.0, -ours.worst_lag_s * 1e6,
      ours.worst_lead_s * 1e6);
  // Robust here: every deadline accounted for, and the time lock.
  expect_every_deadline_accounted_for(ours, kTicks);
  EXPECT_GT(ours.worst_lag_s, -1e-3);
  EXPECT_LE(ours.worst_lead_s, 1e-3 + 1e-9);
}

TEST(LoopTiming, StallIsSkippedCountedAndSimulatedTimeStaysLocked) {
  constexpr std::uint64_t kStallTicks = 3000;
  const LoopRun run = run_loop(kStallTicks, 1000, 35'000'000);  // 35 ms stall in tick 1000
  std::printf("35 ms stall: misses %llu, model time vs monotonic: lag %.1f us, lead %.1f us\n",
              static_cast<unsigned long long>(run.stats.missed_ticks), -run.worst_lag_s * 1e6,
              run.worst_lead_s * 1e6);
  EXPECT_GE(run.stats.missed_ticks, 34U);
  expect_every_deadline_accounted_for(run, kStallTicks);
  EXPECT_GT(run.worst_lag_s, -1e-3);
  EXPECT_LE(run.worst_lead_s, 1e-3 + 1e-9);
}

}  // namespace
}  // namespace hil::rt::test
