// The text's special case (fl, fr, one rear wheel r with the whole rear-axle load, steering on
// r) reproduces seven-dof-model.txt eqs. 1 to 15 worked by hand, with the documented
// corrections only (docs/model-7dof.md): front slip angles restoring (eqs. 8, 9 vs 10), the
// sin(delta) terms of eqs. 1, 2 consistent with eqs. 3, 10, slip ratio from the wheel-centre
// speed along the wheel.
#include <gtest/gtest.h>

#include <cmath>

#include "seven_dof_test_vehicle.hpp"

namespace hil::model {
namespace {

constexpr std::size_t kRear = kRearLeft;  // the model's slot for the text's wheel r

SevenDofParams hand_case_params() {
  SevenDofParams p = test::text_vehicle();
  p.rolling_radius_m = 0.32;  // R_eff (slip) differs from R_wheel (torque) to check each use
  p.rolling_resistance = 0.015;
  return p;
}

// gamma = 0, delta = 0: every equation of the text applies verbatim except the sign of eqs. 8,
// 9. Numbers worked by hand from eqs. 4 to 15 and 1 to 3 (a separate desk calculation, not
// this code), e.g. m/L = 473.588 and Fz_fl = 473.588 (0.5*9.81*1.3725 - 0.5*0.5*0.5 -
// 1.5*0.5*1.3725/1.7) = 2842.287 N.
TEST(SevenDofTextCase, StraightAheadMatchesHandWorkedEquations) {
  const SevenDofModel model(hand_case_params());
  SevenDofState s;
  s.Vx_mps = 20.0;
  s.Vy_mps = 0.3;
  s.yaw_rate_radps = 0.0;
  s.omega_radps = {63.0, 61.0, 64.0, 0.0};  // R_eff omega = 20.16 (eq. 6), 19.52 (eq. 7), 20.48
  VehicleInputs in;
  in.drive_torque_Nm = {100.0, 0.0, 150.0, 250.0};  // rear wheel r: 400 N m
  in.brake_torque_Nm = {0.0, 200.0, 0.0, 0.0};
  const Eigen::Vector2d load_accel(0.5, 1.5);  // a_x, a_y of eqs. 11 to 13
  const SevenDofEvaluation e = model.evaluate(s, in, load_accel);

  const double tol = 1e-9;
  // Eqs. 6, 7.
  EXPECT_NEAR(e.wheel[kFrontLeft].slip_ratio, 0.00793650793651, tol);
  EXPECT_NEAR(e.wheel[kFrontRight].slip_ratio, -0.024, tol);
  EXPECT_NEAR(e.wheel[kRear].slip_ratio, 0.0234375, tol);
  // Eqs. 8 to 10 (restoring): all three equal -atan(0.3 / 20).
  for (std::size_t i : {std::size_t{kFrontLeft}, std::size_t{kFrontRight}, kRear}) {
    EXPECT_NEAR(e.wheel[i].slip_angle_rad, -0.0149988751519, tol);
  }
  // Eqs. 11 to 13.
  EXPECT_NEAR(e.wheel[kFrontLeft].Fz_N, 2842.28675131, 1e-6);
  EXPECT_NEAR(e.wheel[kFrontRight].Fz_N, 3415.81616308, 1e-6);
  EXPECT_NEAR(e.wheel[kRear].Fz_N, 6494.89708561, 1e-6);
  // Eqs. 14, 15 with D = D0 Fz / Fz0.
  EXPECT_NEAR(e.wheel[kFrontLeft].Fx_N, 542.198887939, 1e-6);
  EXPECT_NEAR(e.wheel[kFrontRight].Fx_N, -1941.3337196, 1e-6);
  EXPECT_NEAR(e.wheel[kRear].Fx_N, 3607.56267166, 1e-6);
  EXPECT_NEAR(e.wheel[kFrontLeft].Fy_N, -867.732631997, 1e-6);
  EXPECT_NEAR(e.wheel[kFrontRight].Fy_N, -1042.82762752, 1e-6);
  EXPECT_NEAR(e.wheel[kRear].Fy_N, -1982.85206095, 1e-6);
  // Eqs. 1 to 3.
  EXPECT_NEAR(e.derivative.Vx_mps, 1.69879064616, 1e-9);
  EXPECT_NEAR(e.derivative.Vy_mps, -2.9949325542, 1e-9);
  EXPECT_NEAR(e.derivative.yaw_rate_radps, -1.43698729924, 1e-9);
  // Eq. 4 (brake opposing rotation on fr).
  EXPECT_NEAR(e.derivative.omega_radps[kFrontLeft], -92.9949524387, 1e-7);
  EXPECT_NEAR(e.derivative.omega_radps[kFrontRight], 423.731837459, 1e-7);
  EXPECT_NEAR(e.derivative.omega_radps[kRear], -822.645422222, 1e-7);
}

// The text's equations transcribed (with the corrections named at the top of this file),
// written independently of the model's code, at a general state (yaw rate, rear steer).
struct TextResult {
  double Vx_dot, Vy_dot, r_dot;
  double omega_dot[3];
  double Fz[3], Fx[3], Fy[3], s[3], alpha[3];
};

double mf(const MagicFormulaCoefficients& c, double D, double x) {
  return D * std::sin(c.C * std::atan(c.B * x - c.E * (c.B * x - std::atan(c.B * x))));
}

TextResult text_equations(const SevenDofParams& p, double Vx, double Vy, double r, double delta,
                          const double omega[3], const double tau[3], double ax, double ay) {
  const double m = p.mass_kg, lf = p.cg_to_front_axle_m, lr = p.cg_to_rear_axle_m;
  const double L = lf + lr, d = p.track_m, hg = p.cg_height_m, g = p.gravity_mps2;
  const double R = p.wheel_radius_m, Reff = p.rolling_radius_m, f = p.rolling_resistance;
  TextResult t{};
  // Wheel-centre speed along each wheel (the text uses Vx for all three).
  const double v_wheel[3] = {Vx - 0.5 * d * r, Vx + 0.5 * d * r,
                             Vx * std::cos(delta) + (Vy - r * lr) * std::sin(delta)};
  for (int i = 0; i < 3; ++i) {
    const double rim = Reff * omega[i];
    t.s[i] = rim > v_wheel[i] ? (rim - v_wheel[i]) / rim : (rim - v_wheel[i]) / v_wheel[i];
  }
  t.alpha[0] = -std::atan((Vy + r * lf) / (Vx - 0.5 * d * r));          // eq. 8, restoring sign
  t.alpha[1] = -std::atan((Vy + r * lf) / (Vx + 0.5 * d * r));          // eq. 9, restoring sign
  t.alpha[2] = delta - std::atan((Vy - r * lr) / Vx);                   // eq. 10
  t.Fz[0] = m / L * (0.5 * g * lr - 0.5 * ax * hg - ay * hg * lr / d);  // eq. 11
  t.Fz[1] = m / L * (0.5 * g * lr - 0.5 * ax * hg + ay * hg * lr / d);  // eq. 12
  t.Fz[2] = m / L * (g * lf + ax * hg);                                 // eq. 13
  for (int i = 0; i < 3; ++i) {
    t.Fx[i] = mf(p.longitudinal, p.longitudinal.D_N * t.Fz[i] / p.tire_nominal_load_N, t.s[i]);
    t.Fy[i] = mf(p.lateral, p.lateral.D_N * t.Fz[i] / p.tire_nominal_load_N, t.alpha[i]);
    t.omega_dot[i] = (tau[i] - t.Fx[i] * R - t.Fz[i] * f * R) / p.wheel_inertia_kgm2;  // eq. 4
  }
  const double c = std::cos(delta), sn = std::sin(delta);
  // Eqs. 1, 2 with the sin(delta) signs of eqs. 3 and 10 (delta positive to the left).
  t.Vx_dot = (t.Fx[0] + t.Fx[1] + t.Fx[2] * c - t.Fy[2] * sn) / m + Vy * r;
  t.Vy_dot = (t.Fy[0] + t.Fy[1] + t.Fy[2] * c + t.Fx[2] * sn) / m - Vx * r;
  t.r_dot = (0.5 * d * (t.Fx[1] - t.Fx[0]) + lf * (t.Fy[1] + t.Fy[0]) -
             lr * (t.Fx[2] * sn + t.Fy[2] * c)) /
            p.yaw_inertia_kgm2;  // eq. 3 verbatim
  return t;
}

TEST(SevenDofTextCase, TurningWithRearSteerMatchesTranscribedEquations) {
  const SevenDofParams p = hand_case_params();
  const SevenDofModel model(p);
  const double omega[3] = {58.0, 64.5, 63.0};
  const double tau[3] = {0.0, 50.0, 300.0};
  for (const double delta : {-0.08, 0.0, 0.05}) {
    for (const double r : {-0.3, 0.25}) {
      SevenDofState s;
      s.Vx_mps = 19.0;
      s.Vy_mps = -0.4;
      s.yaw_rate_radps = r;
      s.omega_radps = {omega[0], omega[1], omega[2], 0.0};
      VehicleInputs in;
      in.steer_angle_rad[kRearLeft] = delta;  // the rear wheel takes the mean of rl and rr
      in.steer_angle_rad[kRearRight] = delta;
      in.drive_torque_Nm = {tau[0], tau[1], 0.5 * tau[2], 0.5 * tau[2]};
      const SevenDofEvaluation e = model.evaluate(s, in, Eigen::Vector2d(-1.0, 2.5));
      const TextResult t = text_equations(p, 19.0, -0.4, r, delta, omega, tau, -1.0, 2.5);
      const std::size_t slot[3] = {kFrontLeft, kFrontRight, kRear};
      for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(e.wheel[slot[i]].slip_ratio, t.s[i], 1e-12);
        EXPECT_NEAR(e.wheel[slot[i]].slip_angle_rad, t.alpha[i], 1e-12);
        EXPECT_NEAR(e.wheel[slot[i]].Fz_N, t.Fz[i], 1e-9);
        EXPECT_NEAR(e.wheel[slot[i]].Fx_N, t.Fx[i], 1e-8);
        EXPECT_NEAR(e.wheel[slot[i]].Fy_N, t.Fy[i], 1e-8);
        EXPECT_NEAR(e.derivative.omega_radps[slot[i]], t.omega_dot[i], 1e-8);
      }
      EXPECT_NEAR(e.derivative.Vx_mps, t.Vx_dot, 1e-10);
      EXPECT_NEAR(e.derivative.Vy_mps, t.Vy_dot, 1e-10);
      EXPECT_NEAR(e.derivative.yaw_rate_radps, t.r_dot, 1e-10);
    }
  }
}

// Why eqs. 1, 2 were corrected: with the text's own signs the force the rear wheel puts on the
// body (eqs. 1, 2) and the moment it puts on it (eq. 3) disagree, unless r x F is violated.
// The model's body force and moment from a lone rear-wheel force satisfy M = -l_r F_y.
TEST(SevenDofTextCase, RearWheelForceAndMomentAreConsistent) {
  const SevenDofParams p = hand_case_params();
  const SevenDofModel model(p);
  SevenDofState s;
  s.Vx_mps = 15.0;
  s.Vy_mps = 0.0;
  s.omega_radps = {15.0 / 0.32, 15.0 / 0.32, 16.0 / 0.32, 0.0};  // only r slips (driving)
  VehicleInputs in;
  in.steer_angle_rad[kRearLeft] = in.steer_angle_rad[kRearRight] = 0.1;
  const SevenDofEvaluation e = model.evaluate(s, in, Eigen::Vector2d::Zero());
  const double Fy_body = p.mass_kg * e.derivative.Vy_mps;  // yaw rate 0: no Vx*r term
  const double expected_r_dot = -p.cg_to_rear_axle_m * Fy_body / p.yaw_inertia_kgm2;
  EXPECT_NEAR(e.derivative.yaw_rate_radps, expected_r_dot, 1e-9);
  // A left-steered driving wheel pushes the body to the left.
  EXPECT_GT(Fy_body, 0.0);
}

TEST(SevenDofTextCase, OutputsSplitTheRearWheelIntoTwoHalves) {
  SevenDofModel model(hand_case_params());
  model.reset(InitialCondition{10.0, 0.0});
  const VehicleOutputs& o = model.outputs();
  EXPECT_DOUBLE_EQ(o.wheel[kRearLeft].omega_radps, o.wheel[kRearRight].omega_radps);
  double total = 0.0;
  for (const WheelOutputs& w : o.wheel) total += w.Fz_N;
  EXPECT_NEAR(total, 1300.0 * 9.81, 1e-9);
  EXPECT_NEAR(o.wheel[kRearLeft].Fz_N, 0.5 * 1300.0 * 9.81 * 1.3725 / 2.745, 1e-9);
}

}  // namespace
}  // namespace hil::model
