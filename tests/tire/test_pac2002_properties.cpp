// Properties the PAC2002 equations imply: combined-slip limits, symmetries when the
// asymmetric coefficients are zero, slopes at zero slip equal the stiffnesses, limits,
// low-speed fading, road friction, bad input, and no allocation in evaluate().
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "counting_scope.hpp"
#include "tire_test_support.hpp"

namespace hil::model::test {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

TireInput at(double Fz, double kappa, double alpha, double gamma = 0.0, double Vx = 20.0) {
  TireInput in;
  in.Fz_N = Fz;
  in.kappa = kappa;
  in.alpha_rad = alpha;
  in.gamma_rad = gamma;
  in.Vx_mps = Vx;
  return in;
}

Pac2002Parameters rimac() { return read_tir_file(rimac_tir()).parameters; }

// The rimac tire with every coefficient that breaks left/right or drive/brake
// symmetry set to zero (conicity, ply-steer, shifts, sign-dependent curvature,
// residual torque offsets). Camber coefficients stay.
Pac2002Parameters symmetric_rimac() {
  Pac2002Parameters p = rimac();
  p.PHX1 = p.PHX2 = p.PVX1 = p.PVX2 = p.PEX4 = 0.0;
  p.PHY1 = p.PHY2 = p.PVY1 = p.PVY2 = p.PEY3 = 0.0;
  p.QHZ1 = p.QHZ2 = p.QDZ6 = p.QDZ7 = p.QEZ4 = 0.0;
  p.RHX1 = p.RHY1 = p.RHY2 = p.RBY3 = p.RVY1 = p.RVY2 = 0.0;
  p.SSZ1 = p.SSZ3 = p.SSZ4 = p.QSX1 = 0.0;
  return p;
}

TEST(Pac2002Combined, GxAlphaIsOneAtZeroSlipAngle) {
  const Pac2002Tire tire(rimac());
  for (double Fz : {1000.0, 4100.0, 7000.0}) {
    for (double kappa : {-0.5, -0.1, 0.0, 0.03, 0.2, 1.0}) {
      const Pac2002Details d = tire.evaluate_details(at(Fz, kappa, 0.0, 0.02));
      EXPECT_DOUBLE_EQ(d.Gx_alpha, 1.0) << Fz << " " << kappa;
      EXPECT_DOUBLE_EQ(d.forces.Fx_N, d.Fx0_N);
    }
  }
}

TEST(Pac2002Combined, GyKappaIsOneAtZeroSlipRatio) {
  const Pac2002Tire tire(rimac());
  for (double Fz : {1000.0, 4100.0, 7000.0}) {
    for (double alpha : {-0.3, -0.05, 0.0, 0.02, 0.1, 0.6}) {
      const Pac2002Details d = tire.evaluate_details(at(Fz, 0.0, alpha, -0.02));
      EXPECT_DOUBLE_EQ(d.Gy_kappa, 1.0) << Fz << " " << alpha;
      EXPECT_DOUBLE_EQ(d.SVy_kappa_N, 0.0);
      EXPECT_DOUBLE_EQ(d.forces.Fy_N, d.Fy0_N);
    }
  }
}

TEST(Pac2002Combined, SlipInOneDirectionReducesTheForceInTheOther) {
  const Pac2002Tire tire(rimac());
  const TireForces pure_x = tire.evaluate(at(4100.0, 0.1, 0.0));
  const TireForces pure_y = tire.evaluate(at(4100.0, 0.0, 6 * kDeg));
  const TireForces both = tire.evaluate(at(4100.0, 0.1, 6 * kDeg));
  EXPECT_LT(std::abs(both.Fx_N), 0.9 * std::abs(pure_x.Fx_N));
  EXPECT_LT(std::abs(both.Fy_N), 0.9 * std::abs(pure_y.Fy_N));
  // The resultant stays within the friction of the larger of the two peaks (mu ~ 1.06).
  EXPECT_LT(std::hypot(both.Fx_N, both.Fy_N), 1.1 * 4100.0);
}

TEST(Pac2002Symmetry, LateralForceAndMomentsAreOddInSlipAngle) {
  const Pac2002Tire tire(symmetric_rimac());
  for (double kappa : {0.0, 0.05, -0.1}) {
    for (double alpha : {0.01, 0.05, 0.15, 0.5}) {
      const TireForces left = tire.evaluate(at(5000.0, kappa, alpha));
      const TireForces right = tire.evaluate(at(5000.0, kappa, -alpha));
      EXPECT_NEAR(left.Fy_N, -right.Fy_N, 1e-9 * std::abs(left.Fy_N)) << kappa << " " << alpha;
      EXPECT_NEAR(left.Mz_Nm, -right.Mz_Nm, 1e-9 * std::abs(left.Mz_Nm) + 1e-12);
      EXPECT_NEAR(left.Mx_Nm, -right.Mx_Nm, 1e-9 * std::abs(left.Mx_Nm) + 1e-12);
      EXPECT_NEAR(left.Fx_N, right.Fx_N, 1e-9 * std::abs(left.Fx_N) + 1e-12);  // even
      EXPECT_GT(left.Fy_N, 0.0);  // TireInput convention: restoring, Fy > 0 for alpha > 0
    }
  }
}

TEST(Pac2002Symmetry, LongitudinalForceIsOddInSlipRatio) {
  const Pac2002Tire tire(symmetric_rimac());
  for (double alpha : {0.0, 0.05}) {
    for (double kappa : {0.01, 0.1, 0.4}) {
      const TireForces drive = tire.evaluate(at(3000.0, kappa, alpha));
      const TireForces brake = tire.evaluate(at(3000.0, -kappa, alpha));
      EXPECT_NEAR(drive.Fx_N, -brake.Fx_N, 1e-9 * std::abs(drive.Fx_N));
      EXPECT_NEAR(drive.Fy_N, brake.Fy_N, 1e-9 * std::abs(drive.Fy_N) + 1e-12);  // even
      EXPECT_GT(drive.Fx_N, 0.0);
    }
  }
}

TEST(Pac2002Symmetry, MirroringSlipAngleAndCamberMirrorsTheLateralForce) {
  // MF 5.2 has linear camber terms in the trail (QBZ4, QDZ3) that no mirroring can
  // match; every other camber coefficient stays.
  Pac2002Parameters p = symmetric_rimac();
  p.QBZ4 = p.QDZ3 = 0.0;
  const Pac2002Tire tire(p);
  for (double gamma : {0.02, 0.05}) {
    for (double alpha : {0.0, 0.03, 0.2}) {
      const TireForces a = tire.evaluate(at(4500.0, 0.02, alpha, gamma));
      const TireForces b = tire.evaluate(at(4500.0, 0.02, -alpha, -gamma));
      EXPECT_NEAR(a.Fy_N, -b.Fy_N, 1e-9 * std::abs(a.Fy_N)) << gamma << " " << alpha;
      EXPECT_NEAR(a.Mz_Nm, -b.Mz_Nm, 1e-9 * std::abs(a.Mz_Nm) + 1e-12);
      EXPECT_NEAR(a.Fx_N, b.Fx_N, 1e-9 * std::abs(a.Fx_N));
    }
  }
}

// At the slip where the Magic Formula argument is zero, dF/dslip = B C D = K.
TEST(Pac2002Stiffness, SlopesAtZeroSlipAreTheStiffnesses) {
  Pac2002Parameters p = rimac();
  p.PHX1 = p.PHX2 = p.PVX1 = p.PVX2 = 0.0;
  p.PHY1 = p.PHY2 = p.PVY1 = p.PVY2 = 0.0;
  const Pac2002Tire tire(p);
  for (double Fz : {2000.0, 4100.0, 6000.0}) {
    const double h = 1e-6;
    const double dFx =
        (tire.evaluate(at(Fz, h, 0.0)).Fx_N - tire.evaluate(at(Fz, -h, 0.0)).Fx_N) / (2 * h);
    const double dFy =
        (tire.evaluate(at(Fz, 0.0, h)).Fy_N - tire.evaluate(at(Fz, 0.0, -h)).Fy_N) / (2 * h);
    EXPECT_NEAR(dFx, tire.longitudinal_stiffness_N(Fz), 1e-5 * dFx);
    EXPECT_NEAR(dFy, tire.cornering_stiffness_N_per_rad(Fz), 1e-5 * dFy);
    EXPECT_GT(tire.cornering_stiffness_N_per_rad(Fz), 0.0);
  }
}

TEST(Pac2002Limits, InputsAreClampedToTheFileRanges) {
  const Pac2002Parameters p = read_tir_file(test_tir("MagicFormula52_Parameters.tir")).parameters;
  const Pac2002Tire tire(p);
  const auto same = [](const TireForces& a, const TireForces& b) {
    return a.Fx_N == b.Fx_N && a.Fy_N == b.Fy_N && a.Mz_Nm == b.Mz_Nm && a.Mx_Nm == b.Mx_Nm &&
           a.My_Nm == b.My_Nm;
  };
  // Above FZMAX everything saturates except My, whose load MF-Tyre does not limit
  // (My is proportional to Fz at a fixed Fx).
  TireForces above = tire.evaluate(at(p.FZMAX * 1.5, 0.1, 0.1));
  const TireForces at_limit = tire.evaluate(at(p.FZMAX, 0.1, 0.1));
  EXPECT_NEAR(above.My_Nm, 1.5 * at_limit.My_Nm, 1e-9 * std::abs(at_limit.My_Nm));
  above.My_Nm = at_limit.My_Nm;
  EXPECT_TRUE(same(above, at_limit));
  EXPECT_TRUE(same(tire.evaluate(at(5000.0, 3.0, 0.0)), tire.evaluate(at(5000.0, p.KPUMAX, 0.0))));
  EXPECT_TRUE(same(tire.evaluate(at(5000.0, -3.0, 0.0)), tire.evaluate(at(5000.0, p.KPUMIN, 0.0))));
  // ALPMIN/ALPMAX are ISO-W slip angles: TireInput's alpha is -alpha_iso.
  EXPECT_TRUE(
      same(tire.evaluate(at(5000.0, 0.0, 1.55)), tire.evaluate(at(5000.0, 0.0, -p.ALPMIN))));
  EXPECT_TRUE(same(tire.evaluate(at(5000.0, 0.0, 0.0, 0.6)),
                   tire.evaluate(at(5000.0, 0.0, 0.0, p.CAMMAX))));
  // Below FZMIN the forces scale down linearly with the load.
  const TireForces at_min = tire.evaluate(at(p.FZMIN, 0.1, 0.1));
  const TireForces below = tire.evaluate(at(0.25 * p.FZMIN, 0.1, 0.1));
  EXPECT_NEAR(below.Fx_N, 0.25 * at_min.Fx_N, 1e-9 * std::abs(at_min.Fx_N));
  EXPECT_NEAR(below.Fy_N, 0.25 * at_min.Fy_N, 1e-9 * std::abs(at_min.Fy_N));
}

TEST(Pac2002Limits, SlipAngleNearNinetyDegreesStaysFinite) {
  Pac2002Parameters p = rimac();
  p.ALPMIN = -Pac2002Parameters::kNoLimit;
  p.ALPMAX = Pac2002Parameters::kNoLimit;
  const Pac2002Tire tire(p);
  for (double alpha : {1.5707963267948966, -1.5707963267948966, 3.0, -10.0}) {
    const TireForces f = tire.evaluate(at(4000.0, 0.2, alpha));
    EXPECT_TRUE(std::isfinite(f.Fy_N) && std::isfinite(f.Mz_Nm) && std::isfinite(f.Fx_N));
  }
}

TEST(Pac2002LowSpeed, LateralForceFadesBelowVxlowLongitudinalDoesNot) {
  const Pac2002Tire tire(rimac());  // VXLOW = 1 m/s
  const TireForces fast = tire.evaluate(at(4100.0, 0.1, 0.05, 0.0, 20.0));
  const TireForces half = tire.evaluate(at(4100.0, 0.1, 0.05, 0.0, 0.5));
  const TireForces stand = tire.evaluate(at(4100.0, 0.1, 0.05, 0.0, 0.0));
  // 0.5 (1 - cos(pi Vx / VXLOW)) is 1/2 at half VXLOW and 0 at standstill.
  EXPECT_NEAR(half.Fy_N, 0.5 * fast.Fy_N, 1e-9 * std::abs(fast.Fy_N));
  EXPECT_EQ(stand.Fy_N, 0.0);
  EXPECT_EQ(stand.Mz_Nm, 0.0);
  EXPECT_EQ(stand.My_Nm, 0.0);
  EXPECT_EQ(stand.Fx_N, fast.Fx_N);  // the wheel can pull away from standstill
}

// Slips from transient (relaxation) states stay defined at standstill: no fade of the
// side force (nor of its share of Mx), which would let a stopped vehicle slide. The
// steady-state Fy does not depend on Vx, so it must equal the value at speed; Mz and My
// (signs from the rolling direction) still fade.
TEST(Pac2002LowSpeed, TransientSlipKeepsTheSideForceAtStandstill) {
  const Pac2002Tire tire(rimac());
  TireInput fast_in = at(4100.0, 0.1, 0.05, 0.0, 20.0);
  TireInput stand_in = at(4100.0, 0.1, 0.05, 0.0, 0.0);
  fast_in.transient_slip = stand_in.transient_slip = true;
  const TireForces fast = tire.evaluate(fast_in);
  const TireForces stand = tire.evaluate(stand_in);
  EXPECT_NE(fast.Fy_N, 0.0);
  EXPECT_EQ(stand.Fy_N, fast.Fy_N);
  EXPECT_EQ(stand.Mx_Nm, fast.Mx_Nm);
  EXPECT_EQ(stand.Fx_N, fast.Fx_N);
  EXPECT_EQ(stand.Mz_Nm, 0.0);
  EXPECT_EQ(stand.My_Nm, 0.0);
}

// Rolling backwards, the side force still opposes the sliding velocity (TireInput's
// slip angle is measured against |Vx|), the pneumatic trail lies on the other side of
// the contact centre, and rolling resistance opposes the reversed rotation.
TEST(Pac2002Reversing, SideForceKeepsItsSignTrailAndRollingResistanceFlip) {
  const Pac2002Tire tire(symmetric_rimac());
  for (double alpha : {0.02, 0.1}) {
    const TireForces forwards = tire.evaluate(at(4100.0, 0.0, alpha, 0.0, 15.0));
    const TireForces backwards = tire.evaluate(at(4100.0, 0.0, alpha, 0.0, -15.0));
    EXPECT_EQ(backwards.Fy_N, forwards.Fy_N);
    EXPECT_GT(backwards.Fy_N, 0.0);
    EXPECT_NEAR(backwards.Mz_Nm, -forwards.Mz_Nm, 1e-9 * std::abs(forwards.Mz_Nm));
    EXPECT_GT(backwards.My_Nm, 0.0);
    EXPECT_NEAR(backwards.My_Nm, -forwards.My_Nm, 1e-12);
  }
}

TEST(Pac2002RoadFriction, ScalesThePeakForces) {
  const Pac2002Tire tire(rimac());
  double peak_dry = 0.0, peak_wet = 0.0;
  for (int i = 0; i <= 2000; ++i) {
    TireInput in = at(4100.0, 0.0, 0.3 * i / 2000.0);
    peak_dry = std::max(peak_dry, tire.evaluate(in).Fy_N);
    in.road_friction = 0.4;
    peak_wet = std::max(peak_wet, tire.evaluate(in).Fy_N);
  }
  // Dy and SVy both scale with the friction, so the peak does too (to the sweep's
  // resolution).
  EXPECT_NEAR(peak_wet / peak_dry, 0.4, 1e-3);
  TireInput ice = at(4100.0, 0.2, 0.1);
  ice.road_friction = 0.0;
  const TireForces f = tire.evaluate(ice);
  EXPECT_EQ(f.Fx_N, 0.0);
  EXPECT_EQ(f.Fy_N, 0.0);
  EXPECT_TRUE(std::isfinite(f.Mz_Nm));
}

TEST(Pac2002BadInput, NonFiniteInputGivesZeroForces) {
  const Pac2002Tire tire(rimac());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (int field = 0; field < 6; ++field) {
    for (double bad : {nan, inf, -inf}) {
      TireInput in = at(4000.0, 0.1, 0.05, 0.01);
      double* fields[] = {&in.Fz_N,      &in.kappa,  &in.alpha_rad,
                          &in.gamma_rad, &in.Vx_mps, &in.road_friction};
      *fields[field] = bad;
      const TireForces f = tire.evaluate(in);
      EXPECT_EQ(f.Fx_N, 0.0) << field;
      EXPECT_EQ(f.Fy_N, 0.0) << field;
      EXPECT_EQ(f.Mz_Nm, 0.0) << field;
      EXPECT_EQ(f.Mx_Nm, 0.0) << field;
      EXPECT_EQ(f.My_Nm, 0.0) << field;
    }
  }
  EXPECT_EQ(tire.evaluate(at(0.0, 0.1, 0.1)).Fy_N, 0.0);  // wheel in the air
  EXPECT_EQ(tire.evaluate(at(-100.0, 0.1, 0.1)).Fx_N, 0.0);
  EXPECT_EQ(tire.longitudinal_stiffness_N(nan), 0.0);
}

TEST(Pac2002BadInput, OverflowFromAbsurdCoefficientsGivesZeroForcesNotInfinity) {
  Pac2002Parameters p = rimac();
  p.PKX3 = 1e6;  // exp(PKX3 dfz) overflows away from FNOMIN
  p.FZMAX = Pac2002Parameters::kNoLimit;
  const Pac2002Tire tire(p);
  const TireForces f = tire.evaluate(at(8000.0, 0.1, 0.05));
  EXPECT_EQ(f.Fx_N, 0.0);
  EXPECT_EQ(f.Fy_N, 0.0);
  EXPECT_TRUE(std::isfinite(tire.evaluate(at(p.FNOMIN, 0.1, 0.05)).Fx_N));
}

TEST(Pac2002Realtime, EvaluateDoesNotAllocate) {
  const Pac2002Tire tire(rimac());
  double sum = 0.0;
  hil::test::CountingScope counting;
  for (int i = 0; i < 10000; ++i) {
    const TireForces f =
        tire.evaluate(at(3000.0 + i * 0.3, -0.2 + i * 4e-5, 0.1 - i * 2e-5, 0.01, 0.2 + i * 1e-3));
    sum += f.Fx_N + f.Fy_N + f.Mz_Nm;
  }
  EXPECT_EQ(counting.allocations(), 0);
  EXPECT_EQ(counting.mutex_locks(), 0);
  EXPECT_TRUE(std::isfinite(sum));
}

}  // namespace
}  // namespace hil::model::test
