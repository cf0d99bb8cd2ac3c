// The engine in lock-step: default hil.yaml and hil.dbc, VirtualBus, a model double.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include "engine_rig.hpp"

namespace hil::rt::test {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

void set_torques(EcuMessage& m, double fl, double fr, double rl, double rr) {
  m.set("TorqueCmd_FL", fl);
  m.set("TorqueCmd_FR", fr);
  m.set("TorqueCmd_RL", rl);
  m.set("TorqueCmd_RR", rr);
}

TEST(Engine, TorqueFrameOfTickKDrivesTheModelInTickKPlusOne) {
  EngineRig rig;
  rig.ticks(5);
  set_torques(rig.ecu("ECU_TorqueCmd"), 100.0, 110.0, 120.0, 130.5);
  rig.ecu_synchronise("ECU_TorqueCmd");
  rig.ecu_send("ECU_TorqueCmd");  // on the bus during period 4 -> 5
  EXPECT_EQ(rig.model.last_inputs.drive_torque_Nm[0], 0.0);
  rig.tick();  // tick 5
  EXPECT_EQ(rig.model.last_inputs.drive_torque_Nm[0], 100.0);
  EXPECT_EQ(rig.model.last_inputs.drive_torque_Nm[1], 110.0);
  EXPECT_EQ(rig.model.last_inputs.drive_torque_Nm[2], 120.0);
  EXPECT_EQ(rig.model.last_inputs.drive_torque_Nm[3], 130.5);
  EXPECT_EQ(rig.snapshot().received.drive_torque_Nm[3], 130.5);
  EXPECT_EQ(rig.snapshot().rx.frames_in, 2U);
  EXPECT_EQ(rig.snapshot().rx.sync_held, 1U);
  EXPECT_EQ(rig.snapshot().rx.rejected(), 0U);
}

TEST(Engine, SteeringAndBrakeReachTheModelInSi) {
  EngineRig rig;
  EcuMessage& steer = rig.ecu("ECU_SteerCmd");
  steer.set("SteerCmd_Mode", 1);
  steer.set("SteerCmd_FrontAngle", 10.0);
  steer.set("SteerCmd_RearAngle", -2.0);
  rig.ecu_synchronise("ECU_SteerCmd");
  rig.ecu_send("ECU_SteerCmd");
  EcuMessage& brake = rig.ecu("ECU_BrakeCmd");
  brake.set("BrakeCmd_FL", 1000);
  brake.set("BrakeCmd_RR", 250);
  rig.ecu_synchronise("ECU_BrakeCmd");
  rig.ecu_send("ECU_BrakeCmd");
  rig.tick();
  const model::VehicleInputs& in = rig.model.last_inputs;
  EXPECT_NEAR(in.steer_angle_rad[0], 10.0 * kDeg, 1e-12);
  EXPECT_NEAR(in.steer_angle_rad[1], 10.0 * kDeg, 1e-12);
  EXPECT_NEAR(in.steer_angle_rad[2], -2.0 * kDeg, 1e-12);
  EXPECT_NEAR(in.steer_angle_rad[3], -2.0 * kDeg, 1e-12);
  EXPECT_EQ(in.brake_torque_Nm[0], 1000.0);
  EXPECT_EQ(in.brake_torque_Nm[3], 250.0);
}

TEST(Engine, SteerModeFrontOnlyZeroesRearAndHoldKeepsAngles) {
  EngineRig rig;
  EcuMessage& steer = rig.ecu("ECU_SteerCmd");
  steer.set("SteerCmd_Mode", 0);
  steer.set("SteerCmd_FrontAngle", 5.0);
  steer.set("SteerCmd_RearAngle", 3.0);
  rig.ecu_synchronise("ECU_SteerCmd");
  rig.ecu_send("ECU_SteerCmd");
  rig.tick();
  EXPECT_NEAR(rig.model.last_inputs.steer_angle_rad[0], 5.0 * kDeg, 1e-12);
  EXPECT_EQ(rig.model.last_inputs.steer_angle_rad[2], 0.0);
  steer.set("SteerCmd_Mode", 2);  // hold
  steer.set("SteerCmd_FrontAngle", 20.0);
  rig.ecu_send("ECU_SteerCmd");
  rig.tick();
  EXPECT_NEAR(rig.model.last_inputs.steer_angle_rad[0], 5.0 * kDeg, 1e-12);
}

TEST(Engine, MessagesLeaveAtTheirCycleTimesAndStaggered) {
  EngineRig rig;
  rig.ticks(400);
  const std::map<std::string, std::uint64_t> cycle_ticks{
      {"SIM_WheelSpeeds", 10},  {"SIM_Imu1", 10},  {"SIM_Imu2", 10},
      {"SIM_VehicleState", 20}, {"SIM_Status", 1}, {"GW_VehicleInfo", 100}};
  std::set<std::uint64_t> first_ticks;
  for (const auto& [name, cycle] : cycle_ticks) {
    const std::vector<SeenFrame> frames = rig.frames_with_id(rig.id_of(name));
    ASSERT_GE(frames.size(), 400 / cycle - 1) << name;
    for (std::size_t i = 1; i < frames.size(); ++i) {
      const std::uint64_t gap = frames[i].tick - frames[i - 1].tick;
      EXPECT_GE(gap + 1, cycle) << name;
      EXPECT_LE(gap, cycle + 1) << name;
    }
    if (cycle > 1) first_ticks.insert(frames[0].tick);
  }
  // The periodic messages do not all start in the same tick.
  EXPECT_EQ(first_ticks.size(), 5U);
}

TEST(Engine, WheelSpeedsAndImuEncodedInDbcUnits) {
  EngineRig rig;
  rig.model.out.wheel[0].speed_mps = 10.0;          // 36 km/h
  rig.model.out.wheel[3].speed_mps = 25.0;          // 90 km/h
  rig.model.out.angular_rate_body_radps.z() = 0.5;  // 28.6479 deg/s
  rig.model.out.imu_specific_force_mps2 = Eigen::Vector3d(1.234, -2.5, 9.81);
  rig.model.out.euler_rad.z() = 3.5;  // wraps to 3.5 - 2 pi = -2.78319 rad = -159.4648 deg
  rig.ticks(30);
  const can::Frame ws = rig.frames_with_id(rig.id_of("SIM_WheelSpeeds")).back().frame;
  EXPECT_NEAR(rig.decode("SIM_WheelSpeeds", "WheelSpeed_FL", ws), 36.0, 0.025);
  EXPECT_NEAR(rig.decode("SIM_WheelSpeeds", "WheelSpeed_RR", ws), 90.0, 0.025);
  const can::Frame imu1 = rig.frames_with_id(rig.id_of("SIM_Imu1")).back().frame;
  EXPECT_NEAR(rig.decode("SIM_Imu1", "Imu_YawRate", imu1), 0.5 / kDeg, 0.005);
  EXPECT_NEAR(rig.decode("SIM_Imu1", "Imu_AccelX", imu1), 1.234, 0.0005);
  EXPECT_NEAR(rig.decode("SIM_Imu1", "Imu_AccelY", imu1), -2.5, 0.0005);
  const can::Frame imu2 = rig.frames_with_id(rig.id_of("SIM_Imu2")).back().frame;
  EXPECT_NEAR(rig.decode("SIM_Imu2", "Imu_AccelZ", imu2), 9.81, 0.0005);
  const can::Frame vs = rig.frames_with_id(rig.id_of("SIM_VehicleState")).back().frame;
  EXPECT_NEAR(rig.decode("SIM_VehicleState", "Heading", vs), (3.5 - 2 * std::numbers::pi) / kDeg,
              0.005);
}

TEST(Engine, EcuSilenceRampsTorqueToZeroAfterTimeoutAndRecovers) {
  SimConfig config = load_sim_config(source_dir() / "config" / "hil.yaml");
  config.fallback.torque_ramp_Nm_per_s = 5000.0;  // a slow ramp, to see it ramp
  EngineRig rig(std::move(config));
  set_torques(rig.ecu("ECU_TorqueCmd"), 100.0, 100.0, 100.0, 100.0);
  rig.ecu_synchronise("ECU_TorqueCmd");
  for (int i = 0; i < 5; ++i) {  // frames at ticks 0, 10, .., 40
    rig.ecu_send("ECU_TorqueCmd");
    rig.ticks(10);
  }
  // Last valid frame accepted in tick 40; timeout 3.5 x 10 ms: still valid in tick 75.
  ASSERT_EQ(rig.next_tick, 50U);
  rig.ticks(26);  // through tick 75
  EXPECT_EQ(rig.snapshot().rx.inputs_timed_out & 1U, 0U);
  EXPECT_EQ(rig.model.last_inputs.drive_torque_Nm[0], 100.0);
  rig.tick();  // tick 76: 36 ms of silence
  EXPECT_EQ(rig.snapshot().rx.inputs_timed_out & 1U, 1U);
  EXPECT_EQ(rig.snapshot().rx.timeouts, 1U);
  EXPECT_EQ(rig.snapshot().sim_state, SimState::kEcuTimeout);
  // 5000 Nm/s: 5 Nm per 1 ms tick.
  EXPECT_NEAR(rig.model.last_inputs.drive_torque_Nm[0], 95.0, 1e-9);
  rig.ticks(19);
  EXPECT_NEAR(rig.model.last_inputs.drive_torque_Nm[0], 0.0, 1e-9);
  rig.ticks(5);
  EXPECT_EQ(rig.model.last_inputs.drive_torque_Nm[0], 0.0);
  EXPECT_EQ(rig.snapshot().received.drive_torque_Nm[0],
            100.0);  // last received, kept for the record
  // Frames return: the counter check resynchronises on the first, the second is applied.
  set_torques(rig.ecu("ECU_TorqueCmd"), 50.0, 50.0, 50.0, 50.0);
  rig.ecu_send("ECU_TorqueCmd");
  rig.tick();
  EXPECT_EQ(rig.model.last_inputs.drive_torque_Nm[0], 0.0);
  EXPECT_EQ(rig.snapshot().rx.inputs_timed_out & 1U, 1U);
  rig.ecu_send("ECU_TorqueCmd");
  rig.tick();
  EXPECT_EQ(rig.model.last_inputs.drive_torque_Nm[0], 50.0);
  EXPECT_EQ(rig.snapshot().rx.inputs_timed_out & 1U, 0U);
  EXPECT_EQ(rig.snapshot().rx.timeouts, 1U);
  EXPECT_EQ(rig.snapshot().rx.sync_held, 2U);
}

TEST(Engine, SteeringHoldsAndBrakeHoldsInTimeout) {
  EngineRig rig;
  EcuMessage& steer = rig.ecu("ECU_SteerCmd");
  steer.set("SteerCmd_Mode", 1);
  steer.set("SteerCmd_FrontAngle", 4.0);
  rig.ecu_synchronise("ECU_SteerCmd");
  rig.ecu_send("ECU_SteerCmd");
  rig.ecu("ECU_BrakeCmd").set("BrakeCmd_FL", 300);
  rig.ecu_synchronise("ECU_BrakeCmd");
  rig.ecu_send("ECU_BrakeCmd");
  rig.ticks(100);
  EXPECT_EQ(rig.snapshot().rx.inputs_timed_out & 6U, 6U);
  EXPECT_NEAR(rig.model.last_inputs.steer_angle_rad[0], 4.0 * kDeg, 1e-12);
  EXPECT_EQ(rig.model.last_inputs.brake_torque_Nm[0], 300.0);  // brake: hold
}

TEST(Engine, BrakeFallbackApplyUsesTheConfiguredTorque) {
  SimConfig config = load_sim_config(source_dir() / "config" / "hil.yaml");
  config.fallback.brake = BrakeFallback::kApply;
  config.fallback.brake_apply_Nm = 800.0;
  EngineRig rig(config);
  rig.ticks(2);  // no brake frame ever: the brake input starts in timeout
  EXPECT_EQ(rig.model.last_inputs.brake_torque_Nm[2], 800.0);
}

TEST(Engine, InputsStartInTimeoutWithSafeValues) {
  EngineRig rig;
  rig.tick();
  EXPECT_EQ(rig.snapshot().rx.inputs_timed_out, 7U);
  EXPECT_EQ(rig.snapshot().rx.timeouts, 0U);  // never valid: no transition counted
  EXPECT_EQ(rig.snapshot().input_age_ns[0], -1);
  EXPECT_EQ(rig.model.last_inputs.drive_torque_Nm[0], 0.0);
}

TEST(Engine, BadChecksumIsRejectedCountedAndNotApplied) {
  EngineRig rig;
  set_torques(rig.ecu("ECU_TorqueCmd"), 10.0, 10.0, 10.0, 10.0);
  rig.ecu_synchronise("ECU_TorqueCmd");
  rig.ecu_send("ECU_TorqueCmd");
  rig.tick();
  set_torques(rig.ecu("ECU_TorqueCmd"), 999.0, 999.0, 999.0, 999.0);
  can::Frame bad = rig.ecu("ECU_TorqueCmd").frame();
  bad.data[7] ^= 0x5A;  // TorqueCmd_CRC: byte 7
  rig.ecu_send(bad);
  rig.tick();
  EXPECT_EQ(rig.snapshot().rx.checksum_errors, 1U);
  EXPECT_EQ(rig.model.last_inputs.drive_torque_Nm[0], 10.0);
  EXPECT_EQ(rig.snapshot().received.drive_torque_Nm[0], 10.0);
}

TEST(Engine, StuckCounterIsRejectedCountedAndNotApplied) {
  EngineRig rig;
  EcuMessage& torque = rig.ecu("ECU_TorqueCmd");
  set_torques(torque, 10.0, 10.0, 10.0, 10.0);
  rig.ecu_synchronise("ECU_TorqueCmd");
  rig.ecu_send("ECU_TorqueCmd");
  rig.tick();
  torque.e2e().hold_counter(true);
  set_torques(torque, 500.0, 500.0, 500.0, 500.0);
  rig.ecu_send("ECU_TorqueCmd");  // the same counter as the frame before
  rig.tick();
  EXPECT_EQ(rig.snapshot().rx.counter_errors, 1U);
  EXPECT_EQ(rig.model.last_inputs.drive_torque_Nm[0], 10.0);
}

TEST(Engine, WrongDlcIsRejectedCountedAndNotApplied) {
  EngineRig rig;
  set_torques(rig.ecu("ECU_TorqueCmd"), 700.0, 700.0, 700.0, 700.0);
  can::Frame shorter = rig.ecu("ECU_TorqueCmd").frame();
  shorter.len = 7;
  rig.ecu_send(shorter);
  rig.tick();
  EXPECT_EQ(rig.snapshot().rx.wrong_length, 1U);
  EXPECT_EQ(rig.model.last_inputs.drive_torque_Nm[0], 0.0);
  EXPECT_EQ(rig.snapshot().rx.inputs_timed_out & 1U, 1U);
}

TEST(Engine, UnknownIdAndOutOfRangeValueAreRejectedAndCounted) {
  EngineRig rig;
  can::Frame unknown;
  unknown.id = 0x7AB;
  unknown.len = 8;
  rig.ecu_send(unknown);
  // 13-bit signed raw 4095 x 0.5 Nm = 2047.5 Nm, beyond the DBC's [-2000|2000].
  EcuMessage& torque = rig.ecu("ECU_TorqueCmd");
  rig.ecu_synchronise("ECU_TorqueCmd");
  can::Frame frame = torque.frame();
  std::span<std::uint8_t> payload(frame.data.data(), frame.len);
  torque.codec().encode_raw(4095, *torque.codec().signal_index("TorqueCmd_FL"), payload);
  torque.e2e().protect(payload);  // valid counter and CRC over the out-of-range value
  rig.ecu_send(frame);
  rig.tick();
  EXPECT_EQ(rig.snapshot().rx.unknown_id, 1U);
  EXPECT_EQ(rig.snapshot().rx.out_of_range, 1U);
  EXPECT_EQ(rig.model.last_inputs.drive_torque_Nm[0], 0.0);
  // SIM_Status.RxRejected reports both.
  rig.tick();
  const can::Frame status = rig.frames_with_id(rig.id_of("SIM_Status")).back().frame;
  EXPECT_EQ(rig.decode("SIM_Status", "RxRejected", status), 2.0);
}

TEST(Engine, StatusEchoesTheLastAcceptedTorqueCounter) {
  EngineRig rig;
  EcuMessage& torque = rig.ecu("ECU_TorqueCmd");
  for (int i = 0; i < 3; ++i) rig.ecu_send("ECU_TorqueCmd");
  const std::uint64_t counter = torque.e2e().counter();
  rig.tick();
  const can::Frame status = rig.frames_with_id(rig.id_of("SIM_Status")).back().frame;
  EXPECT_EQ(rig.decode("SIM_Status", "EchoCounter", status), static_cast<double>(counter));
  EXPECT_EQ(rig.decode("SIM_Status", "TickCounter", status), 0.0);
  EXPECT_EQ(rig.decode("SIM_Status", "InputsTimedOut", status), 6.0);  // brake and steering silent
  EXPECT_EQ(rig.decode("SIM_Status", "SimState", status), 4.0);        // EcuTimeout
}

TEST(Engine, RestbusMessageCarriesStartValues) {
  EngineRig rig;
  rig.ticks(120);
  const std::vector<SeenFrame> gw = rig.frames_with_id(rig.id_of("GW_VehicleInfo"));
  ASSERT_EQ(gw.size(), 2U);
  EXPECT_EQ(rig.decode("GW_VehicleInfo", "Ignition", gw[0].frame), 2.0);      // On
  EXPECT_EQ(rig.decode("GW_VehicleInfo", "Gear", gw[0].frame), 3.0);          // Drive
  EXPECT_EQ(rig.decode("GW_VehicleInfo", "AmbientTemp", gw[0].frame), 20.0);  // 120 x 0.5 - 40
  EXPECT_EQ(rig.decode("GW_VehicleInfo", "Odometer", gw[0].frame), 0.0);
  // The counter advances by one per frame.
  const double c0 = rig.decode("GW_VehicleInfo", "GW_Counter", gw[0].frame);
  const double c1 = rig.decode("GW_VehicleInfo", "GW_Counter", gw[1].frame);
  EXPECT_EQ(std::fmod(c0 + 1.0, 16.0), c1);
}

TEST(Engine, TransmittedChecksumsAndCountersPassTheEcusCheck) {
  EngineRig rig;
  const dbc::Message& m = *rig.database.find("SIM_WheelSpeeds");
  dbc::MessageCodec codec(m);
  const OutputMessageConfig* out = nullptr;
  for (const OutputMessageConfig& o : rig.config.outputs) {
    if (o.message == "SIM_WheelSpeeds") out = &o;
  }
  ASSERT_NE(out, nullptr);
  dbc::E2eReceiver check(codec, out->e2e);
  rig.ticks(100);
  const std::vector<SeenFrame> frames = rig.frames_with_id(m.id);
  ASSERT_EQ(frames.size(), 10U);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const dbc::E2eStatus status = check.check(
        std::span<const std::uint8_t>(frames[i].frame.data.data(), frames[i].frame.len));
    EXPECT_EQ(status, i == 0 ? dbc::E2eStatus::kSyncing : dbc::E2eStatus::kOk) << i;
  }
}

