// Frames of every kind the engine can be given, on a DBC of its own: an extended-ID
// input, a 64-byte CAN FD input with a float signal, and what happens when a frame's
// ID format, FD flag or float value is not what the DBC says. Payloads are built
// here byte by byte from the DBC text below, not with the codec under test.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "engine_rig.hpp"

namespace hil::rt::test {
namespace {

const char* const kDbc = R"(VERSION ""
NS_ :
BS_:
BU_: ECU SIM
BO_ 2566848768 ECU_ExtTorque: 8 ECU
 SG_ ExtTorque_RL : 0|16@1- (0.1,0) [-2000|2000] "Nm" SIM
 SG_ ExtTorque_Counter : 56|4@1+ (1,0) [0|15] "" SIM
BO_ 300 ECU_FdSteer: 64 ECU
 SG_ FdSteer_Front : 0|32@1- (1,0) [-45|45] "deg" SIM
 SG_ FdSteer_Counter : 504|4@1+ (1,0) [0|15] "" SIM
BO_ 512 SIM_Speed: 8 SIM
 SG_ Speed : 0|16@1+ (0.01,0) [0|655.35] "km/h" ECU
BA_DEF_ BO_ "GenMsgCycleTime" INT 0 65535;
BA_DEF_DEF_ "GenMsgCycleTime" 0;
BA_ "GenMsgCycleTime" BO_ 2566848768 10;
BA_ "GenMsgCycleTime" BO_ 300 10;
BA_ "GenMsgCycleTime" BO_ 512 10;
SIG_VALTYPE_ 300 FdSteer_Front : 1;
)";

constexpr std::uint32_t kExtTorqueId = 0x18FF0100;  // 2566848768 without the DBC's flag bit
constexpr std::uint32_t kFdSteerId = 300;

SimConfig frame_kinds_config() {
  const auto dir = std::filesystem::temp_directory_path() / "hil_engine_frame_kinds";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "frames.dbc") << kDbc;
  const std::string yaml =
      "dbc: frames.dbc\n"
      "vehicle: " + (source_dir() / "config" / "vehicles" / "ctu_twintrack.yaml").string() + "\n"
      "nodes: {simulator: SIM}\n"
      "inputs:\n"
      "  - message: ECU_ExtTorque\n"
      "    e2e: {counter: ExtTorque_Counter}\n"
      "    signals:\n"
      "      - {signal: ExtTorque_RL, input: drive_torque_rl}\n"
      "  - message: ECU_FdSteer\n"
      "    e2e: {counter: FdSteer_Counter}\n"
      "    signals:\n"
      "      - {signal: FdSteer_Front, input: steer_front}\n"
      "outputs:\n"
      "  - message: SIM_Speed\n"
      "    signals:\n"
      "      - {signal: Speed, output: vehicle_speed}\n";
  return parse_sim_config(yaml, dir / "frames.yaml");
}

can::Frame ext_torque(double torque_Nm, unsigned counter) {
  can::Frame f;
  f.id = kExtTorqueId;
  f.extended = true;
  f.len = 8;
  const auto raw = static_cast<std::uint16_t>(static_cast<std::int16_t>(std::lround(torque_Nm * 10)));
  f.data[0] = static_cast<std::uint8_t>(raw & 0xFF);
  f.data[1] = static_cast<std::uint8_t>(raw >> 8);
  f.data[7] = static_cast<std::uint8_t>(counter & 0x0F);
  return f;
}

can::Frame fd_steer(float angle_deg, unsigned counter) {
  can::Frame f;
  f.id = kFdSteerId;
  f.fd = true;
  f.len = 64;
  const auto bits = std::bit_cast<std::uint32_t>(angle_deg);
  for (int b = 0; b < 4; ++b) f.data[static_cast<std::size_t>(b)] = static_cast<std::uint8_t>(bits >> (8 * b));
  f.data[63] = static_cast<std::uint8_t>(counter & 0x0F);
  return f;
}

