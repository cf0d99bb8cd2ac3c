// Physics of the general (four-wheel) 7-DOF model against references from physics or the
// linear single-track model.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <array>
#include <cmath>

#include "seven_dof_test_vehicle.hpp"

namespace hil::model {
namespace {

constexpr double kG = 9.81;

void run(SevenDofModel& model, const VehicleInputs& in, double seconds, double dt = 1e-3) {
  const int steps = static_cast<int>(std::lround(seconds / dt));
  for (int k = 0; k < steps; ++k) ASSERT_EQ(model.step(in, dt), StepStatus::kOk);
}

TEST(SevenDofPhysics, StaticLoadsSumToWeightAndSplitByAxleDistances) {
  SevenDofParams p = test::plain_vehicle();
  p.cg_to_front_axle_m = 1.1;
  p.cg_to_rear_axle_m = 1.645;
  SevenDofModel model(p);
  const VehicleOutputs& o = model.outputs();
  const double W = p.mass_kg * kG;
  EXPECT_NEAR(o.wheel[kFrontLeft].Fz_N + o.wheel[kFrontRight].Fz_N, W * 1.645 / 2.745, 1e-9);
  EXPECT_NEAR(o.wheel[kRearLeft].Fz_N + o.wheel[kRearRight].Fz_N, W * 1.1 / 2.745, 1e-9);
  EXPECT_DOUBLE_EQ(o.wheel[kFrontLeft].Fz_N, o.wheel[kFrontRight].Fz_N);
  EXPECT_NEAR(o.imu_specific_force_mps2.z(), kG, 1e-12);
}

// ISO-W restoring convention: a lateral velocity disturbance produces tire forces against it
// and decays (with the text's sign of eqs. 8, 9 the front forces would push it on).
TEST(SevenDofPhysics, LateralVelocityPerturbationDecays) {
  SevenDofModel model(test::plain_vehicle());
  model.reset(InitialCondition{20.0, 0.0});
  SevenDofState s = model.state();
  s.Vy_mps = 0.5;
  model.set_state(s, Eigen::Vector2d::Zero());
  for (const WheelOutputs& w : model.outputs().wheel) {
    EXPECT_LT(w.slip_angle_rad, 0.0);
    EXPECT_LT(w.Fy_N, 0.0);  // against +Vy
  }
  run(model, VehicleInputs{}, 2.0);
  EXPECT_LT(std::abs(model.state().Vy_mps), 0.01 * 0.5);
  EXPECT_LT(std::abs(model.state().yaw_rate_radps), 1e-3);
}

TEST(SevenDofPhysics, YawRatePerturbationDecays) {
  SevenDofModel model(test::plain_vehicle());
  model.reset(InitialCondition{25.0, 0.0});
  SevenDofState s = model.state();
  s.yaw_rate_radps = 0.3;
  model.set_state(s, Eigen::Vector2d::Zero());
  run(model, VehicleInputs{}, 2.0);
  EXPECT_LT(std::abs(model.state().yaw_rate_radps), 0.01 * 0.3);
}

// Linear single-track model (bicycle) steady state for front steer delta at speed v, axle
// cornering stiffnesses Cf, Cr: solve 0 = (Fyf + Fyr)/m - v r and 0 = lf Fyf - lr Fyr.
Eigen::Vector2d bicycle_steady_state(double m, double lf, double lr, double Cf, double Cr, double v,
                                     double delta) {
  // Unknowns Vy, r; Fyf = Cf (delta - (Vy + lf r)/v), Fyr = Cr (-(Vy - lr r)/v).
  Eigen::Matrix2d A;
  A << -(Cf + Cr) / v, -(Cf * lf - Cr * lr) / v - m * v,  //
      -(Cf * lf - Cr * lr) / v, -(Cf * lf * lf + Cr * lr * lr) / v;
  const Eigen::Vector2d b(-Cf * delta, -Cf * lf * delta);
  return A.colPivHouseholderQr().solve(b);
}

TEST(SevenDofPhysics, SteadyCorneringMatchesLinearSingleTrack) {
  SevenDofParams p = test::plain_vehicle();
  p.cg_to_front_axle_m = 1.1;  // unequal axle loads: non-zero side slip at steady state
  p.cg_to_rear_axle_m = 1.645;
  SevenDofModel model(p);
  const double v = 20.0;
  const double delta = 0.008;  // a_y about 1.2 m/s^2 (0.12 g)
  model.reset(InitialCondition{v, 0.0});
  // Hold the speed against the induced drag with a small rear torque (found by a PI below).
  VehicleInputs in = test::steer_front(delta);
  double integral = 0.0;
  for (int k = 0; k < 8000; ++k) {
    const double error = v - model.state().Vx_mps;
    integral += error * 1e-3;
    in.drive_torque_Nm[kRearLeft] = in.drive_torque_Nm[kRearRight] = 200 * error + 200 * integral;
    ASSERT_EQ(model.step(in, 1e-3), StepStatus::kOk);
  }
  const SevenDofState s = model.state();
  // The model's own cornering stiffnesses at its static loads: B C D Fz / Fz0 per wheel.
  const double L = 2.745;
  const double per_load = p.lateral.B * p.lateral.C * p.lateral.D_N / p.tire_nominal_load_N;
  const double Cf = per_load * p.mass_kg * kG * 1.645 / L;
  const double Cr = per_load * p.mass_kg * kG * 1.1 / L;
  const Eigen::Vector2d ref = bicycle_steady_state(p.mass_kg, 1.1, 1.645, Cf, Cr, s.Vx_mps, delta);
  EXPECT_NEAR(s.yaw_rate_radps, ref.y(), 0.01 * std::abs(ref.y()));
  EXPECT_NEAR(s.Vy_mps, ref.x(), 0.03 * std::abs(ref.x()));
  const double ay = model.outputs().imu_specific_force_mps2.y();
  EXPECT_NEAR(ay, s.Vx_mps * s.yaw_rate_radps, 0.01 * ay);  // steady: a_y = v r
  EXPECT_LT(ay, 0.3 * kG);
}

// Coast-down from physics: rolling wheels add 4 J / (R R_eff) to the translational mass, the
// rolling resistance torque f Fz R (eq. 4) and drag decelerate.
TEST(SevenDofPhysics, CoastDownDecelerationMatchesResistances) {
  SevenDofParams p = test::plain_vehicle();
  p.rolling_resistance = 0.0113;
  p.drag_area_m2 = 0.36;
  p.air_density_kgpm3 = 1.22;
  SevenDofModel model(p);
  model.reset(InitialCondition{30.0, 0.0});
  run(model, VehicleInputs{}, 0.5);  // settle the small rolling slip
  const double v0 = model.state().Vx_mps;
  run(model, VehicleInputs{}, 1.0);
  const double v1 = model.state().Vx_mps;
  const double v_mid = 0.5 * (v0 + v1);
  const double m_eff = p.mass_kg + 4 * p.wheel_inertia_kgm2 / (0.33 * 0.33);
  const double expected = (0.5 * 1.22 * 0.36 * v_mid * v_mid + 0.0113 * p.mass_kg * kG) / m_eff;
  EXPECT_NEAR((v0 - v1) / 1.0, expected, 0.01 * expected);
}

// Powertrain (the twin-track chain): power-limited acceleration at speed equals
// P / (m_eff v); at 10 kW per wheel the slip loss (kappa about 0.5 %) stays inside the 1 %.
TEST(SevenDofPhysics, PowerLimitedAccelerationMatchesPowerOverSpeed) {
  SevenDofParams p = test::plain_vehicle();
  p.powertrain = PowertrainParams{{false, false, true, true},
                                  {2000.0, 2000.0, 2000.0, 2000.0},
                                  60000.0,
                                  PowerLimitMode::kPerWheel,
                                  {10e3, 10e3, 10e3, 10e3}};
  SevenDofModel model(p);
  model.reset(InitialCondition{25.0, 0.0});
  VehicleInputs in;
  in.drive_torque_Nm = {2000.0, 2000.0, 2000.0, 2000.0};
  ASSERT_EQ(model.step(in, 1e-3), StepStatus::kOk);
  // Rate limit first: 60 000 N m/s for 1 ms; undriven front wheels get nothing.
  EXPECT_NEAR(model.outputs().wheel[kRearLeft].drive_torque_Nm, 60.0, 1e-9);
  EXPECT_EQ(model.outputs().wheel[kFrontLeft].drive_torque_Nm, 0.0);
  run(model, in, 1.0);
  const double v0 = model.state().Vx_mps;
  run(model, in, 0.2);
  const double v1 = model.state().Vx_mps;
  const double v = 0.5 * (v0 + v1);
  const double m_eff = p.mass_kg + 4 * p.wheel_inertia_kgm2 / (0.33 * 0.33);
  const double expected = 2 * 10e3 / (m_eff * v);
  EXPECT_NEAR((v1 - v0) / 0.2, expected, 0.01 * expected);
}

// Algebraic loop (eqs. 11 to 13 use a_x, a_y): the model uses the previous sub-step's mean
// acceleration. At a steady state that lag vanishes: the loads satisfy the text's equations
// with the accelerations the forces produce, and the roll moment balances m a_y h_g.
TEST(SevenDofPhysics, LoadTransferIsConsistentWithAccelerationAtSteadyState) {
  SevenDofParams p = test::plain_vehicle();
  SevenDofModel model(p);
  model.reset(InitialCondition{15.0, 0.0});
  VehicleInputs in = test::steer_front(0.05);
  in.drive_torque_Nm[kRearLeft] = in.drive_torque_Nm[kRearRight] = 150.0;
  run(model, in, 6.0);
  const VehicleOutputs& o = model.outputs();
  const double ax = o.imu_specific_force_mps2.x();
  const double ay = o.imu_specific_force_mps2.y();
  ASSERT_GT(ay, 3.0);
  const double m = p.mass_kg, L = 2.745, d = 1.7, hg = 0.5, l = 1.3725;
  EXPECT_NEAR(o.wheel[kFrontLeft].Fz_N, m / L * (0.5 * kG * l - 0.5 * ax * hg - ay * hg * l / d),
              1.0);
  EXPECT_NEAR(o.wheel[kFrontRight].Fz_N, m / L * (0.5 * kG * l - 0.5 * ax * hg + ay * hg * l / d),
              1.0);
  double roll_moment = 0.0;
  double pitch_moment = 0.0;
  double total = 0.0;
  const double x[4] = {l, l, -l, -l};
  const double y[4] = {d / 2, -d / 2, d / 2, -d / 2};
  for (std::size_t i = 0; i < kWheelCount; ++i) {
    roll_moment += -y[i] * o.wheel[i].Fz_N;
    pitch_moment += -x[i] * o.wheel[i].Fz_N;
    total += o.wheel[i].Fz_N;
  }
  EXPECT_NEAR(total, m * kG, 1e-6);
  EXPECT_NEAR(roll_moment, m * ay * hg, 0.002 * m * ay * hg);
  EXPECT_NEAR(pitch_moment, m * ax * hg, 2.0);
}

// The lag of one sub-step converges with the step: a braking-in-a-turn transient (loads
// changing fast) gives the same result at 1 ms and 0.1 ms; and the load sequence after a
// brake step approaches its new value without oscillating (the loop's gain h_g/L * mu < 1).
TEST(SevenDofPhysics, LoadTransferLagConvergesAndDoesNotOscillate) {
  auto simulate = [](double dt, std::vector<double>* front_load) {
    SevenDofModel model(test::plain_vehicle());
    model.reset(InitialCondition{25.0, 0.0});
    VehicleInputs in = test::steer_front(0.03);
    const int steps = static_cast<int>(std::lround(2.0 / dt));
    for (int k = 0; k < steps; ++k) {
      if (k == steps / 2) in.brake_torque_Nm = {900.0, 900.0, 500.0, 500.0};
      EXPECT_EQ(model.step(in, dt), StepStatus::kOk);
      if (front_load && k >= steps / 2) {
        front_load->push_back(model.outputs().wheel[kFrontLeft].Fz_N +
                              model.outputs().wheel[kFrontRight].Fz_N);
      }
    }
    return model.state();
  };
  std::vector<double> front_load;
  const SevenDofState coarse = simulate(1e-3, &front_load);
  const SevenDofState fine = simulate(1e-4, nullptr);
  EXPECT_NEAR(coarse.Vx_mps, fine.Vx_mps, 0.01 * std::abs(fine.Vx_mps));
  EXPECT_NEAR(coarse.yaw_rate_radps, fine.yaw_rate_radps, 0.01 * std::abs(fine.yaw_rate_radps));
  // Front load rises under braking; the first 30 ms must not overshoot and come back.
  for (std::size_t k = 1; k < 30; ++k) EXPECT_GE(front_load[k], front_load[k - 1] - 1e-6) << k;
}

// Step-size convergence on a step steer (issue 3 item 5): 1 ms and 0.1 ms within 1 %.
TEST(SevenDofPhysics, StepSteerConvergesWithStepSize) {
  auto simulate = [](double dt) {
    SevenDofModel model(test::plain_vehicle());
    model.reset(InitialCondition{25.0, 0.0});
    const int steps = static_cast<int>(std::lround(3.0 / dt));
    for (int k = 0; k < steps; ++k) {
      const double t = k * dt;
      const double delta = t < 0.5 ? 0.0 : std::min(1.0, (t - 0.5) / 0.1) * 0.04;
      EXPECT_EQ(model.step(test::steer_front(delta), dt), StepStatus::kOk);
    }
    return model.state();
  };
  const SevenDofState coarse = simulate(1e-3);
  const SevenDofState fine = simulate(1e-4);
  EXPECT_NEAR(coarse.yaw_rate_radps, fine.yaw_rate_radps, 0.01 * std::abs(fine.yaw_rate_radps));
  EXPECT_NEAR(coarse.Vy_mps, fine.Vy_mps, 0.01 * std::abs(fine.Vy_mps));
  EXPECT_NEAR(coarse.y_m, fine.y_m, 0.01 * std::abs(fine.y_m));
}

// Rigid-body kinematics: an accelerometer at p = (1, 0, 0.3) m reads the CG's specific force
// plus (-r^2 p_x, r_dot p_x); r_dot is taken by finite differences of the outputs.
TEST(SevenDofPhysics, ImuAtOffsetPointAddsRigidBodyTerms) {
  SevenDofParams p = test::plain_vehicle();
  p.imu_position_m = Eigen::Vector3d(1.0, 0.0, 0.3);
  SevenDofModel offset(p);
  SevenDofModel at_cg(test::plain_vehicle());
  offset.reset(InitialCondition{15.0, 0.0});
  at_cg.reset(InitialCondition{15.0, 0.0});
  const double dt = 1e-3;
  double r_prev = 0.0;
  const VehicleInputs in = test::steer_front(0.04);  // steering step at t = 0, held
  for (int k = 0; k < 151; ++k) {                    // inside the transient, r_dot is large
    ASSERT_EQ(offset.step(in, dt), StepStatus::kOk);
    ASSERT_EQ(at_cg.step(in, dt), StepStatus::kOk);
    if (k == 49) r_prev = offset.outputs().angular_rate_body_radps.z();
    if (k == 50) {
      const VehicleOutputs& o = offset.outputs();
      const VehicleOutputs& c = at_cg.outputs();
      const double r = o.angular_rate_body_radps.z();
      SevenDofModel probe = offset;  // one more step for the central difference
      ASSERT_EQ(probe.step(in, dt), StepStatus::kOk);
      const double r_dot = (probe.outputs().angular_rate_body_radps.z() - r_prev) / (2 * dt);
      ASSERT_GT(std::abs(r_dot), 0.1);
      EXPECT_NEAR(o.imu_specific_force_mps2.x() - c.imu_specific_force_mps2.x(), -r * r, 1e-6);
      EXPECT_NEAR(o.imu_specific_force_mps2.y() - c.imu_specific_force_mps2.y(), r_dot,
                  0.01 * std::abs(r_dot));
      EXPECT_DOUBLE_EQ(o.imu_specific_force_mps2.z(), 9.81);
      EXPECT_DOUBLE_EQ(o.euler_rad.x(), 0.0);
      EXPECT_DOUBLE_EQ(o.euler_rad.y(), 0.0);
    }
  }
}

}  // namespace
// Beyond the lift-off acceleration a wheel carries nothing and is reported lifted; the
// loads still add up to m g, and while only one wheel is off the ground the other three
// carry the pitch and roll moments of the load transfer, -m h a_x and -m h a_y (three
// wheels are statically determinate). A steer ramp at 30 m/s into a spin; 70 % of the
// lateral transfer on the front axle, so the inner front wheel lifts first, at
// a_y = (m g / 4) / (0.7 m h / track) = 1.21 g. Beyond the tipping limit the model does
// not roll the car over; only the total is kept there.
TEST(SevenDofPhysics, LiftedWheelCarriesNothingAndTheOthersCarryTheWeight) {
  SevenDofParams p = test::plain_vehicle();
  p.lateral_transfer_front_share = 0.7;
  SevenDofModel model(p);
  model.reset({30.0, 0.0});
  const double m = p.mass_kg, g = p.gravity_mps2, h = p.cg_height_m;
  const std::array<double, 4> x{p.cg_to_front_axle_m, p.cg_to_front_axle_m, -p.cg_to_rear_axle_m,
                                -p.cg_to_rear_axle_m};
  const std::array<double, 4> y{0.5 * p.track_m, -0.5 * p.track_m, 0.5 * p.track_m,
                                -0.5 * p.track_m};
  int one_lifted = 0;
  for (int k = 0; k < 4000; ++k) {
    ASSERT_EQ(model.step(test::steer_front(0.2 * (k + 1) / 4000.0), 1e-3), StepStatus::kOk);
    const VehicleOutputs& o = model.outputs();
    const Eigen::Vector2d a = model.load_transfer_acceleration();
    double total = 0.0, pitch = 0.0, roll = 0.0;
    int lifted = 0;
    for (std::size_t i = 0; i < 4; ++i) {
      const WheelOutputs& w = o.wheel[i];
      ASSERT_GE(w.Fz_N, 0.0);
      EXPECT_EQ(w.lifted, w.Fz_N == 0.0);
      lifted += w.lifted ? 1 : 0;
      total += w.Fz_N;
      pitch += w.Fz_N * x[i];
      roll += w.Fz_N * y[i];
    }
    EXPECT_NEAR(total, m * g, 1e-9 * m * g) << "step " << k;
    // Below the rigid car's tipping limit g track / (2 h) = 1.70 g (the inner rear wheel
    // would lift too), with a margin for the longitudinal transfer.
    const double tipping = g * p.track_m / (2.0 * h);
    if (lifted == 0 || (lifted == 1 && std::abs(a.y()) < 0.98 * tipping)) {
      EXPECT_NEAR(pitch, -m * h * a.x(), 1e-6 * m * g) << "step " << k;
      EXPECT_NEAR(roll, -m * h * a.y(), 1e-6 * m * g) << "step " << k;
      if (lifted == 1) {
        ++one_lifted;
        EXPECT_GT(std::abs(a.y()), 1.2 * g);
      }
    }
  }
  EXPECT_GT(one_lifted, 10);  // the ramp goes through the one-wheel-lifted range
}

}  // namespace hil::model
