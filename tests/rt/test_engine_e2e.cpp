// The engine's E2E receive path over time, in lock-step with the default hil.yaml:
// a sender stuck on one frame, the jitter a timeout tolerates, resynchronisation after
// silence, and what SIM_Status shows while several things are wrong at once.
#include <gtest/gtest.h>

#include "engine_rig.hpp"

namespace hil::rt::test {
namespace {

// ECU_TorqueCmd as an independent ECU client (python-can, written from the DBC alone)
// sent it: 300 Nm on both rear wheels, counter 2, CRC-8 SAE J1850 0xCF.
can::Frame independent_torque_frame() {
  can::Frame f;
  f.id = 0x100;
  f.len = 8;
  const std::uint8_t bytes[8] = {0x00, 0x00, 0x00, 0x60, 0x09, 0x2C, 0x21, 0xCF};
  std::copy(std::begin(bytes), std::end(bytes), f.data.begin());
  return f;
}

bool any_drive_torque(const model::VehicleInputs& in) {
  for (const double t : in.drive_torque_Nm) {
    if (t != 0.0) return true;
  }
  return false;
}

void set_torques(EcuMessage& m, double torque) {
  for (const char* s : {"TorqueCmd_FL", "TorqueCmd_FR", "TorqueCmd_RL", "TorqueCmd_RR"})
    m.set(s, torque);
}

TEST(EngineE2e, TheIndependentClientsFrameDecodesAsItMeant) {
  EngineRig rig;
  const can::Frame f = independent_torque_frame();
  EXPECT_EQ(rig.decode("ECU_TorqueCmd", "TorqueCmd_RL", f), 300.0);
  EXPECT_EQ(rig.decode("ECU_TorqueCmd", "TorqueCmd_RR", f), 300.0);
  EXPECT_EQ(rig.decode("ECU_TorqueCmd", "TorqueCmd_FL", f), 0.0);
  EXPECT_EQ(rig.decode("ECU_TorqueCmd", "TorqueCmd_Counter", f), 2.0);
}

TEST(EngineE2e, AStuckSenderNeverDrivesTheCarInTwoSeconds) {
  EngineRig rig;
  const can::Frame stuck = independent_torque_frame();
  std::size_t driven_ticks = 0;
  for (int tick = 0; tick < 2000; ++tick) {
    if (tick % 10 == 0) rig.ecu_send(stuck);
    rig.tick();
    if (any_drive_torque(rig.model.last_inputs)) ++driven_ticks;
  }
  EXPECT_EQ(driven_ticks, 0U);
  const RxStats& rx = rig.snapshot().rx;
  EXPECT_EQ(rx.frames_in, 200U);
  // The checksum is right: the first frame synchronises, every other one repeats it.
  EXPECT_EQ(rx.checksum_errors, 0U);
  EXPECT_EQ(rx.sync_held, 1U);
  EXPECT_EQ(rx.counter_errors, 199U);
  EXPECT_EQ(rx.inputs_timed_out & 1U, 1U);  // never out of the initial timeout
}

TEST(EngineE2e, ASenderThatGetsStuckIsCutOffAndStaysCutOff) {
  EngineRig rig;
  EcuMessage& torque = rig.ecu("ECU_TorqueCmd");
  set_torques(torque, 300.0);
  for (int tick = 0; tick < 100; ++tick) {
    if (tick % 10 == 0) rig.ecu_send("ECU_TorqueCmd");
    rig.tick();
  }
  ASSERT_EQ(rig.model.last_inputs.drive_torque_Nm[2], 300.0);
  const can::Frame last = torque.frame();  // a good frame, then the same one for 2 s
  rig.ecu_send(last);
  rig.tick();
  const std::uint64_t last_accepted_tick = rig.next_tick - 1;
  std::size_t driven_after_timeout = 0;
  std::uint64_t timed_out_tick = 0;
  for (int tick = 1; tick < 2000; ++tick) {
    if (tick % 10 == 0) rig.ecu_send(last);
    rig.tick();
    const bool in_timeout = (rig.snapshot().rx.inputs_timed_out & 1U) != 0;
    if (in_timeout && timed_out_tick == 0) timed_out_tick = rig.next_tick - 1;
    if (in_timeout && any_drive_torque(rig.model.last_inputs)) ++driven_after_timeout;
  }
  // 35 ms timeout at 1 ms: the input is in timeout on the 36th tick after its last frame,
  // and the default fallback ramp (2e6 Nm/s) takes 300 Nm to 0 in that same tick.
  EXPECT_EQ(timed_out_tick - last_accepted_tick, 36U);
  EXPECT_EQ(driven_after_timeout, 0U);
  EXPECT_EQ(rig.snapshot().rx.timeouts, 1U);
  EXPECT_EQ(rig.snapshot().rx.counter_errors, 199U);
}

TEST(EngineE2e, TwoLostFramesAndTheThirdLateByFourMillisecondsAreNoTimeout) {
  EngineRig rig;
  EcuMessage& torque = rig.ecu("ECU_TorqueCmd");
  set_torques(torque, 100.0);
  rig.ecu_send("ECU_TorqueCmd");
  rig.tick();
  rig.ecu_send("ECU_TorqueCmd");
  rig.tick();  // accepted in tick 1
  ASSERT_EQ(rig.snapshot().rx.inputs_timed_out & 1U, 0U);
  // Frames of ticks 11 and 21 lost; the next one 34 ms after the last accepted frame.
  torque.e2e().skip_counter(2);
  for (int tick = 2; tick < 35; ++tick) {
    rig.tick();
    ASSERT_EQ(rig.snapshot().rx.inputs_timed_out & 1U, 0U) << tick;
  }
  rig.ecu_send("ECU_TorqueCmd");
  rig.tick();  // tick 35: accepted, jump 3 allowed
  EXPECT_EQ(rig.snapshot().rx.timeouts, 0U);
  EXPECT_EQ(rig.snapshot().rx.counter_errors, 0U);
  EXPECT_EQ(rig.snapshot().input_age_ns[0], 0);
  // Silence: the age passes 35 ms in tick 71.
  for (int tick = 36; tick < 71; ++tick) rig.tick();
  EXPECT_EQ(rig.snapshot().rx.inputs_timed_out & 1U, 0U);
  rig.tick();
  EXPECT_EQ(rig.snapshot().rx.inputs_timed_out & 1U, 1U);
  EXPECT_EQ(rig.snapshot().rx.timeouts, 1U);
}

TEST(EngineE2e, AfterSilenceTheSecondMovingFrameIsTheFirstApplied) {
  EngineRig rig;
  EcuMessage& torque = rig.ecu("ECU_TorqueCmd");
  set_torques(torque, 50.0);
  rig.ecu_send("ECU_TorqueCmd");
  rig.tick();
  EXPECT_EQ(rig.model.last_inputs.drive_torque_Nm[0], 0.0);  // first frame: held back
  EXPECT_EQ(rig.snapshot().rx.sync_held, 1U);
  rig.ecu_send("ECU_TorqueCmd");
  rig.tick();
  EXPECT_EQ(rig.model.last_inputs.drive_torque_Nm[0], 50.0);
  rig.ticks(100);  // silence: timeout
  ASSERT_EQ(rig.snapshot().rx.inputs_timed_out & 1U, 1U);
  set_torques(torque, 80.0);
  torque.e2e().skip_counter(7);  // the sender's counter ran on while it was not heard
  rig.ecu_send("ECU_TorqueCmd");
  rig.tick();
  EXPECT_EQ(rig.model.last_inputs.drive_torque_Nm[0], 0.0);
  EXPECT_EQ(rig.snapshot().rx.sync_held, 2U);
  EXPECT_EQ(rig.snapshot().rx.counter_errors, 0U);
  rig.ecu_send("ECU_TorqueCmd");
  rig.tick();
  EXPECT_EQ(rig.model.last_inputs.drive_torque_Nm[0], 80.0);
  EXPECT_EQ(rig.snapshot().rx.inputs_timed_out & 1U, 0U);
  EXPECT_EQ(rig.snapshot().rx.rejected(), 0U);
}

TEST(EngineE2e, SyncFramesZeroAppliesTheFirstFrameButNeverARepeat) {
  SimConfig config = load_sim_config(source_dir() / "config" / "hil.yaml");
  config.inputs[0].e2e.sync_frames = 0;
  EngineRig rig(config);
  EcuMessage& torque = rig.ecu("ECU_TorqueCmd");
  set_torques(torque, 40.0);
  const can::Frame first = torque.frame();
  rig.ecu_send(first);
  rig.tick();
  EXPECT_EQ(rig.model.last_inputs.drive_torque_Nm[0], 40.0);
  rig.ticks(100);  // timeout
  for (int i = 0; i < 10; ++i) {
    rig.ecu_send(first);
    rig.tick();
    EXPECT_EQ(rig.model.last_inputs.drive_torque_Nm[0], 0.0) << i;
  }
  EXPECT_EQ(rig.snapshot().rx.counter_errors, 10U);
}

TEST(EngineE2e, SimStateShowsTheFaultAndInputsTimedOutStillShowsTheTimeouts) {
  EngineRig rig;
  rig.stats.fault = true;  // the loop's latch, as PeriodicLoop hands it over
  rig.ticks(2);
  const can::Frame status = rig.frames_with_id(rig.id_of("SIM_Status")).back().frame;
  EXPECT_EQ(rig.decode("SIM_Status", "SimState", status), 3.0);        // Fault
  EXPECT_EQ(rig.decode("SIM_Status", "InputsTimedOut", status), 7.0);  // all three inputs
  EXPECT_EQ(rig.snapshot().sim_state, SimState::kFault);
  EXPECT_EQ(rig.snapshot().rx.inputs_timed_out, 7U);
}

TEST(EngineE2e, PausedOutranksEcuTimeout) {
  EngineRig rig;
  Command pause;
  pause.type = CommandType::kPause;
  ASSERT_TRUE(rig.handoff->commands.push(pause));
  rig.ticks(2);
  const can::Frame status = rig.frames_with_id(rig.id_of("SIM_Status")).back().frame;
  EXPECT_EQ(rig.decode("SIM_Status", "SimState", status), 2.0);
  EXPECT_EQ(rig.decode("SIM_Status", "InputsTimedOut", status), 7.0);
}

TEST(EngineE2e, LatencyAboveItsSignalsCeilingIsADiagnosticNotASensorSaturation) {
  EngineRig rig;
  rig.stats.latency_last_ns = 5'000'000;  // 5 ms: above LoopLatencyMax's 1020 us
  rig.ticks(20);
  const RxStats& rx = rig.snapshot().rx;
  EXPECT_EQ(rx.saturated_out, 0U);
  // SIM_Status leaves every tick; its latency field saturates in each one.
  EXPECT_EQ(rx.saturated_diagnostics, rig.frames_with_id(rig.id_of("SIM_Status")).size());
  EXPECT_GT(rx.saturated_diagnostics, 0U);
  rig.stats.latency_last_ns = 0;
  rig.model.out.wheel[0].speed_mps = 500.0;  // beyond WheelSpeed_FL's range
  const std::uint64_t diagnostics = rx.saturated_diagnostics;
  const std::size_t wheel_frames_before = rig.frames_with_id(rig.id_of("SIM_WheelSpeeds")).size();
  rig.ticks(20);
  const std::size_t wheel_frames = rig.frames_with_id(rig.id_of("SIM_WheelSpeeds")).size();
  EXPECT_GT(wheel_frames, wheel_frames_before);
  EXPECT_EQ(rig.snapshot().rx.saturated_out, wheel_frames - wheel_frames_before);
  EXPECT_EQ(rig.snapshot().rx.saturated_diagnostics, diagnostics);
}

}  // namespace
}  // namespace hil::rt::test
