#pragma once
// Where the tool's tire comes from: a .tir file (PAC2002) or the `tire:` node of a
// vehicle YAML file (simplified Pacejka or PAC2002, via load_tire_model()).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hil/model/tire_model.hpp"

namespace hil::tools {

struct LoadedTire {
  std::shared_ptr<const model::TireModel> model;
  std::optional<double> nominal_load_N;  // FNOMIN of a PAC2002 tire
  std::vector<std::string> notes;        // the .tir reader's warnings
};

// Throws model::ConfigError naming the file, line and key.
LoadedTire load_tir_tire(const std::string& tir_file);
LoadedTire load_vehicle_tire(const std::string& vehicle_yaml, const std::string& tire_key);

}  // namespace hil::tools
