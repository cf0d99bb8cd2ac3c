#pragma once
// Parameters of the 7-DOF model (states Vx, Vy, yaw rate, wheel spin; see docs/model-7dof.md).
// SI units; body axes x forward, y left, z up.
#include <Eigen/Core>
#include <cstdint>
#include <limits>

#include "hil/model/powertrain.hpp"
#include "hil/model/vehicle_model.hpp"

namespace hil::model {

// Constant-coefficient Magic Formula y = D sin(C atan(B x - E (B x - atan(B x)))), eqs. 14, 15.
// D is the peak at the nominal load; the model scales it linearly with the wheel load.
struct MagicFormulaCoefficients {
  double B = 0.0;
  double C = 0.0;
  double D_N = 0.0;
  double E = 0.0;
};

enum class SevenDofWheelSet : std::uint8_t {
  kFourWheels,       // fl, fr, rl, rr at the corners of the track
  kSingleRearWheel,  // the text's case: fl, fr and one rear wheel r on the centre line
};

struct SevenDofParams {
  SevenDofWheelSet wheel_set = SevenDofWheelSet::kFourWheels;
  double mass_kg = 1300.0;
  double yaw_inertia_kgm2 = 1400.0;
  double cg_to_front_axle_m = 1.3725;  // l_f
  double cg_to_rear_axle_m = 1.3725;   // l_r
  double track_m = 1.7;                // d
  double cg_height_m = 0.5;            // h_g
  // Share of the lateral load transfer taken by the front axle. The text's eqs. 11, 12 give the
  // front axle l_r / L of it (a negative value selects that default).
  double lateral_transfer_front_share = -1.0;
  double gravity_mps2 = 9.81;

  double wheel_radius_m = 0.33;    // R_wheel: lever arm of Fx on the wheel (eq. 4)
  double rolling_radius_m = 0.33;  // R_eff: slip ratio (eqs. 6, 7)
  double wheel_inertia_kgm2 = 1.0;
  double rolling_resistance = 0.0;  // f of eq. 4 (0 ignores it, as the text allows)

  // Aerodynamic drag at the CG, F = 1/2 rho Cd A Vx |Vx| (not in the text; 0 disables).
  double drag_area_m2 = 0.0;  // Cd * A
  double air_density_kgpm3 = 1.22;

  MagicFormulaCoefficients longitudinal;  // Fx(kappa)
  MagicFormulaCoefficients lateral;       // Fy(alpha), alpha in rad, ISO-W (restoring)
  double tire_nominal_load_N = 4000.0;
  // Limit the combined force to the ellipse (Fx/Dx)^2 + (Fy/Dy)^2 <= 1 (not in the text).
  bool friction_ellipse = true;

  // The drive-torque chain of the twin-track model (power limit, rate limit, saturation) on
  // the four wheel inputs. The default limits nothing and drives every wheel.
  PowertrainParams powertrain{{true, true, true, true},
                              {kInf, kInf, kInf, kInf},
                              kInf,
                              PowerLimitMode::kPerWheel,
                              {kInf, kInf, kInf, kInf}};

  // Below this speed the slip denominators are held at it (see docs/model-7dof.md).
  double low_speed_mps = 0.5;
  // Longest internal integration step; step(dt) sub-steps further where the tire/wheel
  // modes need it.
  double max_substep_s = 1e-3;

  Eigen::Vector3d imu_position_m = Eigen::Vector3d::Zero();  // from the CG, body axes

  static constexpr double kInf = std::numeric_limits<double>::infinity();
};

}  // namespace hil::model