TEST(Engine, MissedDeadlinesAdvanceTheModelInBoundedSteps) {
  EngineRig rig;  // max_step_periods: 10
  rig.tick();
  const std::uint64_t steps = rig.model.steps;
  rig.tick(25);                            // 24 deadlines skipped
  EXPECT_EQ(rig.model.steps - steps, 3U);  // 10 + 10 + 5 periods
  EXPECT_NEAR(rig.model.last_dt_s, 0.005, 1e-15);
  EXPECT_NEAR(rig.model.total_time_s, 0.026, 1e-12);
  EXPECT_NEAR(rig.snapshot().sim_time_s, 0.026, 1e-12);
}

TEST(Engine, NoBurstOfFramesAfterAMiss) {
  EngineRig rig;
  rig.ticks(5);
  const std::size_t before = rig.seen.size();
  rig.tick(50);  // 49 deadlines skipped: each message at most once in this tick
  std::map<std::uint32_t, int> per_id;
  for (std::size_t i = before; i < rig.seen.size(); ++i) ++per_id[rig.seen[i].frame.id];
  for (const auto& [id, count] : per_id) EXPECT_LE(count, 1) << std::hex << id;
}

TEST(Engine, FaultInjectionDropsAndCorruptsTransmittedFrames) {
  EngineRig rig;
  const std::uint32_t status_id = rig.id_of("SIM_Status");
  Command drop;
  drop.type = CommandType::kFaultDrop;
  drop.message_id = status_id;
  drop.count = 5;
  ASSERT_TRUE(rig.handoff->commands.push(drop));
  rig.ticks(10);
  EXPECT_EQ(rig.frames_with_id(status_id).size(), 5U);
  EXPECT_EQ(rig.snapshot().rx.fault_dropped, 5U);

  const dbc::Message& m = *rig.database.find("SIM_Imu1");
  dbc::MessageCodec codec(m);
  dbc::E2eConfig e2e;
  for (const OutputMessageConfig& o : rig.config.outputs) {
    if (o.message == "SIM_Imu1") e2e = o.e2e;
  }
  dbc::E2eReceiver check(codec, e2e);
  Command corrupt;
  corrupt.type = CommandType::kFaultCorruptChecksum;
  corrupt.message_id = m.id;
  corrupt.count = 1;
  rig.ticks(20);
  ASSERT_TRUE(rig.handoff->commands.push(corrupt));
  rig.ticks(30);
  std::vector<dbc::E2eStatus> statuses;
  for (const SeenFrame& f : rig.frames_with_id(m.id)) {
    statuses.push_back(
        check.check(std::span<const std::uint8_t>(f.frame.data.data(), f.frame.len)));
  }
  EXPECT_EQ(std::count(statuses.begin(), statuses.end(), dbc::E2eStatus::kChecksumError), 1);
  EXPECT_EQ(rig.snapshot().commands_applied, 2U);

  Command unknown;
  unknown.type = CommandType::kFaultDrop;
  unknown.message_id = 0x7FF;
  ASSERT_TRUE(rig.handoff->commands.push(unknown));
  rig.tick();
  EXPECT_EQ(rig.snapshot().commands_rejected, 1U);
}

