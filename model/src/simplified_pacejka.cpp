#include "hil/model/simplified_pacejka.hpp"

#include <cmath>

namespace hil::model {
namespace {

// Eq. (11) with sin: the text prints cos, which would give F(0) = D (docs/model.md).
double magic_formula(const MagicFormulaCoefficients& c, double D, double x) {
  const double Bx = std::fabs(c.B) * x;
  return D * std::sin(c.C * std::atan(Bx - c.E * (Bx - std::atan(Bx))));
}

bool finite(const TireInput& in) {
  return std::isfinite(in.Fz_N) && std::isfinite(in.kappa) && std::isfinite(in.alpha_rad) &&
         std::isfinite(in.gamma_rad) && std::isfinite(in.Vx_mps) && std::isfinite(in.road_friction);
}

}  // namespace

SimplifiedPacejka::SimplifiedPacejka(const SimplifiedPacejkaParams& params) : params_(params) {}

TireForces SimplifiedPacejka::evaluate(const TireInput& in) const {
  TireForces out;
  if (!finite(in) || !(in.Fz_N > 0.0) || !(in.road_friction > 0.0)) return out;
  const double scale = in.Fz_N / params_.nominal_load_N * in.road_friction;
  const double Dx = params_.Fx.D * scale;
  const double Dy = params_.Fy.D * scale;
  const double Fx0 = magic_formula(params_.Fx, Dx, in.kappa);
  const double Fy0 = magic_formula(params_.Fy, Dy, in.alpha_rad);
  const double Mz0 = -magic_formula(params_.Mz, params_.Mz.D * scale, in.alpha_rad);

  // Friction ellipse, eqs. (12)-(19). With alpha* = sin(alpha) and tan(beta) =
  // |alpha*| / |kappa| they reduce to reduction factors on the pure-slip forces:
  //   Gx = |Dy kappa| / hypot(Dy kappa, Fx0 alpha*),
  //   Gy = |Dx alpha*| / hypot(Dx alpha*, Fy0 kappa).
  // Fz cancels. A factor's denominator is only formed when its second term is
  // non-zero, so no 0/0 arises; pure slip (alpha* = 0 or kappa = 0) gives factor 1
  // exactly. Eqs. (18), (19) as printed lose the sign (mu_x, mu_y >= 0): the sign of
  // the pure-slip force is kept.
  const double sin_alpha = std::sin(in.alpha_rad);
  double Gx = 1.0;
  const double x_other = Fx0 * sin_alpha;
  if (x_other != 0.0) {
    const double x_own = Dy * in.kappa;
    Gx = std::fabs(x_own) / std::sqrt(x_own * x_own + x_other * x_other);
  }
  double Gy = 1.0;
  const double y_other = Fy0 * in.kappa;
  if (y_other != 0.0) {
    const double y_own = Dx * sin_alpha;
    Gy = std::fabs(y_own) / std::sqrt(y_own * y_own + y_other * y_other);
  }
  out.Fx_N = Gx * Fx0;
  out.Fy_N = Gy * Fy0;
  // The text does not combine Mz; it follows the lateral force (same trail).
  out.Mz_Nm = Gy * Mz0;
  return out;
}

double SimplifiedPacejka::longitudinal_stiffness_N(double Fz_N) const {
  const auto& c = params_.Fx;
  return std::fabs(c.B) * c.C * c.D * Fz_N / params_.nominal_load_N;
}

double SimplifiedPacejka::cornering_stiffness_N_per_rad(double Fz_N) const {
  const auto& c = params_.Fy;
  return std::fabs(c.B) * c.C * c.D * Fz_N / params_.nominal_load_N;
}

}  // namespace hil::model
