#pragma once
// PAC2002 / MF-Tyre 5.2 steady-state tire (Pacejka, Tire and Vehicle Dynamics, 2nd ed.,
// ch. 4; MSC "Using the PAC2002 tire model"): pure and combined slip Fx, Fy, Mz, plus
// Mx and My. Equations, limits and deviations: docs/model-pac2002.md.
//
// Conventions: the coefficients are in the .tir file's ISO-W (TYDEX W) axes, where the
// slip angle is positive when the wheel slides to the left (Vy > 0) and the cornering
// stiffness is negative. TireInput's slip angle has the opposite sign (positive when
// sliding to the right, Fy > 0). The model flips the slip-angle sign at exactly one
// place (kIsoAlphaPerInputAlpha in pac2002.cpp); Fz, kappa, gamma, forces and moments are ISO-W
// in both.
#include <optional>
#include <string>
#include <string_view>

#include "hil/model/pac2002_parameters.hpp"
#include "hil/model/tire_model.hpp"

namespace hil::model {

// Intermediate values of one evaluation, for tests and the tire tool. Angles and
// stiffnesses here are in the file's ISO-W convention.
struct Pac2002Details {
  double Fz_N = 0.0;              // load used in the formulas (FZMIN <= Fz <= FZMAX)
  double kappa = 0.0;             // slip after the KPUMIN/KPUMAX clamp
  double alpha_rad = 0.0;         // ISO-W slip angle after the ALPMIN/ALPMAX clamp
  double gamma_rad = 0.0;         // inclination after the CAMMIN/CAMMAX clamp
  double Fx0_N = 0.0;             // pure longitudinal force
  double Fy0_N = 0.0;             // pure lateral force
  double Mz0_Nm = 0.0;            // pure aligning moment
  double Gx_alpha = 1.0;          // combined-slip weighting of Fx by alpha
  double Gy_kappa = 1.0;          // combined-slip weighting of Fy by kappa
  double SVy_kappa_N = 0.0;       // kappa-induced side force
  double Kx_N = 0.0;              // longitudinal slip stiffness
  double Ky_N_per_rad = 0.0;      // cornering stiffness (negative in ISO-W)
  double low_speed_factor = 1.0;  // VXLOW fading of Mz, My; of Fy, Mx unless transient_slip
  double low_load_factor = 1.0;   // Fz / FZMIN below FZMIN, else 1
  TireForces forces;              // what evaluate() returns
};

// Why a coefficient set cannot give a usable tire: the key to blame and the reason.
struct Pac2002ParameterError {
  std::string_view key;
  std::string_view reason;
};
// Checks FNOMIN, UNLOADED_RADIUS, LFZO, LONGVL > 0, VXLOW >= 0, non-empty ranges, and
// that the slip and cornering stiffnesses at FNOMIN have the ISO-W signs (Kx > 0,
// Ky < 0: forces that oppose the slip).
std::optional<Pac2002ParameterError> find_parameter_error(const Pac2002Parameters& p);

// Parameter-only quotients the formulas use, computed once per tire.
struct Pac2002Quotients {
  explicit Pac2002Quotients(const Pac2002Parameters& p);
  double per_Fz0;       // 1 / (FNOMIN LFZO)
  double R0_per_Fz0;    // UNLOADED_RADIUS / (FNOMIN LFZO)
  double per_PKY2_Fz0;  // 1 / (PKY2 FNOMIN LFZO), guarded against 0
  double per_FNOMIN;
  double per_LONGVL;
};

// Which published form of the MF 5.2 equations to evaluate (docs/model-pac2002.md).
enum class Pac2002Equations {
  kMfeval,  // as MF-Tyre and MFeval evaluate FITTYP 6 without alpha* and turn slip
  kBook,    // as written in Pacejka's book, 2nd ed., ch. 4.3
};

class Pac2002Tire final : public TireModel {
 public:
  // Throws ConfigError naming the key if find_parameter_error() finds one.
  explicit Pac2002Tire(const Pac2002Parameters& parameters, std::string name = "pac2002",
                       Pac2002Equations equations = Pac2002Equations::kMfeval);

  TireForces evaluate(const TireInput& in) const override;
  Pac2002Details evaluate_details(const TireInput& in) const;

  // Kx and -Ky (TireInput convention, positive) at the load, zero camber.
  double longitudinal_stiffness_N(double Fz_N) const override;
  double cornering_stiffness_N_per_rad(double Fz_N) const override;
  std::string_view name() const override { return name_; }
  TireSide mounted_side() const override { return p_.TYRESIDE; }

  const Pac2002Parameters& parameters() const { return p_; }

 private:
  Pac2002Parameters p_;
  Pac2002Quotients q_;
  std::string name_;
  Pac2002Equations equations_;
};

}  // namespace hil::model