TEST(Engine, FaultDelayHoldsFramesBack) {
  EngineRig rig;
  const std::uint32_t status_id = rig.id_of("SIM_Status");
  Command delay;
  delay.type = CommandType::kFaultDelay;
  delay.message_id = status_id;
  delay.delay_ticks = 5;
  ASSERT_TRUE(rig.handoff->commands.push(delay));
  rig.ticks(20);
  const std::vector<SeenFrame> frames = rig.frames_with_id(status_id);
  ASSERT_FALSE(frames.empty());
  EXPECT_EQ(frames.front().tick, 5U);  // the frame encoded in tick 0 leaves in tick 5
  EXPECT_EQ(rig.decode("SIM_Status", "TickCounter", frames.front().frame), 0.0);
}

TEST(Engine, PauseFreezesTheModelButFramesContinue) {
  EngineRig rig;
  Command pause;
  pause.type = CommandType::kPause;
  rig.handoff->commands.push(pause);
  rig.ticks(10);
  EXPECT_EQ(rig.model.steps, 0U);
  EXPECT_EQ(rig.frames_with_id(rig.id_of("SIM_Status")).size(), 10U);
  EXPECT_EQ(rig.snapshot().sim_state, SimState::kPaused);
  Command resume;
  resume.type = CommandType::kResume;
  rig.handoff->commands.push(resume);
  rig.tick();
  EXPECT_EQ(rig.model.steps, 1U);
}

