#include "hil/model/pac2002.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "hil/model/config_error.hpp"

namespace hil::model {
namespace {

// Smallest magnitude a denominator may have (stiffness, peak, weighting at zero slip).
// Keeps B = K / (C D) finite when the load or friction goes to zero; the products it
// multiplies are then zero, so the result is exact.
constexpr double kMinDenominator = 1e-9;
// The axis convention conversion, the only one: the file's ISO-W slip angle is the
// negative of TireInput's (see pac2002.hpp). Used for alpha in and for dFy/dalpha out.
constexpr double kIsoAlphaPerInputAlpha = -1.0;
// tan(alpha) is singular at +-pi/2; 1.56 rad (89.4 deg) keeps alpha* = tan(alpha) < 100.
constexpr double kAlphaBound_rad = 1.56;

double guarded(double denominator) {
  if (std::abs(denominator) >= kMinDenominator) return denominator;
  return denominator < 0.0 ? -kMinDenominator : kMinDenominator;
}

// sgn with sgn(0) = 0, as in the MF equations (only multiplies terms that vanish at 0).
double sgn(double x) { return static_cast<double>((x > 0.0) - (x < 0.0)); }

double curvature(double E) { return std::min(E, 1.0); }  // MF-Tyre limit check: E <= 1

// cos(atan(x)) and sin(2 atan(x)) without the trigonometry (exact identities; the
// model evaluates them several times per call).
double cos_atan(double x) { return 1.0 / std::sqrt(1.0 + x * x); }
double sin_2atan(double x) { return 2.0 * x / (1.0 + x * x); }

// The Magic Formula argument C atan(B x - E (B x - atan(B x))).
double magic_angle(double B, double C, double E, double x) {
  const double Bx = B * x;
  return C * std::atan(Bx - E * (Bx - std::atan(Bx)));
}

// Factor on My for the wheel's rolling direction, as MF-Tyre: with the rolling speed
// Vr = (1 + kappa) |Vx|, sin(pi/2 Vr / VXLOW) while Vr <= VXLOW (down to a wheel spinning
// backwards at about the same speed), -1 beyond that, 1 when rolling faster. kappa is the
// caller's, before the KPUMIN/KPUMAX limits.
double rolling_direction(const Pac2002Parameters& p, double kappa, double Vx_mps) {
  const double speed = std::abs(Vx_mps);
  if (!(p.VXLOW > 0.0) || speed == 0.0) return 1.0;
  const double kappa_high = p.VXLOW / speed - 1.0;
  const double kappa_low = -1.0 - p.VXLOW - kappa_high;
  if (kappa > kappa_high) return 1.0;
  if (kappa < kappa_low) return -1.0;
  return std::sin(0.5 * std::numbers::pi * (kappa + 1.0) / (kappa_high + 1.0));
}

struct ClampedInput {
  double Fz_N;      // within FZMIN..FZMAX
  double low_load;  // Fz / FZMIN below FZMIN
  double kappa;
  double alpha_rad;  // ISO-W
  double gamma_rad;
  double Vx_mps;
  double mu_road;
};

// Below FZMIN the formulas run at FZMIN and the result is scaled by Fz / FZMIN, so the
// forces go continuously to zero as a wheel lifts off; above FZMAX they saturate.
struct LoadAtLimits {
  double Fz_N;
  double scale;
};

LoadAtLimits load_at_limits(const Pac2002Parameters& p, double Fz_N) {
  return {std::clamp(Fz_N, p.FZMIN, p.FZMAX), Fz_N < p.FZMIN ? Fz_N / p.FZMIN : 1.0};
}

bool all_finite(const TireInput& in) {
  return std::isfinite(in.Fz_N) && std::isfinite(in.kappa) && std::isfinite(in.alpha_rad) &&
         std::isfinite(in.gamma_rad) && std::isfinite(in.Vx_mps) && std::isfinite(in.road_friction);
}

ClampedInput clamp_inputs(const Pac2002Parameters& p, const TireInput& in) {
  ClampedInput c{};
  const LoadAtLimits load = load_at_limits(p, in.Fz_N);
  c.Fz_N = load.Fz_N;
  c.low_load = load.scale;
  c.kappa = std::clamp(in.kappa, p.KPUMIN, p.KPUMAX);
  const double alpha_iso = kIsoAlphaPerInputAlpha * in.alpha_rad;
  c.alpha_rad =
      std::clamp(std::clamp(alpha_iso, p.ALPMIN, p.ALPMAX), -kAlphaBound_rad, kAlphaBound_rad);
  c.gamma_rad = std::clamp(in.gamma_rad, p.CAMMIN, p.CAMMAX);
  c.Vx_mps = in.Vx_mps;
  c.mu_road = std::max(in.road_friction, 0.0);
  return c;
}

double load_increment(const Pac2002Parameters& p, const Pac2002Quotients& q, double Fz_N) {
  return (Fz_N - p.FNOMIN * p.LFZO) * q.per_Fz0;
}

double slip_stiffness_x(const Pac2002Parameters& p, double Fz_N, double dfz) {
  return Fz_N * (p.PKX1 + p.PKX2 * dfz) * std::exp(p.PKX3 * dfz) * p.LKX;
}

double cornering_stiffness_y(const Pac2002Parameters& p, const Pac2002Quotients& q, double Fz_N,
                             double gamma_y) {
  const double Fz0 = p.FNOMIN * p.LFZO;
  return p.PKY1 * Fz0 * sin_2atan(Fz_N * q.per_PKY2_Fz0) * (1.0 - p.PKY3 * std::abs(gamma_y)) *
         p.LKY;
}

}  // namespace

// Reciprocals of parameter-only divisors (guarded like the rest), computed once so that an
// evaluation multiplies instead of dividing.
Pac2002Quotients::Pac2002Quotients(const Pac2002Parameters& p)
    : per_Fz0(1.0 / (p.FNOMIN * p.LFZO)),
      R0_per_Fz0(p.UNLOADED_RADIUS / (p.FNOMIN * p.LFZO)),
      per_PKY2_Fz0(1.0 / guarded(p.PKY2 * (p.FNOMIN * p.LFZO))),
      per_FNOMIN(1.0 / p.FNOMIN),
      per_LONGVL(1.0 / p.LONGVL) {}

std::optional<Pac2002ParameterError> find_parameter_error(const Pac2002Parameters& p) {
  // Comparisons are written so that NaN fails them.
  if (!(p.FNOMIN > 0.0)) return Pac2002ParameterError{"FNOMIN", "must be a positive load"};
  if (!(p.UNLOADED_RADIUS > 0.0)) {
    return Pac2002ParameterError{"UNLOADED_RADIUS", "must be a positive radius"};
  }
  if (!(p.LFZO > 0.0)) {
    return Pac2002ParameterError{"LFZO", "must be positive (it scales the nominal load)"};
  }
  if (!(p.LONGVL > 0.0)) return Pac2002ParameterError{"LONGVL", "must be a positive speed"};
  if (!(p.VXLOW >= 0.0)) return Pac2002ParameterError{"VXLOW", "must not be negative"};
  if (!(p.FZMIN >= 0.0 && p.FZMIN < p.FZMAX)) {
    return Pac2002ParameterError{"FZMIN", "needs 0 <= FZMIN < FZMAX"};
  }
  if (!(p.KPUMIN < p.KPUMAX)) return Pac2002ParameterError{"KPUMIN", "needs KPUMIN < KPUMAX"};
  if (!(p.ALPMIN < p.ALPMAX)) return Pac2002ParameterError{"ALPMIN", "needs ALPMIN < ALPMAX"};
  if (!(p.CAMMIN < p.CAMMAX)) return Pac2002ParameterError{"CAMMIN", "needs CAMMIN < CAMMAX"};
  const double Fz0 = p.FNOMIN * p.LFZO;
  if (!(slip_stiffness_x(p, Fz0, 0.0) > 0.0)) {
    return Pac2002ParameterError{
        "PKX1", "longitudinal slip stiffness PKX1 * LKX at FNOMIN must be positive"};
  }
  if (!(cornering_stiffness_y(p, Pac2002Quotients(p), Fz0, 0.0) < 0.0)) {
    return Pac2002ParameterError{
        "PKY1",
        "cornering stiffness at FNOMIN must be negative in ISO-W axes (PKY1 < 0 with PKY2 > 0): "
        "otherwise the side force would push along the slip"};
  }
  return std::nullopt;
}

Pac2002Tire::Pac2002Tire(const Pac2002Parameters& parameters, std::string name,
                         Pac2002Equations equations)
    : p_(parameters), q_(parameters), name_(std::move(name)), equations_(equations) {
  if (const auto error = find_parameter_error(p_)) {
    throw ConfigError("key '" + std::string(error->key) + "': " + std::string(error->reason));
  }
}

namespace {

// The whole evaluation. Internal and instantiated once per use, so that it is inlined into
// evaluate(), where the details other than the forces are dead and cost nothing.
template <bool kWithPureMoment>
Pac2002Details compute(const Pac2002Parameters& p, const Pac2002Quotients& q, Pac2002Equations eq,
                       const TireInput& in) {
  const bool book = eq == Pac2002Equations::kBook;
  Pac2002Details d;
  if (!all_finite(in) || in.Fz_N <= 0.0) return d;  // wheel in the air or bad input
  const ClampedInput c = clamp_inputs(p, in);
  const double Fz = c.Fz_N;
  const double kappa = c.kappa;
  const double alpha = c.alpha_rad;
  const double gamma = c.gamma_rad;
  const double R0 = p.UNLOADED_RADIUS;
  const double dfz = load_increment(p, q, Fz);
  const double lmux = p.LMUX * c.mu_road;  // road friction scales the peak friction
  const double lmuy = p.LMUY * c.mu_road;
  const double per_lmuy = 1.0 / guarded(lmuy);
  // Reversing: the slip angle stays the angle of the sliding velocity (Fy opposes Vy
  // either way); only the pneumatic trail changes side and My changes sign.
  const double sgn_Vx = c.Vx_mps < 0.0 ? -1.0 : 1.0;
  // MF-Tyre / MFeval use the slip angle itself in the slip-angle terms; the book's
  // alpha* = tan(alpha) only matters at large angles and when running backwards.
  const double tan_alpha = std::tan(alpha);
  const double alpha_star = book ? tan_alpha : alpha;
  // cos(alpha) = 1 / sqrt(1 + tan^2 alpha) for |alpha| < pi/2 (kAlphaBound_rad): one
  // transcendental call fewer.
  const double cos_alpha = cos_atan(tan_alpha);
  // MFeval does not apply the MF 5.2 camber scaling factors LGAX, LGAY, LGAZ.
  const double gamma_x = book ? gamma * p.LGAX : gamma;
  const double gamma_y = book ? gamma * p.LGAY : gamma;
  const double gamma_z = book ? gamma * p.LGAZ : gamma;
  // MFeval limits the curvatures Ey, Et, Eyk to 1 but not Ex and Exa.
  const auto curvature_x = [book](double E) { return book ? curvature(E) : E; };

  // Pure longitudinal slip.
  const double SHx = (p.PHX1 + p.PHX2 * dfz) * p.LHX;
  const double SVx = Fz * (p.PVX1 + p.PVX2 * dfz) * p.LVX * lmux;
  const double kappa_x = kappa + SHx;
  const double Cx = p.PCX1 * p.LCX;
  const double mu_x = (p.PDX1 + p.PDX2 * dfz) * (1.0 - p.PDX3 * gamma_x * gamma_x) * lmux;
  const double Dx = mu_x * Fz;
  const double Ex = curvature_x((p.PEX1 + p.PEX2 * dfz + p.PEX3 * dfz * dfz) *
                              (1.0 - p.PEX4 * sgn(kappa_x)) * p.LEX);
  const double Kx = slip_stiffness_x(p, Fz, dfz);
  const double Bx = Kx / guarded(Cx * Dx);
  const double Fx0 = Dx * std::sin(magic_angle(Bx, Cx, Ex, kappa_x)) + SVx;

  // Pure lateral slip.
  const double SHy = (p.PHY1 + p.PHY2 * dfz) * p.LHY + p.PHY3 * gamma_y;
  const double SVy =
      Fz * ((p.PVY1 + p.PVY2 * dfz) * p.LVY + (p.PVY3 + p.PVY4 * dfz) * gamma_y) * lmuy;
  const double alpha_y = alpha_star + SHy;
  const double Cy = p.PCY1 * p.LCY;
  const double mu_y = (p.PDY1 + p.PDY2 * dfz) * (1.0 - p.PDY3 * gamma_y * gamma_y) * lmuy;
  const double Dy = mu_y * Fz;
  const double Ey = curvature((p.PEY1 + p.PEY2 * dfz) *
                              (1.0 - (p.PEY3 + p.PEY4 * gamma_y) * sgn(alpha_y)) * p.LEY);
  const double Ky = cornering_stiffness_y(p, q, Fz, gamma_y);
  const double per_Ky = 1.0 / guarded(Ky);
  const double By = Ky / guarded(Cy * Dy);
  const double Fy0 = Dy * std::sin(magic_angle(By, Cy, Ey, alpha_y)) + SVy;

  // Pure aligning moment: pneumatic trail t and residual moment Mzr.
  const double SHt = p.QHZ1 + p.QHZ2 * dfz + (p.QHZ3 + p.QHZ4 * dfz) * gamma_z;
  const double alpha_t = alpha_star + SHt;
  const double Bt = (p.QBZ1 + p.QBZ2 * dfz + p.QBZ3 * dfz * dfz) *
                    (1.0 + p.QBZ4 * gamma_z + p.QBZ5 * std::abs(gamma_z)) * p.LKY * per_lmuy;
  const double Ct = p.QCZ1;
  const double Dt = Fz * (p.QDZ1 + p.QDZ2 * dfz) *
                    (1.0 + p.QDZ3 * gamma_z + p.QDZ4 * gamma_z * gamma_z) * q.R0_per_Fz0 * p.LTR *
                    sgn_Vx;
  const double Et = curvature((p.QEZ1 + p.QEZ2 * dfz + p.QEZ3 * dfz * dfz) *
                              (1.0 + (p.QEZ4 + p.QEZ5 * gamma_z) * (2.0 / std::numbers::pi) *
                                         std::atan(Bt * Ct * alpha_t)));
  const double SHf = SHy + SVy * per_Ky;
  const double alpha_r = alpha_star + SHf;
  const double Br = p.QBZ9 * p.LKY * per_lmuy + p.QBZ10 * By * Cy;
  const double Dr =
      Fz * ((p.QDZ6 + p.QDZ7 * dfz) * p.LRES + (p.QDZ8 + p.QDZ9 * dfz) * gamma_z) * R0 * lmuy;
  // The pure moment is not part of the combined result: only for the details.
  double Mz0 = 0.0;
  if constexpr (kWithPureMoment) {
    const double t0 = Dt * std::cos(magic_angle(Bt, Ct, Et, alpha_t)) * cos_alpha;
    Mz0 = -t0 * Fy0 + Dr * cos_atan(Br * alpha_r) * cos_alpha;
  }

  // Combined slip: Fx weighted by alpha.
  const double SHxa = p.RHX1;
  const double Exa = curvature_x(p.REX1 + p.REX2 * dfz);
  const double Cxa = p.RCX1;
  const double Bxa = p.RBX1 * cos_atan(p.RBX2 * kappa) * p.LXAL;
  const double Gxa0 = std::cos(magic_angle(Bxa, Cxa, Exa, SHxa));
  const double Gxa = std::cos(magic_angle(Bxa, Cxa, Exa, alpha_star + SHxa)) / guarded(Gxa0);
  const double Fx = Gxa * Fx0;

  // Combined slip: Fy weighted by kappa, plus the kappa-induced side force.
  // DVyk = DVyk_load cos(atan(RVY4 alpha*)). Most files have no kappa-induced side force
  // (RVY1..3 = 0): then skip its square root, division and trigonometry (zero either way).
  const double DVyk_load = mu_y * Fz * (p.RVY1 + p.RVY2 * dfz + p.RVY3 * gamma);
  const double SVyk = DVyk_load == 0.0 ? 0.0
                                       : DVyk_load * cos_atan(p.RVY4 * alpha_star) *
                                             std::sin(p.RVY5 * std::atan(p.RVY6 * kappa)) * p.LVYKA;
  const double SHyk = p.RHY1 + p.RHY2 * dfz;
  const double Eyk = curvature(p.REY1 + p.REY2 * dfz);
  const double Cyk = p.RCY1;
  const double Byk = p.RBY1 * cos_atan(p.RBY2 * (alpha_star - p.RBY3)) * p.LYKA;
  const double Gyk0 = std::cos(magic_angle(Byk, Cyk, Eyk, SHyk));
  const double Gyk = std::cos(magic_angle(Byk, Cyk, Eyk, kappa + SHyk)) / guarded(Gyk0);
  const double Fy = Gyk * Fy0 + SVyk;

  // Combined aligning moment: equivalent slip angles, and the moment arm s of Fx.
  const double Kx_over_Ky = Kx * per_Ky;
  const double kappa_equiv2 = Kx_over_Ky * Kx_over_Ky * kappa * kappa;
  // The book adds the angles as vectors; MF-Tyre (MFeval's A54, A55) adds their tangents.
  const auto equivalent = [&](double a) {
    if (book) return std::sqrt(a * a + kappa_equiv2) * sgn(a);
    const double tan_a = std::tan(a);
    return std::atan(std::sqrt(tan_a * tan_a + kappa_equiv2)) * sgn(a);
  };
  const double alpha_t_eq = equivalent(alpha_t);
  const double alpha_r_eq = equivalent(alpha_r);
  // MF-Tyre scales the trail by LFZO (found empirically by MFeval against TNO's solver).
  const double t = Dt * std::cos(magic_angle(Bt, Ct, Et, alpha_t_eq)) * cos_alpha *
                   (book ? 1.0 : p.LFZO);
  const double Mzr = Dr * cos_atan(Br * alpha_r_eq) * cos_alpha;
  const double Fy_per_Fz0 = Fy * (book ? q.per_Fz0 : q.per_FNOMIN);
  const double s = R0 * (p.SSZ1 + p.SSZ2 * Fy_per_Fz0 + (p.SSZ3 + p.SSZ4 * dfz) * gamma_z) * p.LS;
  const double Mz = -t * (Fy - SVyk) + Mzr + s * Fx;

  // Below VXLOW a slip angle computed from the wheel velocities loses meaning: fade Fy
  // (and its share of Mx) smoothly to zero at standstill, unless it comes from transient
  // states, which stay defined there and whose side force holds a stopped vehicle. Mz
  // (trail side) and My follow sgn(Vx), which is undefined at standstill: faded always.
  // Fx is never faded: kappa is the caller's, and the vehicle must be able to pull away.
  double fade = 1.0;
  if (std::abs(c.Vx_mps) < p.VXLOW) {
    fade = 0.5 * (1.0 - std::cos(std::numbers::pi * std::abs(c.Vx_mps) / p.VXLOW));
  }
  const double Fy_faded = in.transient_slip ? Fy : Fy * fade;
  const double Mx =
      R0 * Fz * (p.QSX1 * p.LVMX - p.QSX2 * gamma + p.QSX3 * Fy_faded * q.per_FNOMIN) * p.LMX;
  const double Vx_ratio = c.Vx_mps * q.per_LONGVL;
  // MF-Tyre's rolling resistance takes the load without the FZMAX limit, and follows
  // the wheel's own rolling speed (1 + kappa) Vx, not Vx, through zero.
  const double Fz_My = book ? Fz : std::max(in.Fz_N, Fz);
  const double My = -sgn_Vx * R0 * Fz_My *
                    (p.QSY1 + p.QSY2 * Fx * q.per_FNOMIN + p.QSY3 * std::abs(Vx_ratio) +
                     p.QSY4 * Vx_ratio * Vx_ratio * Vx_ratio * Vx_ratio) *
                    p.LMY * fade * (book ? 1.0 : rolling_direction(p, in.kappa, c.Vx_mps));

  d.Fz_N = Fz;
  d.kappa = kappa;
  d.alpha_rad = alpha;
  d.gamma_rad = gamma;
  d.Fx0_N = Fx0;
  d.Fy0_N = Fy0;
  d.Mz0_Nm = Mz0;
  d.Gx_alpha = Gxa;
  d.Gy_kappa = Gyk;
  d.SVy_kappa_N = SVyk;
  d.Kx_N = Kx;
  d.Ky_N_per_rad = Ky;
  d.low_speed_factor = fade;
  d.low_load_factor = c.low_load;
  d.forces.Fx_N = Fx * c.low_load;
  d.forces.Fy_N = Fy_faded * c.low_load;
  d.forces.Mz_Nm = Mz * fade * c.low_load;
  d.forces.Mx_Nm = Mx * c.low_load;
  d.forces.My_Nm = My * c.low_load;
  // Finite input and a validated file give finite forces; only absurd coefficients or
  // an input far outside any limit (e.g. PKX3 = 1e6, or Fz = 1e300 without FZMAX) can
  // overflow. The answer is then the same as for non-finite input: zero forces.
  const TireForces& f = d.forces;
  if (!std::isfinite(f.Fx_N + f.Fy_N + f.Mz_Nm + f.Mx_Nm + f.My_Nm)) d.forces = TireForces{};
  return d;
}

}  // namespace

TireForces Pac2002Tire::evaluate(const TireInput& in) const {
  return compute<false>(p_, q_, equations_, in).forces;
}

Pac2002Details Pac2002Tire::evaluate_details(const TireInput& in) const {
  return compute<true>(p_, q_, equations_, in);
}

double Pac2002Tire::longitudinal_stiffness_N(double Fz_N) const {
  if (!std::isfinite(Fz_N) || Fz_N <= 0.0) return 0.0;
  const LoadAtLimits load = load_at_limits(p_, Fz_N);
  return slip_stiffness_x(p_, load.Fz_N, load_increment(p_, q_, load.Fz_N)) * load.scale;
}

double Pac2002Tire::cornering_stiffness_N_per_rad(double Fz_N) const {
  if (!std::isfinite(Fz_N) || Fz_N <= 0.0) return 0.0;
  const LoadAtLimits load = load_at_limits(p_, Fz_N);
  // dFy/dalpha_input = dFy/dalpha_iso * dalpha_iso/dalpha_input.
  return cornering_stiffness_y(p_, q_, load.Fz_N, 0.0) * kIsoAlphaPerInputAlpha * load.scale;
}

}  // namespace hil::model
