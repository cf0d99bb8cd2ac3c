#include "tire_source.hpp"

#include <yaml-cpp/yaml.h>

#include "hil/model/config_error.hpp"
#include "hil/model/pac2002.hpp"
#include "hil/model/tir_file.hpp"
#include "hil/model/tire_factory.hpp"

namespace hil::tools {

LoadedTire load_tir_tire(const std::string& tir_file) {
  model::TirFile file = model::read_tir_file(tir_file);
  LoadedTire tire;
  tire.nominal_load_N = file.parameters.FNOMIN;
  tire.notes = std::move(file.warnings);
  tire.model = std::make_unique<model::Pac2002Tire>(file.parameters, "pac2002:" + tir_file);
  return tire;
}

LoadedTire load_vehicle_tire(const std::string& vehicle_yaml, const std::string& tire_key) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(vehicle_yaml);
  } catch (const YAML::BadFile&) {
    throw model::ConfigError(vehicle_yaml + ": cannot open the vehicle file");
  } catch (const YAML::Exception& e) {
    throw model::ConfigError(vehicle_yaml + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  const YAML::Node node = root[tire_key];
  if (!node || !node.IsMap()) {
    throw model::ConfigError(vehicle_yaml + ": key '" + tire_key + "': expected a tire mapping");
  }
  LoadedTire tire;
  tire.model = model::load_tire_model(node, vehicle_yaml);
  if (const auto* pac2002 = dynamic_cast<const model::Pac2002Tire*>(tire.model.get())) {
    tire.nominal_load_N = pac2002->parameters().FNOMIN;
  }
  return tire;
}

}  // namespace hil::tools