TEST(Engine, SnapshotReachesTheMonitorSide) {
  EngineRig rig;
  rig.model.out.speed_over_ground_mps = 12.5;
  rig.ticks(3);
  ASSERT_TRUE(rig.handoff->snapshots.update());
  EXPECT_EQ(rig.handoff->snapshots.read().tick, 2U);
  EXPECT_EQ(rig.handoff->snapshots.read().outputs.speed_over_ground_mps, 12.5);
}

TEST(Engine, FrameMirrorRecordsBothDirections) {
  EngineRig rig;
  rig.handoff->frames.enable(true);
  rig.ecu_send("ECU_TorqueCmd");
  rig.tick();
  FrameRecord record;
  int received = 0;
  int sent = 0;
  while (rig.handoff->frames.pop(record)) {
    (record.direction == FrameDirection::kReceived ? received : sent) += 1;
  }
  EXPECT_EQ(received, 1);
  EXPECT_EQ(sent, static_cast<int>(rig.seen.size()));
}

OutputSignalConfig& output_signal(SimConfig& config, const std::string& message,
                                  const std::string& signal) {
  for (OutputMessageConfig& o : config.outputs) {
    for (OutputSignalConfig& sc : o.signals) {
      if (o.message == message && sc.signal == signal) return sc;
    }
  }
  throw std::runtime_error("no such output signal in hil.yaml: " + signal);
}

