// Reads a seven_dof.yaml vehicle file (keys documented in config/vehicles/seven_dof.yaml).
#include <yaml-cpp/yaml.h>

#include <memory>
#include <stdexcept>

#include "hil/model/config_error.hpp"
#include "hil/model/seven_dof.hpp"
#include "model_loaders.hpp"
#include "powertrain_loader.hpp"
#include "yaml_section.hpp"

namespace hil::model {
namespace {

using detail::Range;
using detail::YamlSection;

MagicFormulaCoefficients read_magic_formula(YamlSection s) {
  MagicFormulaCoefficients c;
  c.B = s.number("B", Range::kPositive);  // restoring (ISO-W) convention: B > 0
  c.C = s.number("C", Range::kPositive);
  c.D_N = s.number("D_N", Range::kPositive);
  c.E = s.number("E");
  if (c.E < -1.0 || c.E > 1.0) s.fail("E", "expected a number in [-1, 1]");
  s.reject_unknown_keys();
  return c;
}

void read_tire(YamlSection s, SevenDofParams& p) {
  if (s.has("type") && s.text("type") != "magic_formula") {
    s.fail("type", "expected 'magic_formula' (the 7-DOF model's own tire, eqs. 14, 15), found '" +
                       s.text("type") + "'");
  }
  s.accept("type");
  p.tire_nominal_load_N = s.number("nominal_load_N", Range::kPositive);
  p.longitudinal = read_magic_formula(s.section("longitudinal"));
  p.lateral = read_magic_formula(s.section("lateral"));
  if (s.has("friction_ellipse")) {
    const std::string v = s.text("friction_ellipse");
    if (v != "true" && v != "false") s.fail("friction_ellipse", "expected true or false");
    p.friction_ellipse = v == "true";
  }
  s.reject_unknown_keys();
}

SevenDofParams read_params(YamlSection top) {
  top.accept("model");
  if (top.has("name")) top.text("name");
  SevenDofParams p;
  if (top.has("wheel_set")) {
    const std::string set = top.text("wheel_set");
    if (set == "four_wheels") {
      p.wheel_set = SevenDofWheelSet::kFourWheels;
    } else if (set == "single_rear_wheel") {
      p.wheel_set = SevenDofWheelSet::kSingleRearWheel;
    } else {
      top.fail("wheel_set", "expected 'four_wheels' or 'single_rear_wheel', found '" + set + "'");
    }
  }
  p.mass_kg = top.number("mass_kg", Range::kPositive);
  p.yaw_inertia_kgm2 = top.number("yaw_inertia_kgm2", Range::kPositive);
  p.cg_to_front_axle_m = top.number("cg_to_front_axle_m", Range::kPositive);
  p.cg_to_rear_axle_m = top.number("cg_to_rear_axle_m", Range::kPositive);
  p.track_m = top.number("track_m", Range::kPositive);
  p.cg_height_m = top.number("cg_height_m", Range::kNonNegative);
  if (top.has("lateral_transfer_front_share")) {
    if (p.wheel_set == SevenDofWheelSet::kSingleRearWheel) {
      top.fail("lateral_transfer_front_share",
               "the single rear wheel takes no lateral transfer; the front share is l_r / L");
    }
    p.lateral_transfer_front_share = top.number("lateral_transfer_front_share");
    if (p.lateral_transfer_front_share < 0 || p.lateral_transfer_front_share > 1) {
      top.fail("lateral_transfer_front_share", "expected a number in [0, 1]");
    }
  }
  p.gravity_mps2 = top.number_or("gravity_mps2", p.gravity_mps2, Range::kPositive);

  YamlSection wheel = top.section("wheel");
  p.wheel_radius_m = wheel.number("radius_m", Range::kPositive);
  p.rolling_radius_m = wheel.number_or("rolling_radius_m", p.wheel_radius_m, Range::kPositive);
  p.wheel_inertia_kgm2 = wheel.number("inertia_kgm2", Range::kPositive);
  wheel.reject_unknown_keys();
  p.rolling_resistance = top.number_or("rolling_resistance", 0.0, Range::kNonNegative);

  if (top.has("aero")) {
    YamlSection aero = top.section("aero");
    p.drag_area_m2 = aero.number("drag_area_m2", Range::kNonNegative);
    p.air_density_kgpm3 =
        aero.number_or("air_density_kgpm3", p.air_density_kgpm3, Range::kPositive);
    aero.reject_unknown_keys();
  }
  read_tire(top.section("tire"), p);
  if (top.has("powertrain"))
    p.powertrain = detail::read_powertrain_section(top.section("powertrain"));
  p.low_speed_mps = top.number_or("low_speed_mps", p.low_speed_mps, Range::kPositive);
  p.max_substep_s = top.number_or("max_substep_s", p.max_substep_s, Range::kPositive);
  if (p.max_substep_s > 0.002) top.fail("max_substep_s", "expected at most 0.002 s (accuracy)");
  p.imu_position_m = top.vector3_or("imu_position_m", p.imu_position_m);
  top.reject_unknown_keys();
  return p;
}

}  // namespace

std::unique_ptr<VehicleModel> load_seven_dof_model(const YAML::Node& root,
                                                   const std::filesystem::path& yaml_file) {
  const SevenDofParams params = read_params(YamlSection(root, yaml_file, ""));
  try {
    return std::make_unique<SevenDofModel>(params);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(yaml_file.string() + ": " + e.what());
  }
}

}  // namespace hil::model
