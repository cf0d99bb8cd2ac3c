#pragma once
// Private: builds a tire model from a tire mapping whose key path in the vehicle
// file is given (e.g. "tire" or "tire_rear"), for readable errors.
#include <filesystem>
#include <memory>
#include <string>

#include "hil/model/tire_model.hpp"

namespace YAML {
class Node;
}

namespace hil::model::detail {

std::unique_ptr<TireModel> load_tire_section(const YAML::Node& tire_node,
                                             const std::filesystem::path& yaml_file,
                                             const std::string& key_path);

}  // namespace hil::model::detail
