// hil.yaml: the default file loads and validates; every kind of mistake is an
// error that names the file and the line of the offending entry.
#include <gtest/gtest.h>

#include <string>

#include "engine_rig.hpp"

namespace hil::rt::test {
namespace {

// A small valid configuration; line numbers below refer to this text.
const char* const kBase =
    "dbc: hil.dbc\n"                          // 1
    "vehicle: vehicles/ctu_twintrack.yaml\n"  // 2
    "inputs:\n"                               // 3
    "  - message: ECU_TorqueCmd\n"            // 4
    "    e2e: {algorithm: crc8_sae_j1850, counter: TorqueCmd_Counter, checksum: "
    "TorqueCmd_CRC}\n"                                            // 5
    "    signals:\n"                                              // 6
    "      - {signal: TorqueCmd_FL, input: drive_torque_fl}\n"    // 7
    "outputs:\n"                                                  // 8
    "  - message: SIM_WheelSpeeds\n"                              // 9
    "    signals:\n"                                              // 10
    "      - {signal: WheelSpeed_FL, output: wheel_speed_fl}\n";  // 11

const std::filesystem::path kFile = source_dir() / "config" / "test_map.yaml";

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// The error message of loading and validating `text`, or "" when it is valid.
std::string error_of(const std::string& text) {
  try {
    const SimConfig config = parse_sim_config(text, kFile);
    const dbc::Database database = dbc::parse_file(config.dbc_file);
    validate_sim_config(config, database);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

void expect_error(const std::string& text, int line, const std::string& fragment) {
  const std::string message = error_of(text);
  EXPECT_NE(message.find(kFile.string() + ":" + std::to_string(line) + ":"), std::string::npos)
      << message;
  EXPECT_NE(message.find(fragment), std::string::npos) << message;
}

TEST(SignalMap, DefaultConfigurationLoadsAndValidates) {
  const SimConfig config = load_sim_config(source_dir() / "config" / "hil.yaml");
  EXPECT_EQ(config.loop.period_ns, 1'000'000);
  EXPECT_EQ(config.inputs.size(), 3U);
  EXPECT_EQ(config.inputs[1].e2e.algorithm, dbc::ChecksumAlgorithm::kAutosarProfile1);
  EXPECT_EQ(config.inputs[1].e2e.data_id, 0x0101);
  EXPECT_EQ(config.inputs[2].e2e.data_id_list.size(), 16U);
  EXPECT_EQ(config.simulated_nodes, std::vector<std::string>{"GW"});
  EXPECT_EQ(config.vehicle_file, source_dir() / "config" / "vehicles" / "ctu_twintrack.yaml");
  const dbc::Database database = dbc::parse_file(config.dbc_file);
  EXPECT_NO_THROW(validate_sim_config(config, database));
}

TEST(SignalMap, BaseTextIsValid) { EXPECT_EQ(error_of(kBase), ""); }

TEST(SignalMap, UnknownMessageNamesItsLine) {
  expect_error(replace(kBase, "message: SIM_WheelSpeeds", "message: SIM_WheelSpeedz"), 9,
               "unknown message 'SIM_WheelSpeedz'");
}

TEST(SignalMap, UnknownSignalNamesItsLine) {
  expect_error(replace(kBase, "signal: TorqueCmd_FL,", "signal: TorqueCmd_XX,"), 7,
               "unknown signal 'TorqueCmd_XX' in message ECU_TorqueCmd");
}

TEST(SignalMap, UnitMismatchNamesItsLine) {
  // A torque signal cannot drive a steering angle.
  expect_error(replace(kBase, "input: drive_torque_fl", "input: steer_front"), 7, "unit mismatch");
  // The YAML may not contradict the DBC's unit.
  expect_error(replace(kBase, "output: wheel_speed_fl}", "output: wheel_speed_fl, unit: m/s}"), 11,
               "unit mismatch: hil.yaml says 'm/s', hil.dbc says 'km/h'");
}

TEST(SignalMap, SignalThatCannotHoldTheOutputNamesItsLine) {
  // Imu_AccelX holds [-32, 32] m/s^2; a wheel speed of up to 70 m/s needs more
  // (and the dimensions differ first); PitchAngle holds +-40 deg, yaw needs +-180.
  const std::string text = replace(
      kBase,
      "  - message: SIM_WheelSpeeds\n    signals:\n      - {signal: WheelSpeed_FL, output: "
      "wheel_speed_fl}\n",
      "  - message: SIM_VehicleState\n    signals:\n      - {signal: PitchAngle, output: yaw}\n");
  expect_error(text, 11,
               "signal PitchAngle holds [-40, 40] deg but output yaw needs [-180, 180] deg");
  // With a stated range inside the signal's, it is accepted.
  EXPECT_EQ(error_of(replace(text, "output: yaw}", "output: yaw, range: [-30, 30]}")), "");
}

TEST(SignalMap, YamlMistakesNameTheirLines) {
  expect_error(replace(kBase, "    signals:\n      - {signal: TorqueCmd_FL",
                       "    timout_ms: 30\n    signals:\n      - {signal: TorqueCmd_FL"),
               6, "unknown key 'timout_ms'");
  expect_error(replace(kBase, "algorithm: crc8_sae_j1850", "algorithm: crc16"), 5,
               "key 'algorithm'");
  expect_error(replace(kBase, "input: drive_torque_fl", "input: drive_torque"), 7,
               "unknown model input 'drive_torque'");
  expect_error(replace(kBase, "output: wheel_speed_fl", "output: wheel_speeed"), 11,
               "unknown model output");
  expect_error(std::string(kBase) + "loop: {period_us: ten}\n", 12, "key 'period_us'");
  expect_error(std::string(kBase) + "fallback: {brake: stop}\n", 12,
               "expected hold, release or apply");
  expect_error(std::string(kBase) + "road_friction: -0.1\n", 12, "key 'road_friction'");
  expect_error(std::string(kBase) + "road_friction: .nan\n", 12, "key 'road_friction'");
  expect_error("dbc: [\n", 2, "");  // YAML syntax error: the parser's position
}

TEST(SignalMap, RoadFrictionDefaultsToTheTireDataAsIs) {
  EXPECT_EQ(parse_sim_config(kBase, kFile).road_friction, 1.0);
  EXPECT_EQ(parse_sim_config(std::string(kBase) + "road_friction: 0.3\n", kFile).road_friction,
            0.3);
}

TEST(SignalMap, CommandsAreOffUnlessEnabled) {
  const CommandSettings off = parse_sim_config(kBase, kFile).commands;
  EXPECT_FALSE(off.enabled);
  EXPECT_TRUE(off.url.empty());
  EXPECT_TRUE(off.key_file.empty());
  EXPECT_EQ(off.max_clock_offset_s, 5.0);
  const CommandSettings on =
      parse_sim_config(std::string(kBase) +
                           "commands: {enabled: true, url: 'udpm://239.255.76.68:7668?ttl=0', "
                           "key_file: keys/command.key, max_clock_offset_s: 2}\n",
                       kFile)
          .commands;
  EXPECT_TRUE(on.enabled);
  EXPECT_EQ(on.url, "udpm://239.255.76.68:7668?ttl=0");
  EXPECT_EQ(on.key_file, kFile.parent_path() / "keys" / "command.key");  // beside the YAML
  EXPECT_EQ(on.max_clock_offset_s, 2.0);
  expect_error(std::string(kBase) + "commands: {enabled: yes please}\n", 12, "key 'enabled'");
  expect_error(std::string(kBase) + "commands: {key: k}\n", 12, "unknown key 'key'");
  expect_error(std::string(kBase) + "commands: {max_clock_offset_s: 0}\n", 12,
               "key 'max_clock_offset_s'");
  expect_error(std::string(kBase) + "commands: {max_clock_offset_s: 1e9}\n", 12, "at most 3600 s");
}

TEST(SignalMap, InputSentByTheSimulatorIsRejected) {
  expect_error(replace(kBase, "message: ECU_TorqueCmd", "message: SIM_Status"), 4,
               "cannot be an input");
}

TEST(SignalMap, OutputOfTheEcuIsRejected) {
  expect_error(replace(kBase, "message: SIM_WheelSpeeds", "message: ECU_BrakeCmd"), 9,
               "neither SIM nor a simulated node");
}

TEST(SignalMap, OneInputMappedTwiceIsRejected) {
  const std::string twice =
      replace(kBase, "      - {signal: TorqueCmd_FL, input: drive_torque_fl}\n",
              "      - {signal: TorqueCmd_FL, input: drive_torque_fl}\n"
              "      - {signal: TorqueCmd_FR, input: drive_torque_fl}\n");
  expect_error(twice, 8, "mapped twice");
}

TEST(SignalMap, EchoOfAnInputWithoutCounterIsRejected) {
  const std::string text =
      replace(kBase, "      - {signal: WheelSpeed_FL, output: wheel_speed_fl}\n",
              "      - {signal: WheelSpeed_FL, output: wheel_speed_fl}\n"
              "  - message: SIM_Status\n"
              "    signals:\n"
              "      - {signal: EchoCounter, output: echo_counter, echo: ECU_BrakeCmd}\n");
  expect_error(text, 14, "is not one of the inputs");
}

TEST(SignalMap, RealismOnlyOnMeasuredOutputs) {
  EXPECT_EQ(error_of(replace(kBase, "output: wheel_speed_fl}",
                             "output: wheel_speed_fl, noise_std: 0.1, seed: 3, delay_ticks: 2}")),
            "");
  const std::string status =
      replace(kBase, "      - {signal: WheelSpeed_FL, output: wheel_speed_fl}\n",
              "      - {signal: WheelSpeed_FL, output: wheel_speed_fl}\n"
              "  - message: SIM_Status\n"
              "    signals:\n"
              "      - {signal: TickCounter, output: tick_counter, bias: 1}\n");
  expect_error(status, 14, "measured outputs only");
}

TEST(SignalMap, TimeoutShorterThanThePeriodIsRejected) {
  expect_error(replace(kBase, "  - message: ECU_TorqueCmd\n",
                       "  - message: ECU_TorqueCmd\n    timeout_ms: 0.5\n"),
               4, "shorter than the loop period");
}

}  // namespace
}  // namespace hil::rt::test
