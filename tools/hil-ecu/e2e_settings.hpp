#pragma once
// The end-to-end protection of each message (counter, checksum, algorithm,
// data IDs), read from the simulator's configuration so that both ends of the
// bus agree: the `e2e:` map of config/hil.yaml, keyed by DBC message name.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <map>
#include <string>

#include "hil/dbc/e2e.hpp"

namespace hil::ecu {

using E2eSettings = std::map<std::string, dbc::E2eConfig, std::less<>>;

// Throws std::runtime_error naming the file, line and key on bad input.
E2eSettings load_e2e_settings(const std::filesystem::path& yaml_file);
E2eSettings parse_e2e_settings(const YAML::Node& e2e_map, const std::string& file_name);

}  // namespace hil::ecu
