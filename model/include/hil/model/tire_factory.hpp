#pragma once
// Builds a tire model from the `tire:` node of a vehicle YAML file.
//   type: simplified  -> constant B, C, D, E for Fx, Fy, Mz, load-scaled, friction ellipse
//   type: pac2002     -> file: path to a .tir file, relative to base_dir
// Throws ConfigError naming the file, line and key.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "hil/model/config_error.hpp"
#include "hil/model/tire_model.hpp"

namespace YAML {
class Node;
}

namespace hil::model {

std::unique_ptr<TireModel> load_tire_model(const YAML::Node& tire_node,
                                           const std::filesystem::path& yaml_file);

// Loads a .tir (MF-Tyre / PAC2002) file directly (model/src/tir_loader.cpp). The
// reader's notes (absent keys and the defaults taken, skipped sections) go to
// `warnings` if given, else to std::clog, so that none is lost.
std::unique_ptr<TireModel> load_tir_file(const std::filesystem::path& tir_file,
                                         std::vector<std::string>* warnings = nullptr);

}  // namespace hil::model