TEST(EngineFrameKinds, AnExtendedIdInputIsAcceptedOnlyAsExtended) {
  EngineRig rig(frame_kinds_config());
  rig.ecu_send(ext_torque(123.4, 0));
  rig.ecu_send(ext_torque(123.4, 1));
  rig.tick();
  EXPECT_NEAR(rig.model.last_inputs.drive_torque_Nm[2], 123.4, 1e-9);
  can::Frame as_standard = ext_torque(999.0, 2);
  as_standard.extended = false;
  as_standard.id = kExtTorqueId & 0x7FF;  // the same low bits in an 11-bit ID
  rig.ecu_send(as_standard);
  can::Frame steer_as_extended = fd_steer(5.0f, 0);
  steer_as_extended.extended = true;
  rig.ecu_send(steer_as_extended);
  rig.tick();
  EXPECT_EQ(rig.snapshot().rx.unknown_id, 2U);
  EXPECT_NEAR(rig.model.last_inputs.drive_torque_Nm[2], 123.4, 1e-9);
}

TEST(EngineFrameKinds, ACanFdInputIsAcceptedWithTheFdFlagAndItsLengthOnly) {
  EngineRig rig(frame_kinds_config());
  rig.ecu_send(fd_steer(10.0f, 0));
  rig.ecu_send(fd_steer(10.0f, 1));
  rig.tick();
  EXPECT_NEAR(rig.model.last_inputs.steer_angle_rad[0], 10.0 * std::numbers::pi / 180.0, 1e-7);
  can::Frame classic = fd_steer(20.0f, 2);
  classic.fd = false;  // the FD message's first 8 bytes in a classic frame
  classic.len = 8;
  rig.ecu_send(classic);
  can::Frame short_fd = fd_steer(20.0f, 2);
  short_fd.len = 48;  // a valid FD length, not the DBC's
  rig.ecu_send(short_fd);
  can::Frame torque_as_fd = ext_torque(500.0, 0);
  torque_as_fd.fd = true;  // the classic message's 8 bytes in an FD frame: wrong FD flag
  rig.ecu_send(torque_as_fd);
  rig.tick();
  EXPECT_EQ(rig.snapshot().rx.wrong_length, 3U);
  EXPECT_EQ(rig.model.last_inputs.drive_torque_Nm[2], 0.0);
  EXPECT_NEAR(rig.model.last_inputs.steer_angle_rad[0], 10.0 * std::numbers::pi / 180.0, 1e-7);
  rig.ecu_send(fd_steer(20.0f, 2));
  rig.tick();
  EXPECT_NEAR(rig.model.last_inputs.steer_angle_rad[0], 20.0 * std::numbers::pi / 180.0, 1e-7);
  EXPECT_EQ(rig.snapshot().rx.rejected(), 3U);
}

TEST(EngineFrameKinds, NonFiniteFloatsAreRejectedAndCountedNeverApplied) {
  EngineRig rig(frame_kinds_config());
  rig.ecu_send(fd_steer(3.0f, 0));
  rig.ecu_send(fd_steer(3.0f, 1));
  rig.tick();
  unsigned counter = 2;
  for (const float bad : {std::numeric_limits<float>::quiet_NaN(),
                          std::numeric_limits<float>::infinity(),
                          -std::numeric_limits<float>::infinity()}) {
    rig.ecu_send(fd_steer(bad, counter++));
    rig.tick();
    EXPECT_NEAR(rig.model.last_inputs.steer_angle_rad[0], 3.0 * std::numbers::pi / 180.0, 1e-7);
  }
  EXPECT_EQ(rig.snapshot().rx.non_finite, 3U);
  rig.ecu_send(fd_steer(46.0f, counter++));  // finite, beyond the DBC's [-45|45]
  rig.tick();
  EXPECT_EQ(rig.snapshot().rx.out_of_range, 1U);
  EXPECT_EQ(rig.snapshot().rx.rejected(), 4U);
  EXPECT_NEAR(rig.model.last_inputs.steer_angle_rad[0], 3.0 * std::numbers::pi / 180.0, 1e-7);
}

}  // namespace
}  // namespace hil::rt::test