TEST(Engine, HundredMicrosecondPeriodKeepsCycleTimesInMilliseconds) {
  SimConfig config = load_sim_config(source_dir() / "config" / "hil.yaml");
  config.loop.period_ns = 100'000;
  EngineRig rig(config);
  rig.ticks(1000);  // 100 ms
  const std::vector<SeenFrame> ws = rig.frames_with_id(rig.id_of("SIM_WheelSpeeds"));
  ASSERT_EQ(ws.size(), 10U);
  for (std::size_t i = 1; i < ws.size(); ++i) EXPECT_EQ(ws[i].tick - ws[i - 1].tick, 100U);
  EXPECT_EQ(rig.frames_with_id(rig.id_of("SIM_Status")).size(), 100U);  // 1 ms
  EXPECT_NEAR(rig.model.total_time_s, 0.1, 1e-12);
}

TEST(Engine, SensorDelayShiftsTheSignalByItsTicks) {
  SimConfig config = load_sim_config(source_dir() / "config" / "hil.yaml");
  output_signal(config, "SIM_Imu1", "Imu_AccelX").realism.delay_ticks = 5;
  EngineRig rig(config);
  rig.model.out.imu_specific_force_mps2.x() = 1.0;
  rig.ticks(20);
  rig.model.out.imu_specific_force_mps2.x() = 3.0;  // a step sampled first in tick 20
  rig.ticks(30);
  // SIM_Imu1 leaves in ticks 1, 11, 21, 31, ...: the step shows from tick 25 on, so in tick 31.
  for (const SeenFrame& f : rig.frames_with_id(rig.id_of("SIM_Imu1"))) {
    const double expected = f.tick >= 25 ? 3.0 : 1.0;
    EXPECT_NEAR(rig.decode("SIM_Imu1", "Imu_AccelX", f.frame), expected, 0.0005) << f.tick;
  }
}

