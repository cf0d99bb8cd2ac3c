#pragma once
// Parameters the tests build in code (so each test states what it relies on), and a driver
// loop helper.
#include "hil/model/seven_dof.hpp"

namespace hil::model::test {

// The default vehicle's mass and geometry with the spec README's tire constants, no
// resistances, no drive limits.
inline SevenDofParams plain_vehicle() {
  SevenDofParams p;
  p.mass_kg = 1300.0;
  p.yaw_inertia_kgm2 = 1400.0;
  p.cg_to_front_axle_m = 1.3725;
  p.cg_to_rear_axle_m = 1.3725;
  p.track_m = 1.7;
  p.cg_height_m = 0.5;
  p.wheel_radius_m = 0.33;
  p.rolling_radius_m = 0.33;
  p.wheel_inertia_kgm2 = 1.0;
  p.rolling_resistance = 0.0;
  p.drag_area_m2 = 0.0;
  p.longitudinal = {7.0, 1.6, 8600.0, -0.5};
  p.lateral = {8.11, 1.3, 7800.0, 0.2};
  p.tire_nominal_load_N = 4000.0;
  p.friction_ellipse = true;
  return p;
}

// The text's own case: fl, fr and one rear wheel with the whole rear-axle load.
inline SevenDofParams text_vehicle() {
  SevenDofParams p = plain_vehicle();
  p.wheel_set = SevenDofWheelSet::kSingleRearWheel;
  p.friction_ellipse = false;
  return p;
}

inline VehicleInputs steer_front(double angle_rad) {
  VehicleInputs in;
  in.steer_angle_rad[kFrontLeft] = angle_rad;
  in.steer_angle_rad[kFrontRight] = angle_rad;
  return in;
}

}  // namespace hil::model::test
