// The E2E settings hil-ecu reads from hil-sim's configuration, so both ends agree.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "e2e_settings.hpp"

namespace hil::ecu {
namespace {

TEST(E2eSettings, ReadsTheDefaultConfiguration) {
  const E2eSettings settings = load_e2e_settings("config/hil.yaml");
  const auto& torque = settings.at("ECU_TorqueCmd");
  EXPECT_EQ(torque.algorithm, dbc::ChecksumAlgorithm::kCrc8SaeJ1850);
  EXPECT_EQ(torque.counter_signal, "TorqueCmd_Counter");
  EXPECT_EQ(torque.checksum_signal, "TorqueCmd_CRC");
  EXPECT_EQ(torque.max_counter_jump, 3u);
  const auto& brake = settings.at("ECU_BrakeCmd");
  EXPECT_EQ(brake.algorithm, dbc::ChecksumAlgorithm::kAutosarProfile1);
  EXPECT_EQ(brake.data_id, 0x0101);
  const auto& steer = settings.at("ECU_SteerCmd");
  EXPECT_EQ(steer.algorithm, dbc::ChecksumAlgorithm::kAutosarProfile2);
  ASSERT_EQ(steer.data_id_list.size(), 16u);
  EXPECT_EQ(steer.data_id_list[0], 0x10);
  EXPECT_EQ(steer.data_id_list[15], 0x1F);
  EXPECT_EQ(settings.at("SIM_Status").counter_signal, "SimStatus_Counter");
  EXPECT_EQ(settings.at("SIM_Status").algorithm, dbc::ChecksumAlgorithm::kNone);
  EXPECT_EQ(dbc_of_config("config/hil.yaml"), std::filesystem::path("config/hil.dbc"));
}

std::string error_of(const char* yaml) {
  try {
    parse_e2e_settings(YAML::Load(yaml), "test.yaml");
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "no error";
}

TEST(E2eSettings, BadEntriesNameFileLineAndKey) {
  const std::string algorithm = error_of(
      "inputs:\n"
      "  - message: ECU_TorqueCmd\n"
      "    e2e: {algorithm: crc99, counter: TorqueCmd_Counter}\n");
  EXPECT_NE(algorithm.find("test.yaml:3"), std::string::npos) << algorithm;
  EXPECT_NE(algorithm.find("crc99"), std::string::npos) << algorithm;
  const std::string key = error_of(
      "outputs:\n"
      "  - message: SIM_Status\n"
      "    e2e: {countr: SimStatus_Counter}\n");
  EXPECT_NE(key.find("countr"), std::string::npos) << key;
  const std::string range = error_of(
      "inputs:\n"
      "  - message: ECU_SteerCmd\n"
      "    e2e: {data_id_list: [1, 2, 300]}\n");
  EXPECT_NE(range.find("300"), std::string::npos) << range;
  EXPECT_NE(error_of("inputs: {a: 1}\n").find("expected a list"), std::string::npos);
}

}  // namespace
}  // namespace hil::ecu
