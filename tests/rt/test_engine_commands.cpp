// The engine's commands (what HIL_COMMAND carries) and fallbacks, tick by tick with
// the default hil.yaml: each does what docs/rt.md says, on the tick it arrives.
#include <gtest/gtest.h>

#include <cmath>

#include "engine_rig.hpp"

namespace hil::rt::test {
namespace {

Command command(CommandType type, std::uint32_t message_id = 0, std::uint32_t count = 0) {
  Command c;
  c.type = type;
  c.message_id = message_id;
  c.count = count;
  return c;
}

// The raw counters of the frames the ECU received with `id`, in order.
std::vector<std::uint64_t> counters(const EngineRig& rig, const std::string& message,
                                    const std::string& counter) {
  std::vector<std::uint64_t> out;
  for (const SeenFrame& f : rig.frames_with_id(rig.id_of(message))) {
    out.push_back(static_cast<std::uint64_t>(rig.decode(message, counter, f.frame)));
  }
  return out;
}

TEST(EngineCommands, ResetPutsTheModelAtTheGivenSpeedAndClearsTheFaultLatch) {
  EngineRig rig;
  rig.stats.fault = true;
  rig.ticks(3);
  ASSERT_EQ(rig.snapshot().sim_state, SimState::kFault);
  Command reset = command(CommandType::kReset);
  reset.value = 12.5;
  ASSERT_TRUE(rig.handoff->commands.push(reset));
  rig.tick();  // the loop still hands over its latch; the engine clears it in this tick
  EXPECT_EQ(rig.model.resets, 1);
  EXPECT_EQ(rig.model.out.speed_over_ground_mps, 12.5);
  EXPECT_FALSE(rig.snapshot().loop.fault);
  EXPECT_EQ(rig.snapshot().commands_applied, 1U);
  EXPECT_NE(rig.snapshot().sim_state, SimState::kFault);
}

TEST(EngineCommands, ResetWithoutASpeedUsesTheConfiguredInitialSpeed) {
  SimConfig config = load_sim_config(source_dir() / "config" / "hil.yaml");
  config.initial_speed_mps = 7.0;
  EngineRig rig(config);
  Command reset = command(CommandType::kReset);
  reset.value = std::nan("");
  ASSERT_TRUE(rig.handoff->commands.push(reset));
  rig.tick();
  EXPECT_EQ(rig.model.out.speed_over_ground_mps, 7.0);
}

TEST(EngineCommands, RoadFrictionReachesTheModelAndNonsenseIsRejected) {
  EngineRig rig;
  Command friction = command(CommandType::kSetRoadFriction);
  friction.value = 0.3;
  ASSERT_TRUE(rig.handoff->commands.push(friction));
  rig.tick();
  EXPECT_EQ(rig.model.friction, 0.3);
  for (const double bad : {-0.1, std::nan(""), HUGE_VAL}) {
    friction.value = bad;
    ASSERT_TRUE(rig.handoff->commands.push(friction));
    rig.tick();
    EXPECT_EQ(rig.model.friction, 0.3) << bad;
  }
  EXPECT_EQ(rig.snapshot().commands_applied, 1U);
  EXPECT_EQ(rig.snapshot().commands_rejected, 3U);
}

TEST(EngineCommands, HoldCounterRepeatsTheCounterForCountFramesThenCarriesOn) {
  EngineRig rig;
  rig.ticks(25);  // SIM_WheelSpeeds leaves every 10 ms: counters 0, 1, 2
  ASSERT_TRUE(rig.handoff->commands.push(
      command(CommandType::kFaultHoldCounter, rig.id_of("SIM_WheelSpeeds"), 2)));
  rig.ticks(50);
  const auto c = counters(rig, "SIM_WheelSpeeds", "WheelSpeeds_Counter");
  ASSERT_GE(c.size(), 7U);
  // Frames 3 and 4 hold the counter of frame 2; frame 5 moves on by one.
  EXPECT_EQ(std::vector<std::uint64_t>(c.begin(), c.begin() + 7),
            (std::vector<std::uint64_t>{0, 1, 2, 2, 2, 3, 4}));
}

TEST(EngineCommands, SkipCounterJumpsOnceByCountPlusOne) {
  EngineRig rig;
  rig.ticks(25);
  ASSERT_TRUE(rig.handoff->commands.push(
      command(CommandType::kFaultSkipCounter, rig.id_of("SIM_WheelSpeeds"), 4)));
  rig.ticks(30);
  const auto c = counters(rig, "SIM_WheelSpeeds", "WheelSpeeds_Counter");
  ASSERT_GE(c.size(), 5U);
  EXPECT_EQ(std::vector<std::uint64_t>(c.begin(), c.begin() + 5),
            (std::vector<std::uint64_t>{0, 1, 2, 7, 8}));
}

TEST(EngineCommands, FaultClearEndsAFaultWithoutEnd) {
  EngineRig rig;
  const std::uint32_t status = rig.id_of("SIM_Status");
  ASSERT_TRUE(rig.handoff->commands.push(command(CommandType::kFaultDrop, status, 0)));
  rig.ticks(10);
  EXPECT_EQ(rig.frames_with_id(status).size(), 0U);
  ASSERT_TRUE(rig.handoff->commands.push(command(CommandType::kFaultClear, status)));
  rig.ticks(10);
  EXPECT_EQ(rig.frames_with_id(status).size(), 10U);  // from the tick it arrived
  EXPECT_EQ(rig.snapshot().rx.fault_dropped, 10U);
  // 0 clears every message; a fault the message cannot carry is rejected.
  ASSERT_TRUE(rig.handoff->commands.push(command(CommandType::kFaultClear, 0)));
  ASSERT_TRUE(rig.handoff->commands.push(
      command(CommandType::kFaultCorruptChecksum, status, 1)));  // SIM_Status: counter only
  rig.tick();
  EXPECT_EQ(rig.snapshot().commands_applied, 3U);
  EXPECT_EQ(rig.snapshot().commands_rejected, 1U);
}

TEST(EngineCommands, BrakeReleaseFallsBackToNoBrakeTorque) {
  SimConfig config = load_sim_config(source_dir() / "config" / "hil.yaml");
  config.fallback.brake = BrakeFallback::kRelease;
  EngineRig rig(config);
  EcuMessage& brake = rig.ecu("ECU_BrakeCmd");
  brake.set("BrakeCmd_FL", 600.0);
  rig.ecu_synchronise("ECU_BrakeCmd");
  rig.ecu_send("ECU_BrakeCmd");
  rig.tick();
  ASSERT_EQ(rig.model.last_inputs.brake_torque_Nm[0], 600.0);
  rig.ticks(35);  // 35 ms: not yet in timeout
  EXPECT_EQ(rig.model.last_inputs.brake_torque_Nm[0], 600.0);
  rig.tick();
  EXPECT_EQ(rig.snapshot().rx.inputs_timed_out & 2U, 2U);
  EXPECT_EQ(rig.model.last_inputs.brake_torque_Nm[0], 0.0);
}

TEST(EngineCommands, RemoteFramesAndNonInputMessagesAreIgnoredNotRejected) {
  EngineRig rig;
  can::Frame remote;
  remote.id = rig.id_of("ECU_TorqueCmd");
  remote.rtr = true;
  remote.len = 8;
  rig.ecu_send(remote);
  can::Frame not_an_input;
  not_an_input.id = rig.id_of("SIM_Status");  // a DBC message the simulator sends itself
  not_an_input.len = 8;
  rig.ecu_send(not_an_input);
  rig.tick();
  EXPECT_EQ(rig.snapshot().rx.ignored, 2U);
  EXPECT_EQ(rig.snapshot().rx.rejected(), 0U);
  EXPECT_EQ(rig.snapshot().rx.sync_held, 0U);  // the remote frame did not reach E2E
}

TEST(EngineCommands, AFloodIsTakenAtMost1024FramesPerTick) {
  EngineRig rig;
  can::Frame unknown;
  unknown.id = 0x7AB;
  unknown.len = 8;
  for (int i = 0; i < 2500; ++i) rig.ecu_send(unknown);
  rig.tick();
  EXPECT_EQ(rig.snapshot().rx.frames_in, 1024U);
  rig.tick();
  EXPECT_EQ(rig.snapshot().rx.frames_in, 2048U);
  rig.tick();
  EXPECT_EQ(rig.snapshot().rx.frames_in, 2500U);
  EXPECT_EQ(rig.snapshot().rx.unknown_id, 2500U);
  EXPECT_EQ(rig.sim_bus->counters().rx_dropped_by_kernel, 0U);
}

}  // namespace
}  // namespace hil::rt::test
