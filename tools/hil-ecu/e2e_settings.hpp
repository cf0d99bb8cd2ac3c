#pragma once
// The end-to-end protection of each message (counter, checksum, algorithm,
// data IDs), read from the simulator's configuration so that both ends of the
// bus agree: the `e2e:` of each entry of `inputs:` and `outputs:` in config/hil.yaml
// (keys: algorithm, counter, checksum, data_id, data_id_list, max_counter_jump).
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <map>
#include <string>

#include "hil/dbc/e2e.hpp"

namespace hil::ecu {

using E2eSettings = std::map<std::string, dbc::E2eConfig, std::less<>>;

// Throws std::runtime_error naming the file, line and key on bad input.
E2eSettings load_e2e_settings(const std::filesystem::path& yaml_file);
E2eSettings parse_e2e_settings(const YAML::Node& config_root, const std::string& file_name);
// The DBC named by the configuration's `dbc:` key, relative to the configuration file.
std::filesystem::path dbc_of_config(const std::filesystem::path& yaml_file);

}  // namespace hil::ecu
