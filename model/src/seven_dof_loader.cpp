// Reads a seven_dof.yaml vehicle file (keys documented in config/vehicles/seven_dof.yaml).
#include <yaml-cpp/yaml.h>

#include <memory>
#include <stdexcept>

#include "hil/model/seven_dof.hpp"
#include "model_loaders.hpp"
#include "seven_dof_config_reader.hpp"

namespace hil::model {
namespace {

MagicFormulaCoefficients read_magic_formula(const ConfigMap& m) {
  m.allow_only({"B", "C", "D_N", "E"});
  MagicFormulaCoefficients c;
  c.B = m.positive("B");  // restoring (ISO-W) convention: B > 0
  c.C = m.positive("C");
  c.D_N = m.positive("D_N");
  c.E = m.number("E", -1.0, 1.0);
  return c;
}

SevenDofParams read_params(const ConfigMap& root) {
  root.allow_only({"model",
                   "name",
                   "description",
                   "wheel_set",
                   "mass_kg",
                   "yaw_inertia_kgm2",
                   "cg_to_front_axle_m",
                   "cg_to_rear_axle_m",
                   "track_m",
                   "cg_height_m",
                   "lateral_transfer_front_share",
                   "gravity_mps2",
                   "wheel",
                   "rolling_resistance",
                   "aero",
                   "tire",
                   "drive_limits",
                   "low_speed_mps",
                   "max_substep_s",
                   "imu_position_m"});
  SevenDofParams p;
  if (root.has("wheel_set")) {
    p.wheel_set = root.choice("wheel_set", {"four_wheels", "single_rear_wheel"}) == "four_wheels"
                      ? SevenDofWheelSet::kFourWheels
                      : SevenDofWheelSet::kSingleRearWheel;
  }
  p.mass_kg = root.positive("mass_kg");
  p.yaw_inertia_kgm2 = root.positive("yaw_inertia_kgm2");
  p.cg_to_front_axle_m = root.positive("cg_to_front_axle_m");
  p.cg_to_rear_axle_m = root.positive("cg_to_rear_axle_m");
  p.track_m = root.positive("track_m");
  p.cg_height_m = root.number("cg_height_m", 0.0, ConfigMap::kInf);
  if (root.has("lateral_transfer_front_share")) {
    if (p.wheel_set == SevenDofWheelSet::kSingleRearWheel) {
      root.fail("lateral_transfer_front_share",
                "the single rear wheel takes no lateral transfer; the front share is l_r / L");
    }
    p.lateral_transfer_front_share = root.number("lateral_transfer_front_share", 0.0, 1.0);
  }
  p.gravity_mps2 = root.positive_or("gravity_mps2", p.gravity_mps2);

  const ConfigMap wheel = root.map("wheel");
  wheel.allow_only({"radius_m", "rolling_radius_m", "inertia_kgm2"});
  p.wheel_radius_m = wheel.positive("radius_m");
  p.rolling_radius_m = wheel.positive_or("rolling_radius_m", p.wheel_radius_m);
  p.wheel_inertia_kgm2 = wheel.positive("inertia_kgm2");
  p.rolling_resistance = root.number_or("rolling_resistance", 0.0, 0.0, 1.0);

  if (const auto aero = root.map_if_present("aero")) {
    aero->allow_only({"drag_area_m2", "air_density_kgpm3"});
    p.drag_area_m2 = aero->number("drag_area_m2", 0.0, ConfigMap::kInf);
    p.air_density_kgpm3 = aero->positive_or("air_density_kgpm3", p.air_density_kgpm3);
  }

  const ConfigMap tire = root.map("tire");
  tire.allow_only({"type", "nominal_load_N", "longitudinal", "lateral", "friction_ellipse"});
  if (tire.has("type")) tire.choice("type", {"magic_formula"});
  p.tire_nominal_load_N = tire.positive("nominal_load_N");
  p.longitudinal = read_magic_formula(tire.map("longitudinal"));
  p.lateral = read_magic_formula(tire.map("lateral"));
  p.friction_ellipse = tire.flag_or("friction_ellipse", true);

  if (const auto limits = root.map_if_present("drive_limits")) {
    limits->allow_only({"max_torque_Nm", "max_power_W"});
    if (limits->has("max_torque_Nm")) {
      p.max_drive_torque_Nm = limits->per_wheel("max_torque_Nm", ConfigMap::kInf, 0.0);
    }
    if (limits->has("max_power_W")) {
      p.max_drive_power_W = limits->per_wheel("max_power_W", ConfigMap::kInf, 0.0);
    }
  }
  p.low_speed_mps = root.positive_or("low_speed_mps", p.low_speed_mps);
  p.max_substep_s = root.positive_or("max_substep_s", p.max_substep_s);
  if (root.has("imu_position_m")) {
    const std::vector<double> v = root.numbers("imu_position_m", 3);
    p.imu_position_m = Eigen::Vector3d(v[0], v[1], v[2]);
  }
  return p;
}

}  // namespace

std::unique_ptr<VehicleModel> load_seven_dof_model(const YAML::Node& root,
                                                   const std::filesystem::path& yaml_file) {
  const SevenDofParams params = read_params(ConfigMap(root, yaml_file, ""));
  try {
    return std::make_unique<SevenDofModel>(params);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(yaml_file.string() + ": " + e.what());
  }
}

}  // namespace hil::model
