// The loop on its own thread and a monitor on this one, as hil-sim runs them: the
// engine on the real periodic loop and clock, the monitor reading snapshots, draining
// the frame mirror and sending commands through the hand-off while the loop runs.
// Also built under ThreadSanitizer (scripts/test, build-tsan), where a data race
// between the two sides fails it.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "engine_rig.hpp"
#include "fixed_queue_bus.hpp"

namespace hil::rt::test {
namespace {

TEST(LoopAndMonitorThreads, SnapshotsFramesAndCommandsCrossIntactAndInOrder) {
  const SimConfig config = load_sim_config(source_dir() / "config" / "hil.yaml");
  const dbc::Database database = dbc::parse_file(config.dbc_file);
  ModelDouble model;
  FixedQueueBus bus;
  auto handoff = std::make_unique<Handoff>();
  handoff->frames.enable(true);
  Engine engine(config, database, model, bus, *handoff);
  constexpr std::uint64_t kTicks = 1500;

  std::atomic<bool> stop{false};
  std::atomic<bool> finished{false};
  std::thread loop_thread([&] {
    MonotonicClock clock;
    LoopConfig loop_config;
    loop_config.period_ns = config.loop.period_ns;
    PeriodicLoop loop(clock, loop_config);
    loop.run(engine, stop, kTicks);
    finished.store(true);
  });

  // The commands, spread over the run; the last friction and one reset must arrive.
  const Command commands[] = {
      {CommandType::kPause, 0, false, 0, 0, 0.0, 0.0},
      {CommandType::kResume, 0, false, 0, 0, 0.0, 0.0},
      {CommandType::kSetRoadFriction, 0, false, 0, 0, 0.5, 0.0},
      {CommandType::kReset, 0, false, 0, 0, 3.0, 0.0},
      {CommandType::kSetRoadFriction, 0, false, 0, 0, 0.3, 0.0},
  };
  std::size_t next_command = 0;
  std::uint64_t snapshots = 0;
  std::uint64_t last_tick = 0;
  std::uint64_t sent_records = 0;
  std::uint64_t other_records = 0;
  FrameRecord record;
  auto next_command_at = std::chrono::steady_clock::now();
  const auto drain = [&] {
    while (handoff->frames.pop(record)) {
      ++(record.direction == FrameDirection::kSent ? sent_records : other_records);
    }
  };
  while (!finished.load()) {
    if (handoff->snapshots.update()) {
      const Snapshot& s = handoff->snapshots.read();
      EXPECT_GE(s.tick, last_tick);
      EXPECT_EQ(s.loop.ticks + s.loop.missed_ticks, s.tick + 1);  // one snapshot, one tick
      last_tick = s.tick;
      ++snapshots;
    }
    drain();
    if (next_command < std::size(commands) && std::chrono::steady_clock::now() >= next_command_at) {
      if (handoff->commands.push(commands[next_command])) ++next_command;
      next_command_at += std::chrono::milliseconds(200);
    }
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  loop_thread.join();
  drain();

  const Snapshot& final_snapshot = engine.snapshot();
  EXPECT_EQ(final_snapshot.loop.ticks + final_snapshot.loop.missed_ticks, kTicks);
  EXPECT_GT(snapshots, 10U);
  ASSERT_EQ(next_command, std::size(commands)) << "the run ended before every command was sent";
  EXPECT_EQ(final_snapshot.commands_applied, std::size(commands));
  EXPECT_EQ(model.resets, 1);
  EXPECT_EQ(model.friction, 0.3);
  // Every frame the engine sent was mirrored or counted as dropped; nothing was received.
  EXPECT_EQ(sent_records + handoff->frames.dropped(), final_snapshot.rx.frames_out);
  EXPECT_EQ(other_records, 0U);
  EXPECT_GT(sent_records, 0U);
}

}  // namespace
}  // namespace hil::rt::test
