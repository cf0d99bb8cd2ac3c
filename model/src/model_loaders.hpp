#pragma once
// Private: one loader per vehicle model, each reading its own part of a vehicle
// YAML file. vehicle_factory.cpp picks one by the `model:` key.
#include <filesystem>
#include <memory>

#include "hil/model/vehicle_model.hpp"

namespace YAML {
class Node;
}

namespace hil::model {

// twin_track.yaml style files (twin-track 16-state model). Throws ConfigError.
std::unique_ptr<VehicleModel> load_twin_track_model(const YAML::Node& root,
                                                    const std::filesystem::path& yaml_file);
// seven_dof.yaml style files (7-DOF model). Throws ConfigError.
std::unique_ptr<VehicleModel> load_seven_dof_model(const YAML::Node& root,
                                                   const std::filesystem::path& yaml_file);

}  // namespace hil::model
