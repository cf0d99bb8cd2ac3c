#include "test_support.hpp"

#include <cmath>

namespace hil::model::test {

TwinTrackParams original_params() {
  TwinTrackParams p;
  p.mass_kg = 1300.0;
  p.inertia_kgm2 = Eigen::Vector3d(200.0, 1300.0, 1400.0).asDiagonal();
  p.cg_to_front_axle_m = 1.3725;
  p.cg_to_rear_axle_m = 1.3725;
  p.cg_to_left_track_m = 0.85;
  p.cg_to_right_track_m = 0.85;
  p.cg_to_spring_anchor_m = 0.25;
  p.spring_free_length_m = 0.30;
  p.spring_stiffness_front_Npm = 30000.0;
  p.spring_stiffness_rear_Npm = 40000.0;
  p.damping_front_Nspm = 8000.0;
  p.damping_rear_Nspm = 8000.0;
  p.wheel_radius_m = 0.33;
  p.wheel_inertia_kgm2 = 1.0;
  p.rolling_resistance_coefficient = 0.0113;
  p.drag_coefficient = 0.18;
  p.frontal_area_m2 = 2.0;
  p.air_density_kgpm3 = 1.22;
  p.gravity_mps2 = kGravity;
  p.powertrain.driven = {true, true, true, true};
  p.powertrain.max_torque_Nm = {1200.0, 1200.0, 2000.0, 2000.0};
  p.powertrain.torque_rate_limit_Nmps = 60000.0;
  p.powertrain.power_limit_mode = PowerLimitMode::kPerWheel;
  p.powertrain.power_limit_W = {150e3, 150e3, 200e3, 200e3};
  p.steering.max_road_wheel_angle_rad = 720.0 / 12.0 * M_PI / 180.0;
  p.steering.max_road_wheel_rate_radps = 25000.0 / 12.0 * M_PI / 180.0;
  return p;
}

SimplifiedPacejkaParams original_tire() {
  SimplifiedPacejkaParams t;
  t.nominal_load_N = 4000.0;
  t.Fx = {7.0, 1.6, 8600.0, -0.5};
  t.Fy = {-8.11, 1.3, 7800.0, 0.2};
  t.Mz = {-15.11, 1.4413, 369.9, 0.22279};
  return t;
}

std::shared_ptr<const SimplifiedPacejka> make_tire(const SimplifiedPacejkaParams& p) {
  return std::make_shared<const SimplifiedPacejka>(p);
}

std::unique_ptr<TwinTrackModel> make_model(const TwinTrackParams& p,
                                           const SimplifiedPacejkaParams& front,
                                           const SimplifiedPacejkaParams& rear) {
  return std::make_unique<TwinTrackModel>(p, make_tire(front), make_tire(rear));
}

std::unique_ptr<TwinTrackModel> make_original_model() {
  return make_model(original_params(), original_tire(), original_tire());
}

bool run(TwinTrackModel& model, const VehicleInputs& in, double duration_s, double dt_s) {
  const long steps = std::lround(duration_s / dt_s);
  for (long k = 0; k < steps; ++k) {
    if (model.step(in, dt_s) != StepStatus::kOk) return false;
  }
  return true;
}

}  // namespace hil::model::test
