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

// An unsigned integer (decimal or 0x hex) no larger than max.
unsigned long bounded(const std::string& file, const YAML::Node& node, unsigned long max) {
  const auto value = node.as<unsigned long>();
  if (value > max)
    fail(file, node, "value " + std::to_string(value) + " above " + std::to_string(max));
  return value;
}

dbc::E2eConfig parse_one(const YAML::Node& node, const std::string& message,
                         const std::string& file_name) {
  if (!node.IsMap()) fail(file_name, node, message + ".e2e: expected a map");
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
        config.data_id = static_cast<std::uint16_t>(bounded(file_name, value, 0xFFFF));
      } else if (key == "data_id_list") {
        if (!value.IsSequence())
          fail(file_name, value, message + ".e2e.data_id_list: expected a list");
        for (const auto& id : value) {
          config.data_id_list.push_back(static_cast<std::uint8_t>(bounded(file_name, id, 0xFF)));
        }
      } else if (key == "max_counter_jump") {
        config.max_counter_jump = static_cast<std::uint32_t>(bounded(file_name, value, 15));
      } else {
        fail(file_name, field.first,
             message + ".e2e: unknown key '" + key +
                 "' (expected counter, checksum, algorithm, data_id, data_id_list, "
                 "max_counter_jump)");
      }
    }
  } catch (const YAML::BadConversion& error) {
    fail(file_name, node, message + ".e2e: " + error.msg);
  }
  return config;
}

}  // namespace

E2eSettings parse_e2e_settings(const YAML::Node& root, const std::string& file_name) {
  E2eSettings settings;
  for (const char* section : {"inputs", "outputs"}) {
    const YAML::Node list = root[section];
    if (!list) continue;
    if (!list.IsSequence()) fail(file_name, list, std::string(section) + ": expected a list");
    for (const auto& entry : list) {
      const YAML::Node name = entry["message"];
      const YAML::Node e2e = entry["e2e"];
      if (!name || !e2e) continue;
      settings.emplace(name.as<std::string>(), parse_one(e2e, name.as<std::string>(), file_name));
    }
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
  return parse_e2e_settings(root, yaml_file.string());
}

std::filesystem::path dbc_of_config(const std::filesystem::path& yaml_file) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(yaml_file.string());
  } catch (const YAML::Exception& error) {
    throw std::runtime_error(yaml_file.string() + ": " + error.what());
  }
  if (!root["dbc"]) throw std::runtime_error(yaml_file.string() + ": no dbc: key");
  return yaml_file.parent_path() / root["dbc"].as<std::string>();
}

}  // namespace hil::ecu
