#include "hil/model/vehicle_factory.hpp"

#include <yaml-cpp/yaml.h>

#include <string>

#include "model_loaders.hpp"

namespace hil::model {

std::unique_ptr<VehicleModel> load_vehicle_model(const std::filesystem::path& vehicle_yaml) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(vehicle_yaml.string());
  } catch (const YAML::BadFile&) {
    throw ConfigError(vehicle_yaml.string() + ": cannot open the vehicle file");
  } catch (const YAML::Exception& e) {
    throw ConfigError(vehicle_yaml.string() + ":" + std::to_string(e.mark.line + 1) + ":" +
                      std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
  const YAML::Node kind = root["model"];
  if (!kind || !kind.IsScalar()) {
    throw ConfigError(vehicle_yaml.string() +
                      ": key 'model': expected 'twin_track' or 'seven_dof'");
  }
  const std::string name = kind.as<std::string>();
  if (name == "twin_track") return load_twin_track_model(root, vehicle_yaml);
  if (name == "seven_dof") return load_seven_dof_model(root, vehicle_yaml);
  throw ConfigError(vehicle_yaml.string() + ":" + std::to_string(kind.Mark().line + 1) +
                    ": key 'model': expected 'twin_track' or 'seven_dof', found '" + name + "'");
}

}  // namespace hil::model
