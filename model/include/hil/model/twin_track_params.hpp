#pragma once
// Parameters of the twin-track model (twin-track text Table 3 plus what the text
// leaves implicit: spring free length, steering actuator, tire transient, IMU).
// SI units; body axes x forward, y left, z up, origin at the centre of gravity.
#include <Eigen/Core>

#include "hil/model/powertrain.hpp"

namespace hil::model {

struct SteeringActuatorParams {
  double max_road_wheel_angle_rad = 1.0471975511965976;   // 720 deg hand-wheel / ratio 12
  double max_road_wheel_rate_radps = 36.361026083215196;  // 25000 deg/s hand-wheel / 12
};

// Low-speed method: relaxation-length slip dynamics (tire deflection states) with a
// damping term that fades out above fade_speed_mps. See docs/model.md.
struct TireTransientParams {
  double relaxation_length_x_m = 0.2;
  double relaxation_length_y_m = 0.4;
  double low_speed_damping_x_s_per_m = 0.05;
  double low_speed_damping_y_s_per_m = 0.1;
  double fade_speed_mps = 3.0;
};

struct TwinTrackParams {
  double mass_kg = 1300.0;
  Eigen::Matrix3d inertia_kgm2 = Eigen::Vector3d(200.0, 1300.0, 1400.0).asDiagonal();
  double cg_to_front_axle_m = 1.3725;   // Lf
  double cg_to_rear_axle_m = 1.3725;    // Lr
  double cg_to_left_track_m = 0.85;     // Sl
  double cg_to_right_track_m = 0.85;    // Sr
  double cg_to_spring_anchor_m = 0.25;  // h: anchors at z = -h
  double spring_free_length_m = 0.30;   // anchor to wheel centre, unloaded
  double spring_stiffness_front_Npm = 30000.0;
  double spring_stiffness_rear_Npm = 40000.0;
  double damping_front_Nspm = 8000.0;
  double damping_rear_Nspm = 8000.0;
  double wheel_radius_m = 0.33;
  double wheel_inertia_kgm2 = 1.0;
  double rolling_resistance_coefficient = 0.0113;
  double drag_coefficient = 0.18;
  double frontal_area_m2 = 2.0;
  double air_density_kgpm3 = 1.22;
  Eigen::Vector3d aero_centre_of_pressure_m = Eigen::Vector3d::Zero();  // r_a
  Eigen::Vector3d imu_position_m = Eigen::Vector3d::Zero();
  double gravity_mps2 = 9.81;
  double max_substep_s = 0.001;  // integrator step bound; step(dt) sub-steps to this
  double max_step_s = 1.0;       // a larger dt (stalled loop) is rejected as input
  PowertrainParams powertrain{};
  SteeringActuatorParams steering{};
  TireTransientParams tire_transient{};

  double wheelbase_m() const { return cg_to_front_axle_m + cg_to_rear_axle_m; }
};

}  // namespace hil::model
