#pragma once
// Steady-state tire: forces and moments at the contact patch from load and slips.
// Axes and signs: ISO-W (TYDEX W), x forward along the wheel heading, y left, z up.
//   kappa > 0 when driving (wheel faster than ground), alpha > 0 when the contact
//   patch slides to the right (Vy < 0), so Fy > 0 (restoring) for alpha > 0 at small alpha.
// Every model converts its own file's or text's convention to this one at one place.
#include <string_view>

namespace hil::model {

struct TireInput {
  double Fz_N = 0.0;             // vertical load, >= 0 (0 means wheel in the air)
  double kappa = 0.0;            // longitudinal slip ratio
  double alpha_rad = 0.0;        // slip angle
  double gamma_rad = 0.0;        // inclination (camber) angle
  double Vx_mps = 0.0;           // longitudinal speed of the wheel centre
  double road_friction = 1.0;    // road friction scale (1 = the tire's own mu)
  // True when kappa and alpha come from transient (relaxation-length) states, which stay
  // defined down to standstill: the tire must then not apply a steady-state low-speed
  // reduction of the slip forces (PAC2002's VXLOW fade of Fy), or it would remove the
  // grip that holds a stopped vehicle. False: slips computed from the wheel velocities.
  bool transient_slip = false;
};

struct TireForces {
  double Fx_N = 0.0;
  double Fy_N = 0.0;
  double Mx_Nm = 0.0;   // overturning moment
  double My_Nm = 0.0;   // rolling resistance moment
  double Mz_Nm = 0.0;   // self-aligning moment
};

// The side of the car a tire's characteristics were measured on (MF-Tyre's TYRESIDE).
enum class TireSide { kLeft, kRight, kSymmetric };

class TireModel {
 public:
  virtual ~TireModel() = default;
  // Pure function of the input; no allocation. Non-finite input gives zero forces.
  virtual TireForces evaluate(const TireInput& in) const = 0;
  // Longitudinal slip stiffness dFx/dkappa and cornering stiffness dFy/dalpha at
  // zero slip and the given load (used for low-speed treatment and the linear
  // single-track reference).
  virtual double longitudinal_stiffness_N(double Fz_N) const = 0;
  virtual double cornering_stiffness_N_per_rad(double Fz_N) const = 0;
  virtual std::string_view name() const = 0;
  // Which side the characteristics belong to; on the other side the vehicle model
  // mounts the mirror image (mount_on_side(), mirrored_tire.hpp).
  virtual TireSide mounted_side() const { return TireSide::kSymmetric; }
};

}  // namespace hil::model