TEST(Engine, SensorBiasAndSeededNoiseHaveTheirStatistics) {
  SimConfig config = load_sim_config(source_dir() / "config" / "hil.yaml");
  SensorRealism& realism = output_signal(config, "SIM_Imu1", "Imu_YawRate").realism;
  realism.bias = 2.0;       // deg/s
  realism.noise_std = 0.5;  // deg/s
  realism.seed = 42;
  auto run = [&] {
    EngineRig rig(config);
    rig.ticks(20'000);  // 2000 frames
    std::vector<double> values;
    for (const SeenFrame& f : rig.frames_with_id(rig.id_of("SIM_Imu1"))) {
      values.push_back(rig.decode("SIM_Imu1", "Imu_YawRate", f.frame));
    }
    return values;
  };
  const std::vector<double> a = run();
  ASSERT_EQ(a.size(), 2000U);
  double mean = 0.0;
  for (double v : a) mean += v;
  mean /= static_cast<double>(a.size());
  double variance = 0.0;
  for (double v : a) variance += (v - mean) * (v - mean);
  const double std_dev = std::sqrt(variance / static_cast<double>(a.size() - 1));
  // Standard error of the mean 0.5 / sqrt(2000) = 0.011; of the std about 0.008 (plus the
  // 0.01 deg/s quantisation): 5 sigma bounds.
  EXPECT_NEAR(mean, 2.0, 0.056);
  EXPECT_NEAR(std_dev, 0.5, 0.04);
  EXPECT_EQ(run(), a);  // the same seed gives the same run
}

}  // namespace
}  // namespace hil::rt::test
