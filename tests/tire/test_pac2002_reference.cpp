// The original vehicle's tire (config/tires/ctu_rimac_275_35R20.tir) against a plain
// evaluation of the PAC2002 pure-slip equations written here from the MSC "Using the
// PAC2002 tire model" listing (the book variant, Pac2002Equations::kBook), in ISO-W axes: every coefficient in play, at loads off
// nominal and with camber. The coefficients are read from the file; the reader's
// values are checked against the file's text in test_tir_file.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <ostream>

#include "tire_test_support.hpp"

namespace hil::model::test {
namespace {

struct Pure {
  double Fx0, Fy0, Mz0;
  double Gx_alpha;  // combined-slip weighting of Fx
  double s;         // moment arm of Fx in the combined Mz
};

double mf_sin(double B, double C, double D, double E, double x) {
  return D * std::sin(C * std::atan(B * x - E * (B * x - std::atan(B * x))));
}

// Pure slip at (Fz, kappa, alpha, gamma), ISO-W alpha, forward rolling, and the
// moment arm s of Fx in the combined Mz (with Fy = Fy0, true at kappa = 0).
Pure reference(const Pac2002Parameters& q, double Fz, double kappa, double alpha, double gamma) {
  const double Fz0 = q.FNOMIN * q.LFZO;
  const double dfz = (Fz - Fz0) / Fz0;
  const double R0 = q.UNLOADED_RADIUS;
  const double ta = std::tan(alpha);
  auto sign = [](double v) { return v > 0 ? 1.0 : (v < 0 ? -1.0 : 0.0); };

  // Longitudinal.
  const double gx = gamma * q.LGAX;
  const double kx = kappa + (q.PHX1 + q.PHX2 * dfz) * q.LHX;
  const double Dx = (q.PDX1 + q.PDX2 * dfz) * (1 - q.PDX3 * gx * gx) * q.LMUX * Fz;
  const double Cx = q.PCX1 * q.LCX;
  const double Ex =
      std::min(1.0, (q.PEX1 + q.PEX2 * dfz + q.PEX3 * dfz * dfz) * (1 - q.PEX4 * sign(kx)) * q.LEX);
  const double Kx = Fz * (q.PKX1 + q.PKX2 * dfz) * std::exp(q.PKX3 * dfz) * q.LKX;
  const double Fx0 =
      mf_sin(Kx / (Cx * Dx), Cx, Dx, Ex, kx) + Fz * (q.PVX1 + q.PVX2 * dfz) * q.LVX * q.LMUX;

  // Lateral.
  const double gy = gamma * q.LGAY;
  const double SHy = (q.PHY1 + q.PHY2 * dfz) * q.LHY + q.PHY3 * gy;
  const double SVy = Fz * ((q.PVY1 + q.PVY2 * dfz) * q.LVY + (q.PVY3 + q.PVY4 * dfz) * gy) * q.LMUY;
  const double ay = ta + SHy;
  const double Cy = q.PCY1 * q.LCY;
  const double Dy = (q.PDY1 + q.PDY2 * dfz) * (1 - q.PDY3 * gy * gy) * q.LMUY * Fz;
  const double Ey =
      std::min(1.0, (q.PEY1 + q.PEY2 * dfz) * (1 - (q.PEY3 + q.PEY4 * gy) * sign(ay)) * q.LEY);
  const double Ky = q.PKY1 * q.FNOMIN * std::sin(2 * std::atan(Fz / (q.PKY2 * q.FNOMIN * q.LFZO))) *
                    (1 - q.PKY3 * std::abs(gy)) * q.LFZO * q.LKY;
  const double By = Ky / (Cy * Dy);
  const double Fy0 = mf_sin(By, Cy, Dy, Ey, ay) + SVy;

  // Aligning.
  const double gz = gamma * q.LGAZ;
  const double at = ta + q.QHZ1 + q.QHZ2 * dfz + (q.QHZ3 + q.QHZ4 * dfz) * gz;
  const double Bt = (q.QBZ1 + q.QBZ2 * dfz + q.QBZ3 * dfz * dfz) *
                    (1 + q.QBZ4 * gz + q.QBZ5 * std::abs(gz)) * q.LKY / q.LMUY;
  const double Ct = q.QCZ1;
  const double Dt =
      Fz * (q.QDZ1 + q.QDZ2 * dfz) * (1 + q.QDZ3 * gz + q.QDZ4 * gz * gz) * (R0 / Fz0) * q.LTR;
  const double Et = std::min(
      1.0, (q.QEZ1 + q.QEZ2 * dfz + q.QEZ3 * dfz * dfz) *
               (1 + (q.QEZ4 + q.QEZ5 * gz) * (2 / std::numbers::pi) * std::atan(Bt * Ct * at)));
  const double t = Dt * std::cos(Ct * std::atan(Bt * at - Et * (Bt * at - std::atan(Bt * at)))) *
                   std::cos(alpha);
  const double ar = ta + SHy + SVy / Ky;
  const double Br = q.QBZ9 * q.LKY / q.LMUY + q.QBZ10 * By * Cy;
  const double Dr =
      Fz * ((q.QDZ6 + q.QDZ7 * dfz) * q.LRES + (q.QDZ8 + q.QDZ9 * dfz) * gz) * R0 * q.LMUY;
  const double Mzr = Dr * std::cos(std::atan(Br * ar)) * std::cos(alpha);
  const double s = R0 * (q.SSZ1 + q.SSZ2 * (Fy0 / Fz0) + (q.SSZ3 + q.SSZ4 * dfz) * gz) * q.LS;
  // Combined-slip weighting of Fx by alpha.
  const double Bxa = q.RBX1 * std::cos(std::atan(q.RBX2 * kappa)) * q.LXAL;
  const double Exa = std::min(1.0, q.REX1 + q.REX2 * dfz);
  const auto weight = [&](double x) {
    return std::cos(q.RCX1 * std::atan(Bxa * x - Exa * (Bxa * x - std::atan(Bxa * x))));
  };
  const double Gxa = weight(ta + q.RHX1) / weight(q.RHX1);
  return {Fx0, Fy0, -t * Fy0 + Mzr, Gxa, s};
}

struct Point {
  double Fz, kappa, alpha_iso, gamma;
};

std::ostream& operator<<(std::ostream& os, const Point& p) {
  return os << "Fz=" << p.Fz << " kappa=" << p.kappa << " alpha_iso=" << p.alpha_iso
            << " gamma=" << p.gamma;
}

class Pac2002Reference : public ::testing::TestWithParam<Point> {
 protected:
  Pac2002Parameters q = read_tir_file(rimac_tir()).parameters;
  Pac2002Tire tire{q, "pac2002", Pac2002Equations::kBook};
};

TEST_P(Pac2002Reference, PureSlipMatchesThePublishedEquations) {
  const Point pt = GetParam();
  TireInput in;
  in.Fz_N = pt.Fz;
  in.kappa = pt.kappa;
  in.alpha_rad = -pt.alpha_iso;
  in.gamma_rad = pt.gamma;
  in.Vx_mps = 25.0;
  const Pac2002Details d = tire.evaluate_details(in);
  const Pure ref = reference(q, pt.Fz, pt.kappa, pt.alpha_iso, pt.gamma);
  EXPECT_NEAR(d.Fx0_N, ref.Fx0, 1e-9 * std::abs(ref.Fx0) + 1e-9);
  EXPECT_NEAR(d.Fy0_N, ref.Fy0, 1e-9 * std::abs(ref.Fy0) + 1e-9);
  EXPECT_NEAR(d.Mz0_Nm, ref.Mz0, 1e-9 * std::abs(ref.Mz0) + 1e-9);
  EXPECT_NEAR(d.forces.Fx_N, ref.Gx_alpha * ref.Fx0, 1e-9 * std::abs(ref.Fx0));
  if (pt.kappa == 0.0) {  // Fy and Mz are the pure ones plus the s Fx arm at kappa = 0
    EXPECT_NEAR(d.forces.Fy_N, ref.Fy0, 1e-9 * std::abs(ref.Fy0));
    const double Mz = ref.Mz0 + ref.s * ref.Gx_alpha * ref.Fx0;
    EXPECT_NEAR(d.forces.Mz_Nm, Mz, 1e-9 * std::abs(Mz) + 1e-9);
  }
}

// Three operating points: driving at light load with camber, cornering at heavy load
// with camber, and cornering at nominal load beyond the peak.
INSTANTIATE_TEST_SUITE_P(RimacTire, Pac2002Reference,
                         ::testing::Values(Point{2500.0, 0.08, 0.0, 0.03},
                                           Point{6200.0, 0.0, 0.06, -0.04},
                                           Point{4100.0, 0.0, -0.2, 0.0}));

}  // namespace
}  // namespace hil::model::test
