#include "e2e_settings.hpp"

#include <stdexcept>

namespace hil::ecu {

namespace {

[[noreturn]] void fail(const std::string& file, const YAML::Node& node, const std::string& what) {
  throw std::runtime_error(file + ":" + std::to_string(node.Mark().line + 1) + ": " + what);
}

dbc::ChecksumAlgorithm parse_algorithm(const std::string& file, const YAML::Node& node) {
  const auto text = node.as<std::string>();
  if (text == "none") return dbc::ChecksumAlgorithm::kNone;
  if (text == "crc8_sae_j1850") return dbc::ChecksumAlgorithm::kCrc8SaeJ1850;
  if (text == "autosar_profile1") return dbc::ChecksumAlgorithm::kAutosarProfile1;
  if (text == "autosar_profile2") return dbc::ChecksumAlgorithm::kAutosarProfile2;
  if (text == "byte_sum") return dbc::ChecksumAlgorithm::kByteSum;
  if (text == "nibble_sum") return dbc::ChecksumAlgorithm::kNibbleSum;
  if (text == "xor") return dbc::ChecksumAlgorithm::kXor;
  fail(file, node,
       "unknown checksum algorithm '" + text +
           "': expected none, crc8_sae_j1850, autosar_profile1, autosar_profile2, byte_sum, "
           "nibble_sum or xor");
}

}  // namespace

E2eSettings parse_e2e_settings(const YAML::Node& e2e_map, const std::string& file_name) {
  E2eSettings settings;
  if (!e2e_map) return settings;
  if (!e2e_map.IsMap()) fail(file_name, e2e_map, "e2e: expected a map of message name to settings");
  for (const auto& entry : e2e_map) {
    const auto message = entry.first.as<std::string>();
    const YAML::Node& node = entry.second;
    if (!node.IsMap()) fail(file_name, node, "e2e." + message + ": expected a map");
    dbc::E2eConfig config;
    try {
      for (const auto& field : node) {
        const auto key = field.first.as<std::string>();
        const YAML::Node& value = field.second;
        if (key == "counter") {
          config.counter_signal = value.as<std::string>();
        } else if (key == "checksum") {
          config.checksum_signal = value.as<std::string>();
        } else if (key == "algorithm") {
          config.algorithm = parse_algorithm(file_name, value);
        } else if (key == "data_id") {
          config.data_id = value.as<std::uint16_t>();
        } else if (key == "data_id_list") {
          config.data_id_list = value.as<std::vector<std::uint8_t>>();
        } else if (key == "max_counter_jump") {
          config.max_counter_jump = value.as<std::uint32_t>();
        } else {
          fail(file_name, field.first,
               "e2e." + message + ": unknown key '" + key +
                   "' (expected counter, checksum, algorithm, data_id, data_id_list, "
                   "max_counter_jump)");
        }
      }
    } catch (const YAML::BadConversion& error) {
      fail(file_name, node, "e2e." + message + ": " + error.msg);
    }
    settings.emplace(message, std::move(config));
  }
  return settings;
}

E2eSettings load_e2e_settings(const std::filesystem::path& yaml_file) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(yaml_file.string());
  } catch (const YAML::Exception& error) {
    throw std::runtime_error(yaml_file.string() + ": " + error.what());
  }
  return parse_e2e_settings(root["e2e"], yaml_file.string());
}

}  // namespace hil::ecu
