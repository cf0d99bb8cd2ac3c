#pragma once
// Builds the vehicle model a vehicle YAML file describes:
//   model: twin_track | seven_dof
//   tire: { type: simplified | pac2002, file: tires/xyz.tir (relative to the YAML), ... }
// plus the model's parameters. Throws ConfigError on any problem.
#include <filesystem>
#include <memory>

#include "hil/model/config_error.hpp"
#include "hil/model/vehicle_model.hpp"

namespace hil::model {

std::unique_ptr<VehicleModel> load_vehicle_model(const std::filesystem::path& vehicle_yaml);

}  // namespace hil::model
