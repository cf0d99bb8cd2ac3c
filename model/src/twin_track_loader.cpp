// Reads a twin_track vehicle file (config/vehicles/ctu_twintrack.yaml documents
// every key) into TwinTrackParams and builds the model with its tires.
#include <yaml-cpp/yaml.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <numbers>

#include "hil/model/config_error.hpp"
#include "hil/model/twin_track.hpp"
#include "model_loaders.hpp"
#include "powertrain_loader.hpp"
#include "tire_section.hpp"
#include "yaml_section.hpp"

namespace hil::model {
namespace {

using detail::Range;
using detail::YamlSection;

constexpr double kDegToRad = std::numbers::pi / 180.0;

void read_body(YamlSection s, TwinTrackParams& p) {
  p.mass_kg = s.number("mass_kg", Range::kPositive);
  p.inertia_kgm2 = s.matrix3("inertia_kgm2");
  const Eigen::Matrix3d& J = p.inertia_kgm2;
  if (!J.isApprox(J.transpose()) || J.llt().info() != Eigen::Success) {
    s.fail("inertia_kgm2", "expected a symmetric positive definite inertia matrix");
  }
  const double wheelbase = s.number("wheelbase_m", Range::kPositive);
  p.cg_to_front_axle_m = s.number("cg_to_front_axle_m", Range::kPositive);
  if (!(p.cg_to_front_axle_m < wheelbase)) {
    s.fail("cg_to_front_axle_m", "expected a distance shorter than the wheelbase");
  }
  p.cg_to_rear_axle_m = wheelbase - p.cg_to_front_axle_m;
  p.cg_to_left_track_m = s.number("cg_to_left_track_m", Range::kPositive);
  p.cg_to_right_track_m = s.number("cg_to_right_track_m", Range::kPositive);
  p.cg_to_spring_anchor_m = s.number("cg_to_spring_anchor_m", Range::kNonNegative);
  p.imu_position_m = s.vector3_or("imu_position_m", Eigen::Vector3d::Zero());
  p.gravity_mps2 = s.number_or("gravity_mps2", p.gravity_mps2, Range::kNonNegative);
  s.reject_unknown_keys();
}

void read_aero(YamlSection s, TwinTrackParams& p) {
  p.drag_coefficient = s.number("drag_coefficient", Range::kNonNegative);
  p.frontal_area_m2 = s.number("frontal_area_m2", Range::kNonNegative);
  p.air_density_kgpm3 = s.number("air_density_kgpm3", Range::kNonNegative);
  p.aero_centre_of_pressure_m = s.vector3_or("centre_of_pressure_m", Eigen::Vector3d::Zero());
  s.reject_unknown_keys();
}

void read_suspension(YamlSection s, TwinTrackParams& p) {
  p.spring_free_length_m = s.number("spring_free_length_m", Range::kPositive);
  p.spring_stiffness_front_Npm = s.number("spring_stiffness_front_Npm", Range::kPositive);
  p.spring_stiffness_rear_Npm = s.number("spring_stiffness_rear_Npm", Range::kPositive);
  p.damping_front_Nspm = s.number("damping_front_Nspm", Range::kNonNegative);
  p.damping_rear_Nspm = s.number("damping_rear_Nspm", Range::kNonNegative);
  s.reject_unknown_keys();
}

void read_wheels(YamlSection s, TwinTrackParams& p) {
  p.wheel_radius_m = s.number("radius_m", Range::kPositive);
  p.wheel_inertia_kgm2 = s.number("inertia_kgm2", Range::kPositive);
  p.rolling_resistance_coefficient =
      s.number("rolling_resistance_coefficient", Range::kNonNegative);
  s.reject_unknown_keys();
}

void read_steering(YamlSection s, TwinTrackParams& p) {
  const double ratio = s.number("ratio", Range::kPositive);
  p.steering.max_road_wheel_angle_rad =
      s.number("max_handwheel_angle_deg", Range::kPositive) * kDegToRad / ratio;
  p.steering.max_road_wheel_rate_radps =
      s.number("max_handwheel_rate_degps", Range::kPositive) * kDegToRad / ratio;
  s.reject_unknown_keys();
}

void read_tire_transient(YamlSection s, TwinTrackParams& p) {
  TireTransientParams& t = p.tire_transient;
  t.relaxation_length_x_m = s.number("relaxation_length_x_m", Range::kPositive);
  t.relaxation_length_y_m = s.number("relaxation_length_y_m", Range::kPositive);
  t.low_speed_damping_x_s_per_m = s.number("low_speed_damping_x_s_per_m", Range::kNonNegative);
  t.low_speed_damping_y_s_per_m = s.number("low_speed_damping_y_s_per_m", Range::kNonNegative);
  t.fade_speed_mps = s.number("fade_speed_mps", Range::kPositive);
  s.reject_unknown_keys();
}

void read_integration(YamlSection s, TwinTrackParams& p) {
  p.max_substep_s = s.number("max_substep_s", Range::kPositive);
  if (p.max_substep_s > 0.002) s.fail("max_substep_s", "expected at most 0.002 s (stability)");
  p.max_step_s = s.number_or("max_step_s", p.max_step_s, Range::kPositive);
  if (p.max_step_s < p.max_substep_s) s.fail("max_step_s", "expected at least max_substep_s");
  s.reject_unknown_keys();
}

}  // namespace

std::unique_ptr<VehicleModel> load_twin_track_model(const YAML::Node& root,
                                                    const std::filesystem::path& yaml_file) {
  YamlSection top(root, yaml_file, "");
  top.accept("model");
  if (top.has("name")) top.text("name");
  TwinTrackParams p;
  read_body(top.section("body"), p);
  read_aero(top.section("aero"), p);
  read_suspension(top.section("suspension"), p);
  read_wheels(top.section("wheels"), p);
  p.powertrain = detail::read_powertrain_section(top.section("powertrain"));
  read_steering(top.section("steering"), p);
  read_tire_transient(top.section("tire_transient"), p);
  read_integration(top.section("integration"), p);
  // One tire for all wheels, or a different one on the rear axle (staggered fitment).
  std::shared_ptr<const TireModel> front =
      detail::load_tire_section(top.section("tire").node(), yaml_file, "tire");
  std::shared_ptr<const TireModel> rear = front;
  if (top.has("tire_rear")) {
    rear = detail::load_tire_section(top.section("tire_rear").node(), yaml_file, "tire_rear");
  }
  top.reject_unknown_keys();
  return std::make_unique<TwinTrackModel>(p, front, rear);
}

}  // namespace hil::model
