// Simplified Magic Formula tire: pure slip worked by hand, ISO-W signs, load and
// road-friction scaling, and the friction ellipse (eqs. 12-19) with its 0/0 cases.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "test_support.hpp"

namespace hil::model {
namespace {

const SimplifiedPacejka kTire(test::original_tire());

TireForces at(double Fz, double kappa, double alpha, double mu = 1.0) {
  TireInput in;
  in.Fz_N = Fz;
  in.kappa = kappa;
  in.alpha_rad = alpha;
  in.Vx_mps = 20.0;
  in.road_friction = mu;
  return kTire.evaluate(in);
}

TEST(SimplifiedPacejka, PureSlipValuesWorkedByHand) {
  // Fz = 3000 N -> D scaled by 0.75.
  // Fx, kappa = 0.05: Bx = 0.35, atan = 0.336675, Bx - E(Bx - atan) = 0.356663,
  //   atan = 0.342598, *C = 0.548157, sin = 0.521115, * 6450 = 3361.19 N.
  EXPECT_NEAR(at(3000, 0.05, 0).Fx_N, 3361.19, 0.01);
  // Fy, alpha = 0.05: Bx = 0.4055, ... sin(0.496280) = 0.476158, * 5850 = 2785.52 N.
  EXPECT_NEAR(at(3000, 0, 0.05).Fy_N, 2785.52, 0.01);
  // Mz, alpha = 0.05: Bx = 0.7555, ... sin(0.910101) = 0.789566, * 277.425 = 219.045 N m,
  // aligning, so negative for positive alpha in ISO-W.
  EXPECT_NEAR(at(3000, 0, 0.05).Mz_Nm, -219.045, 0.001);
  // Locked wheel, kappa = -1 at Fz0: sin(2.350333) = 0.711239 -> -6116.66 N.
  EXPECT_NEAR(at(4000, -1.0, 0).Fx_N, -6116.66, 0.01);
}

TEST(SimplifiedPacejka, IsoSignsAndOddSymmetry) {
  const TireForces p = at(3500, 0.03, 0.04);
  const TireForces n = at(3500, -0.03, -0.04);
  EXPECT_GT(p.Fx_N, 0.0);   // driving slip pushes forward
  EXPECT_GT(p.Fy_N, 0.0);   // restoring: alpha > 0 means sliding right, force to the left
  EXPECT_LT(p.Mz_Nm, 0.0);  // aligning
  EXPECT_DOUBLE_EQ(p.Fx_N, -n.Fx_N);
  EXPECT_DOUBLE_EQ(p.Fy_N, -n.Fy_N);
  EXPECT_DOUBLE_EQ(p.Mz_Nm, -n.Mz_Nm);
}

TEST(SimplifiedPacejka, LoadAndRoadFrictionScaleThePeak) {
  EXPECT_NEAR(at(6000, 0.1, 0).Fx_N, 2.0 * at(3000, 0.1, 0).Fx_N, 1e-9);
  EXPECT_NEAR(at(3000, 0, 0.1, 0.5).Fy_N, 0.5 * at(3000, 0, 0.1).Fy_N, 1e-9);
  const TireForces airborne = at(0.0, 0.1, 0.1);
  EXPECT_EQ(airborne.Fx_N, 0.0);
  EXPECT_EQ(airborne.Fy_N, 0.0);
  EXPECT_EQ(at(-100.0, 0.1, 0.1).Fy_N, 0.0);
}

TEST(SimplifiedPacejka, StiffnessesAreBCDScaledByLoad) {
  // |B| C D Fz / Fz0 by hand: Fx 7*1.6*8600*0.75 = 72240 N, Fy 8.11*1.3*7800*0.75 = 61676.55.
  EXPECT_NEAR(kTire.longitudinal_stiffness_N(3000), 72240.0, 1e-6);
  EXPECT_NEAR(kTire.cornering_stiffness_N_per_rad(3000), 61676.55, 1e-6);
  // and they are the slopes of evaluate() at zero slip.
  const double h = 1e-7;
  EXPECT_NEAR(at(3000, h, 0).Fx_N / h, 72240.0, 0.1);
  EXPECT_NEAR(at(3000, 0, h).Fy_N / h, 61676.55, 0.1);
}

TEST(SimplifiedPacejka, PureSlipThroughTheEllipseIsExactlyPureSlip) {
  // alpha = 0: Fx is the pure-slip value, Fy zero; kappa = 0: the other way round.
  for (double kappa : {-1.0, -0.1, -1e-300, 1e-300, 0.02, 0.5}) {
    const TireForces f = at(3000, kappa, 0.0);
    SCOPED_TRACE(kappa);
    EXPECT_EQ(f.Fx_N, 6450.0 * std::sin(1.6 * std::atan(7 * kappa +
                                                        0.5 * (7 * kappa - std::atan(7 * kappa)))));
    EXPECT_EQ(f.Fy_N, 0.0);
    EXPECT_EQ(f.Mz_Nm, 0.0);
  }
  for (double alpha : {-0.5, -1e-300, 1e-300, 0.05, 1.2}) {
    SCOPED_TRACE(alpha);
    const TireForces f = at(3000, 0.0, alpha);
    const double Bx = 8.11 * alpha;
    EXPECT_EQ(f.Fy_N, 5850.0 * std::sin(1.3 * std::atan(Bx - 0.2 * (Bx - std::atan(Bx)))));
    EXPECT_EQ(f.Fx_N, 0.0);
  }
  const TireForces zero = at(3000, 0.0, 0.0);
  EXPECT_EQ(zero.Fx_N, 0.0);
  EXPECT_EQ(zero.Fy_N, 0.0);
  EXPECT_EQ(zero.Mz_Nm, 0.0);
}

// Eqs. (12)-(19) exactly as printed, for comparison of magnitudes (the printed
// eqs. (18), (19) always give positive forces).
void literal_ellipse(double Fz, double kappa, double alpha, double Fx_max, double Fy_max, double Dx,
                     double Dy, double& Fx, double& Fy) {
  const double alpha_star = std::sin(alpha);
  const double beta =
      std::acos(std::fabs(kappa) / std::sqrt(kappa * kappa + alpha_star * alpha_star));
  const double mu_x_act = Fx_max / Fz, mu_y_act = Fy_max / Fz;
  const double mu_x_max = Dx / Fz, mu_y_max = Dy / Fz;
  const double mu_x =
      1.0 / std::sqrt(std::pow(1.0 / mu_x_act, 2) + std::pow(std::tan(beta) / mu_y_max, 2));
  const double mu_y = std::tan(beta) / std::sqrt(std::pow(1.0 / mu_x_max, 2) +
                                                 std::pow(std::tan(beta) / mu_y_act, 2));
  Fx = mu_x / mu_x_act * Fx_max;
  Fy = mu_y / mu_y_act * Fy_max;
}

TEST(SimplifiedPacejka, CombinedSlipMatchesTheTextsEllipse) {
  const double Fz = 3000;
  for (double kappa : {0.01, 0.05, 0.2, -0.08}) {
    for (double alpha : {0.01, 0.06, -0.2}) {
      SCOPED_TRACE(testing::Message() << kappa << " " << alpha);
      const TireForces pure_x = at(Fz, kappa, 0.0);
      const TireForces pure_y = at(Fz, 0.0, alpha);
      double Fx = 0, Fy = 0;
      literal_ellipse(Fz, kappa, alpha, pure_x.Fx_N, pure_y.Fy_N, 6450.0, 5850.0, Fx, Fy);
      const TireForces f = at(Fz, kappa, alpha);
      EXPECT_NEAR(std::fabs(f.Fx_N), std::fabs(Fx), 1e-9 * std::fabs(Fx));
      EXPECT_NEAR(std::fabs(f.Fy_N), std::fabs(Fy), 1e-9 * std::fabs(Fy));
      EXPECT_EQ(std::signbit(f.Fx_N), std::signbit(kappa));
      EXPECT_EQ(std::signbit(f.Fy_N), std::signbit(alpha));
      EXPECT_LT(std::fabs(f.Fx_N), std::fabs(pure_x.Fx_N));
      EXPECT_LT(std::fabs(f.Fy_N), std::fabs(pure_y.Fy_N));
    }
  }
}

TEST(SimplifiedPacejka, NonFiniteInputGivesZeroForcesNotNaN) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const TireForces& f : {at(nan, 0.1, 0.1), at(3000, nan, 0.1), at(3000, 0.1, inf),
                              at(inf, 0.1, 0.1), at(3000, 0.1, 0.1, nan)}) {
    EXPECT_EQ(f.Fx_N, 0.0);
    EXPECT_EQ(f.Fy_N, 0.0);
    EXPECT_EQ(f.Mz_Nm, 0.0);
  }
  // Extreme but finite slips stay finite.
  const TireForces big = at(3000, 1e300, -1e300);
  EXPECT_TRUE(std::isfinite(big.Fx_N) && std::isfinite(big.Fy_N) && std::isfinite(big.Mz_Nm));
}

}  // namespace
}  // namespace hil::model
