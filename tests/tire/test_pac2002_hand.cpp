// PAC2002 values worked by hand from the published equations (Pacejka, Tire and
// Vehicle Dynamics 2nd ed., ch. 4.3.2; MSC "Using the PAC2002 tire model"), so of the
// book variant (Pac2002Equations::kBook; the default is checked against MFeval in
// test_pac2002_mfeval.cpp), for the
// small coefficient set of tire_test_support.hpp: FNOMIN = Fz0 = 4000 N, R0 = 0.3 m.
// The intermediate numbers are written out so each step can be checked with a
// pocket calculator. Slip angles below are ISO-W (the file's); TireInput takes the
// opposite sign, so the input is -alpha_iso.
#include <gtest/gtest.h>

#include <cmath>

#include "tire_test_support.hpp"

namespace hil::model::test {
namespace {

Pac2002Tire book_tire(const Pac2002Parameters& p) {
  return Pac2002Tire(p, "pac2002", Pac2002Equations::kBook);
}

TireInput input(double Fz, double kappa, double alpha_iso, double gamma) {
  TireInput in;
  in.Fz_N = Fz;
  in.kappa = kappa;
  in.alpha_rad = -alpha_iso;
  in.gamma_rad = gamma;
  in.Vx_mps = 20.0;  // well above VXLOW = 1 m/s: no fading
  return in;
}

// Point 1: pure Fx0 at Fz = 5000 N, kappa = 0.05, alpha = gamma = 0.
//   dfz = (5000 - 4000) / 4000 = 0.25
//   Cx = PCX1 = 1.5;  mu_x = PDX1 + PDX2 dfz = 1 - 0.025 = 0.975;  Dx = 0.975 * 5000 = 4875
//   Ex = PEX1 = 0.5;  Kx = Fz PKX1 exp(PKX3 dfz) = 5000 * 20 * e^0.05 = 105127.1096
//   Bx = Kx / (Cx Dx) = 105127.1096 / 7312.5 = 14.3763569
//   X = Bx kappa = 0.7188178;  atan X = 0.6232441
//   Fx0 = Dx sin(Cx atan(X - Ex (X - atan X))) = 4875 sin(1.5 atan(0.6710310))
//       = 4875 sin(0.8865269) = 3777.5452 N
TEST(Pac2002Hand, PureLongitudinalForceAtLoadAboveNominal) {
  const Pac2002Tire tire = book_tire(minimal_parameters());
  const Pac2002Details d = tire.evaluate_details(input(5000.0, 0.05, 0.0, 0.0));
  EXPECT_NEAR(d.Fx0_N, 3777.545215, 1e-5);
  EXPECT_NEAR(d.Kx_N, 105127.109638, 1e-5);
  EXPECT_DOUBLE_EQ(d.Gx_alpha, 1.0);  // RBX1 = 0: no combined reduction
  EXPECT_NEAR(d.forces.Fx_N, 3777.545215, 1e-5);
}

// Point 2: pure Fy0 at Fz = 3000 N, alpha_iso = -0.05 rad, gamma = 0.02 rad, kappa = 0.
//   dfz = -0.25;  alpha* = tan(-0.05) = -0.0500417;  SHy = PHY1 = 0.002
//   alpha_y = -0.0480417;  SVy = Fz (PVY1 + PVY3 gamma) = 3000 * 0.012 = 36 N
//   mu_y = PDY1 (1 - PDY3 gamma^2) = 0.9 * 0.998 = 0.8982;  Dy = 2694.6 N;  Cy = 1.3
//   Ky = PKY1 Fz0 sin(2 atan(Fz / (PKY2 Fz0))) (1 - PKY3 |gamma|)
//      = -15 * 4000 * sin(2 atan(0.375)) * 0.99 = -60000 * 0.6575342 * 0.99 = -39057.534
//   By = Ky / (Cy Dy) = -11.1498022;  X = By alpha_y = 0.5356555;  Ey = PEY1 = -0.5
//   Fy0 = Dy sin(Cy atan(X - Ey (X - atan X))) + SVy = 1690.7829 N
//   Mx = R0 Fz QSX3 Fy / Fz0 = 0.3 * 3000 * 0.1 * 1690.7829 / 4000 = 38.0426 Nm
//   My = -R0 Fz QSY1 = -0.3 * 3000 * 0.01 = -9 Nm (rolling forwards)
TEST(Pac2002Hand, PureLateralForceWithCamberAndShifts) {
  const Pac2002Tire tire = book_tire(minimal_parameters());
  const Pac2002Details d = tire.evaluate_details(input(3000.0, 0.0, -0.05, 0.02));
  EXPECT_NEAR(d.Ky_N_per_rad, -39057.534247, 1e-5);
  EXPECT_NEAR(d.Fy0_N, 1690.782935, 1e-5);
  EXPECT_DOUBLE_EQ(d.Gy_kappa, 1.0);
  EXPECT_NEAR(d.forces.Fy_N, 1690.782935, 1e-5);
  EXPECT_NEAR(d.forces.Mx_Nm, 38.042616, 1e-5);
  EXPECT_NEAR(d.forces.My_Nm, -9.0, 1e-9);
}

// Point 3: pure Mz0 at Fz = Fz0 = 4000 N, alpha_iso = -0.08 rad, gamma = 0, kappa = 0.
//   dfz = 0;  alpha* = tan(-0.08) = -0.0801711;  Ky = -60000 sin(2 atan 0.5) = -48000
//   Dy = 0.9 * 4000 = 3600;  By = -48000 / (1.3 * 3600) = -10.2564103
//   SVy = 40 N;  Fy0 = 3600 sin(1.3 atan(X - Ey(X - atan X))) + 40 = 2919.0959 N,
//     X = By (alpha* + 0.002) = 0.8017549
//   trail: Bt = QBZ1 = 10, Ct = QCZ1 = 1.2, Et = QEZ1 = -1, Dt = Fz QDZ1 R0 / Fz0 = 0.03 m
//     alpha_t = alpha* (no QHZ);  t = Dt cos(Ct atan(Bt at - Et (Bt at - atan(Bt at)))) cos a
//       = 0.0186483 m
//   residual: SHf = SHy + SVy / Ky = 0.002 - 40 / 48000 = 0.0011667
//     alpha_r = -0.0790044;  Br = QBZ9 = 5;  Dr = Fz QDZ6 R0 = 6 Nm
//     Mzr = Dr cos(atan(Br alpha_r)) cos a = 5.5625396 Nm
//   Mz0 = -t Fy0 + Mzr = -0.0186483 * 2919.0959 + 5.5625396 = -48.8735610 Nm
TEST(Pac2002Hand, PureAligningMomentAtNominalLoad) {
  const Pac2002Tire tire = book_tire(minimal_parameters());
  const Pac2002Details d = tire.evaluate_details(input(4000.0, 0.0, -0.08, 0.0));
  EXPECT_NEAR(d.Fy0_N, 2919.095943, 1e-5);
  EXPECT_NEAR(d.Mz0_Nm, -48.873561, 1e-5);
  // kappa = 0 and no SSZ: the combined moment is the pure one.
  EXPECT_NEAR(d.forces.Mz_Nm, -48.873561, 1e-5);
}

// Combined slip, with RBX1 = 10 and RCX1 = 1 (others 0): Gx_alpha = cos(atan(10 tan a)).
//   alpha_iso = 0.1: tan a = 0.1003347, atan(1.003347) = 0.7870687, cos = 0.7059245
TEST(Pac2002Hand, CombinedLongitudinalWeighting) {
  const Pac2002Tire tire = book_tire(minimal_parameters("RBX1 = 10\nRCX1 = 1\n"));
  const Pac2002Details d = tire.evaluate_details(input(5000.0, 0.05, 0.1, 0.0));
  EXPECT_NEAR(d.Gx_alpha, 0.7059245, 1e-7);
  EXPECT_NEAR(d.forces.Fx_N, 0.7059245 * 3777.545215, 1e-3);
}

// Combined slip, with RBY1 = 8, RCY1 = 1: Gy_kappa = cos(atan(8 kappa)), and a
// kappa-induced side force with RVY1 = 0.05, RVY5 = 1, RVY6 = 10:
//   SVyk = mu_y Fz RVY1 sin(atan(RVY6 kappa)).
//   kappa = 0.1: Gy_kappa = cos(atan 0.8) = 0.7808688;
//   SVyk = 0.9 * 4000 * 0.05 * sin(atan 1) = 180 * 0.7071068 = 127.27922 N
TEST(Pac2002Hand, CombinedLateralWeightingAndKappaInducedForce) {
  const Pac2002Tire tire = book_tire(
      minimal_parameters("RBY1 = 8\nRCY1 = 1\nRVY1 = 0.05\nRVY5 = 1\nRVY6 = 10\n"));
  const Pac2002Details d = tire.evaluate_details(input(4000.0, 0.1, -0.08, 0.0));
  EXPECT_NEAR(d.Gy_kappa, 0.7808688, 1e-7);
  EXPECT_NEAR(d.SVy_kappa_N, 127.279221, 1e-5);
  EXPECT_NEAR(d.forces.Fy_N, 0.7808688 * 2919.095943 + 127.279221, 1e-3);
}

}  // namespace
}  // namespace hil::model::test
