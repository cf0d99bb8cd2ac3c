// Twin-track model against physics worked by hand: static equilibrium, free rolling
// and coast-down, torque-free rigid body, steady-state circle, power-limited launch,
// locked-wheel braking, step-size convergence, high-speed stability.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "test_support.hpp"

namespace hil::model {
namespace {

using test::kGravity;

Eigen::Matrix3d body_to_earth(const Eigen::Vector3d& euler) {
  return (Eigen::AngleAxisd(euler.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(euler.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(euler.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

double total_Fz(const VehicleOutputs& o) {
  double sum = 0.0;
  for (const auto& w : o.wheel) sum += w.Fz_N;
  return sum;
}

TEST(TwinTrackPhysics, StaticEquilibrium) {
  const TwinTrackParams p = test::original_params();
  auto model = test::make_original_model();
  // Start 2 cm too high and let the dampers settle it.
  TwinTrackState s = model->state();
  s.position_earth_m.z() += 0.02;
  model->set_state(s);
  ASSERT_TRUE(test::run(*model, VehicleInputs{}, 5.0));
  const VehicleOutputs& o = model->outputs();
  const double weight = p.mass_kg * kGravity;
  EXPECT_NEAR(total_Fz(o), weight, 1e-6 * weight);
  // Front/rear split by Lr/L, Lf/L. The springs differ front/rear, so the body pitches
  // by about (3188/30000 - 3188/40000)/2.745 = 0.0097 rad, which moves the anchors
  // (h = 0.25 m below the CG) by h sin(theta) = 2.4 mm horizontally: 0.2 % of the split.
  const double front = o.wheel[kFrontLeft].Fz_N + o.wheel[kFrontRight].Fz_N;
  EXPECT_NEAR(front, weight * p.cg_to_rear_axle_m / p.wheelbase_m(), 0.003 * weight / 2);
  EXPECT_NEAR(o.euler_rad.y(), (3188.25 / 30000 - 3188.25 / 40000) / 2.745, 2e-4);
  // Exact moment balance with vertical forces at the anchors' earth positions.
  const Eigen::Matrix3d R = body_to_earth(o.euler_rad);
  const double h = p.cg_to_spring_anchor_m;
  const Eigen::Vector3d anchors[4] = {{p.cg_to_front_axle_m, 0.85, -h},
                                      {p.cg_to_front_axle_m, -0.85, -h},
                                      {-p.cg_to_rear_axle_m, 0.85, -h},
                                      {-p.cg_to_rear_axle_m, -0.85, -h}};
  double pitch_moment = 0.0;
  for (std::size_t i = 0; i < 4; ++i) {
    const Eigen::Vector3d a = R * anchors[i];
    pitch_moment += o.wheel[i].Fz_N * a.x();
    // Spring compression from the geometry: free length minus the anchor's height above
    // the wheel centre (which is at z = r on the road), equals load / stiffness.
    const double compression =
        p.spring_free_length_m - (o.position_earth_m.z() + a.z() - p.wheel_radius_m);
    const double stiffness = i < 2 ? 30000.0 : 40000.0;
    EXPECT_NEAR(compression, o.wheel[i].Fz_N / stiffness, 1e-7) << i;
  }
  EXPECT_NEAR(pitch_moment, 0.0, 1e-5 * weight);
  // Accelerometer at rest reads +g along the earth vertical.
  EXPECT_NEAR(o.imu_specific_force_mps2.norm(), kGravity, 1e-6);
  EXPECT_NEAR(o.speed_over_ground_mps, 0.0, 1e-6);
}

// Coast-down from 30 m/s: deceleration at 25 m/s. The issue's formula (aero +
// rolling)/m neglects the rotating wheels; with them the mass is m + 4 J / r^2.
void expect_coast_down(double wheel_inertia, double dt, bool effective_mass) {
  TwinTrackParams p = test::original_params();
  p.wheel_inertia_kgm2 = wheel_inertia;
  auto model = test::make_model(p, test::original_tire(), test::original_tire());
  model->reset({30.0, 0.0});
  const VehicleOutputs& o = model->outputs();
  while (o.speed_over_ground_mps > 25.0)
    ASSERT_EQ(model->step(VehicleInputs{}, dt), StepStatus::kOk);
  const double v0 = o.speed_over_ground_mps;
  const double t0 = o.time_s;
  ASSERT_TRUE(test::run(*model, VehicleInputs{}, 0.2, dt));
  const double decel = (v0 - o.speed_over_ground_mps) / (o.time_s - t0);
  const double v = 0.5 * (v0 + o.speed_over_ground_mps);
  const double resistance = 0.5 * 1.22 * 0.18 * 2.0 * v * v + 0.0113 * 1300 * kGravity;
  const double mass = 1300.0 + (effective_mass ? 4.0 * wheel_inertia / (0.33 * 0.33) : 0.0);
  EXPECT_NEAR(decel, resistance / mass, 0.01 * resistance / mass);

  // Free rolling: omega r / v = 1 + kappa with the small slip that carries the rolling
  // resistance less what the decelerating wheel gives back: Fx = -fr Fz + J decel / r^2,
  // kappa = Fx / (B C D Fz/Fz0). (Horizontal speed: body vx is shorter by cos(pitch).)
  for (std::size_t i = 0; i < 4; ++i) {
    const double Fz = o.wheel[i].Fz_N;
    const double Fx = -0.0113 * Fz + wheel_inertia * decel / (0.33 * 0.33);
    const double kappa = Fx / (7.0 * 1.6 * 8600.0 * Fz / 4000.0);
    EXPECT_NEAR(o.wheel[i].omega_radps * 0.33 / o.speed_over_ground_mps, 1.0 + kappa, 2e-5) << i;
  }
}

TEST(TwinTrackPhysics, CoastDownWithRotatingWheels) { expect_coast_down(1.0, 1e-3, true); }

TEST(TwinTrackPhysics, CoastDownIssueFormulaWithLightWheels) {
  // J = 0.01 kg m^2 makes the wheel inertia negligible (0.03 %); the stiffer wheel mode
  // needs the smaller step.
  expect_coast_down(0.01, 1e-4, false);
}

TEST(TwinTrackPhysics, TorqueFreeRigidBodyConservesEnergyAndAngularMomentum) {
  TwinTrackParams p = test::original_params();
  p.drag_coefficient = 0.0;
  p.inertia_kgm2 << 200, 0, -30, 0, 1300, 0, -30, 0, 1400;  // with a product of inertia
  auto model = test::make_model(p, test::original_tire(), test::original_tire());
  // Thrown up from 10 m at 49.05 m/s: airborne (springs unloaded) for the whole 10 s.
  TwinTrackState s;
  s.position_earth_m = {0.0, 0.0, 10.0};
  s.velocity_body_mps = {0.0, 0.0, 49.05};
  s.angular_rate_body_radps = {0.05, 0.05, 2.0};  // near the stable (max inertia) axis
  model->set_state(s);
  const auto invariants = [&](double& energy, Eigen::Vector3d& momentum) {
    const TwinTrackState& x = model->state();
    const Eigen::Matrix3d R = body_to_earth(x.euler_rad);
    const Eigen::Vector3d& w = x.angular_rate_body_radps;
    energy = 0.5 * p.mass_kg * x.velocity_body_mps.squaredNorm() + 0.5 * w.dot(p.inertia_kgm2 * w) +
             p.mass_kg * kGravity * x.position_earth_m.z();
    momentum = R * (p.inertia_kgm2 * w);
  };
  double e0 = 0, e1 = 0;
  Eigen::Vector3d l0, l1;
  invariants(e0, l0);
  double min_height = 1e9;
  for (int k = 0; k < 10000; ++k) {
    ASSERT_EQ(model->step(VehicleInputs{}, 1e-3), StepStatus::kOk);
    min_height = std::min(min_height, model->state().position_earth_m.z());
    for (const auto& w : model->outputs().wheel) ASSERT_EQ(w.Fz_N, 0.0);
  }
  invariants(e1, l1);
  EXPECT_GT(min_height, 9.0);
  EXPECT_NEAR(e1, e0, 1e-6 * std::fabs(e0));
  EXPECT_NEAR((l1 - l0).norm(), 0.0, 1e-6 * l0.norm());
  EXPECT_GT(std::fabs(model->state().euler_rad.x()), 1e-3);  // it really tumbled
}

// Steady-state circle with constant front steer and a speed controller on the rear
// wheels. Reference: the linear single-track model built from the model's own axle
// loads in the turn (which place its CG: a = L Fz_r / W, b = L Fz_f / W), its own
// cornering stiffnesses at those loads, and the tires' pneumatic trail
// t = |BCD|_Mz / |BCD|_Fy (the aligning moments act on the body):
//   K = m / L * ((b + t_f) / C_f - (a - t_r) / C_r),  delta = L / R + K a_y.
// Rolling resistance is off here: on a twin track the outer wheels' larger rolling
// resistance adds a yaw moment (about 3 % of K for the original) that a single-track
// model does not have.
double measured_understeer(const SimplifiedPacejkaParams& front,
                           const SimplifiedPacejkaParams& rear, double speed, double steer,
                           double& reference) {
  TwinTrackParams p = test::original_params();
  p.powertrain.driven = {false, false, true, true};
  p.rolling_resistance_coefficient = 0.0;
  auto model = test::make_model(p, front, rear);
  model->reset({speed, 0.0});
  VehicleInputs in;
  in.steer_angle_rad = {steer, steer, 0.0, 0.0};
  const VehicleOutputs& o = model->outputs();
  for (int k = 0; k < 12000; ++k) {
    const double torque = 400.0 * (speed - o.velocity_body_mps.x());
    in.drive_torque_Nm = {0.0, 0.0, torque, torque};
    if (model->step(in, 1e-3) != StepStatus::kOk) return NAN;
  }
  const double L = p.wheelbase_m();
  const auto stiffness = [&](std::size_t i) {
    return model->tire(i).cornering_stiffness_N_per_rad(o.wheel[i].Fz_N);
  };
  const double C_f = stiffness(kFrontLeft) + stiffness(kFrontRight);
  const double C_r = stiffness(kRearLeft) + stiffness(kRearRight);
  const double Fz_f = o.wheel[kFrontLeft].Fz_N + o.wheel[kFrontRight].Fz_N;
  const double Fz_r = o.wheel[kRearLeft].Fz_N + o.wheel[kRearRight].Fz_N;
  const double a = L * Fz_r / (Fz_f + Fz_r);
  const double b = L * Fz_f / (Fz_f + Fz_r);
  const auto trail = [](const SimplifiedPacejkaParams& t) {
    return std::fabs(t.Mz.B * t.Mz.C * t.Mz.D) / std::fabs(t.Fy.B * t.Fy.C * t.Fy.D);
  };
  reference = p.mass_kg / L * ((b + trail(front)) / C_f - (a - trail(rear)) / C_r);
  const double vx = o.velocity_body_mps.x();
  const double yaw_rate = o.angular_rate_body_radps.z();
  const double lateral_acceleration = vx * yaw_rate;
  EXPECT_LT(lateral_acceleration, 0.3 * kGravity);
  EXPECT_GT(lateral_acceleration, 0.1 * kGravity);
  return (steer - L * yaw_rate / vx) / lateral_acceleration;
}

TEST(TwinTrackPhysics, SteadyStateCircleUndersteerOriginal) {
  double reference = 0;
  const double K =
      measured_understeer(test::original_tire(), test::original_tire(), 15.0, 0.026, reference);
  EXPECT_NEAR(K, reference, 0.05 * reference);
  RecordProperty("understeer_measured", testing::PrintToString(K));
  RecordProperty("understeer_reference", testing::PrintToString(reference));
}

TEST(TwinTrackPhysics, SteadyStateCircleUndersteerStaggeredTires) {
  SimplifiedPacejkaParams rear = test::original_tire();
  rear.Fy.D *= 1.25;
  rear.Mz.D *= 1.25;
  double reference = 0;
  const double K = measured_understeer(test::original_tire(), rear, 15.0, 0.027, reference);
  EXPECT_NEAR(K, reference, 0.05 * reference);
  RecordProperty("understeer_measured", testing::PrintToString(K));
  RecordProperty("understeer_reference", testing::PrintToString(reference));
}

TEST(TwinTrackPhysics, PowerLimitedLaunch) {
  // Rear drive, 2 x 200 kW. A stiff test tire (10 x B_x) keeps the slip power loss
  // (a factor 1 / (1 + kappa)) below 0.4 %; the rotating wheels add 4 J / r^2 to the mass.
  TwinTrackParams p = test::original_params();
  p.powertrain.driven = {false, false, true, true};
  SimplifiedPacejkaParams tire = test::original_tire();
  tire.Fx.B *= 10.0;
  auto model = test::make_model(p, tire, tire);
  model->reset({40.0, 0.0});
  VehicleInputs in;
  in.drive_torque_Nm = {0.0, 0.0, 2000.0, 2000.0};
  const VehicleOutputs& o = model->outputs();
  while (o.speed_over_ground_mps < 50.0) ASSERT_EQ(model->step(in, 1e-3), StepStatus::kOk);
  // Power-limited, not torque-limited: 200 kW at 50/0.33 rad/s is 1320 N m < 2000 N m.
  // (The limit uses omega at the start of each 1 ms step; the wheel accelerates within it.)
  EXPECT_NEAR(o.wheel[kRearLeft].drive_torque_Nm * o.wheel[kRearLeft].omega_radps, 200e3, 200.0);
  const double v0 = o.speed_over_ground_mps, t0 = o.time_s;
  ASSERT_TRUE(test::run(*model, in, 0.05));
  const double accel = (o.speed_over_ground_mps - v0) / (o.time_s - t0);
  const double v = 0.5 * (v0 + o.speed_over_ground_mps);
  const double expected = (400e3 / v - 0.5 * 1.22 * 0.18 * 2.0 * v * v - 0.0113 * 1300 * kGravity) /
                          (1300.0 + 4.0 / (0.33 * 0.33));
  EXPECT_NEAR(accel, expected, 0.01 * expected);
}

TEST(TwinTrackPhysics, LockedWheelsSlideAtTheSlidingFriction) {
  // kappa = -1 with locked wheels: mu = 8600/4000 * sin(1.6 atan(7 + 0.5 (7 - atan 7)))
  // = 2.15 * 0.711239 = 1.52916; the wheels do not rotate, so m is the whole mass.
  auto model = test::make_original_model();
  model->reset({20.0, 0.0});
  VehicleInputs in;
  in.brake_torque_Nm = {6000, 6000, 6000, 6000};
  const VehicleOutputs& o = model->outputs();
  while (o.speed_over_ground_mps > 15.0) ASSERT_EQ(model->step(in, 1e-3), StepStatus::kOk);
  for (const auto& w : o.wheel) EXPECT_EQ(w.omega_radps, 0.0);
  const double v0 = o.speed_over_ground_mps, t0 = o.time_s;
  ASSERT_TRUE(test::run(*model, in, 0.1));
  const double decel = (v0 - o.speed_over_ground_mps) / (o.time_s - t0);
  const double v = 0.5 * (v0 + o.speed_over_ground_mps);
  const double expected = 1.52916 * kGravity + 0.5 * 1.22 * 0.18 * 2.0 * v * v / 1300.0;
  EXPECT_NEAR(decel, expected, 0.005 * expected);
}

TEST(TwinTrackPhysics, AccelerometerAtItsMountingPoint) {
  // In a turn, the IMU 1 m ahead, 0.5 m left and 0.3 m above the CG reads the CG's
  // specific force plus dOmega/dt x p + Omega x (Omega x p) (rigid body kinematics;
  // dOmega/dt from the rates of two successive steps: the car slows in the turn).
  const Eigen::Vector3d p(1.0, 0.5, 0.3);
  Eigen::Vector3d at_cg = Eigen::Vector3d::Zero(), at_p = Eigen::Vector3d::Zero();
  Eigen::Vector3d rate = Eigen::Vector3d::Zero(), rate_before = Eigen::Vector3d::Zero();
  for (bool offset : {false, true}) {
    TwinTrackParams params = test::original_params();
    if (offset) params.imu_position_m = p;
    auto model = test::make_model(params, test::original_tire(), test::original_tire());
    model->reset({12.0, 0.0});
    VehicleInputs in;
    in.steer_angle_rad = {0.08, 0.08, 0.0, 0.0};
    ASSERT_TRUE(test::run(*model, in, 6.0));
    rate_before = model->outputs().angular_rate_body_radps;
    ASSERT_TRUE(test::run(*model, in, 1e-3));
    (offset ? at_p : at_cg) = model->outputs().imu_specific_force_mps2;
    rate = model->outputs().angular_rate_body_radps;
  }
  EXPECT_GT(rate.z(), 0.2);
  EXPECT_GT(at_cg.y(), 2.0);  // centripetal, to the left
  const Eigen::Vector3d rate_change = (rate - rate_before) / 1e-3;
  const Eigen::Vector3d expected = at_cg + rate_change.cross(p) + rate.cross(rate.cross(p));
  EXPECT_NEAR((at_p - expected).norm(), 0.0, 2e-4);
  EXPECT_GT((at_p - at_cg).norm(), 0.05);
}

struct Trace {
  std::vector<double> yaw_rate, lateral_acceleration, roll;
};

Trace step_steer(double dt) {
  auto model = test::make_original_model();
  model->reset({20.0, 0.0});
  VehicleInputs in;
  Trace trace;
  const long steps = std::lround(3.0 / dt);
  const long every = std::lround(0.01 / dt);
  for (long k = 1; k <= steps; ++k) {
    const double steer = static_cast<double>(k) * dt > 0.2 + 1e-9 ? 0.04 : 0.0;
    in.steer_angle_rad = {steer, steer, 0.0, 0.0};
    if (model->step(in, dt) != StepStatus::kOk) return {};
    if (k % every == 0) {
      const VehicleOutputs& o = model->outputs();
      trace.yaw_rate.push_back(o.angular_rate_body_radps.z());
      trace.lateral_acceleration.push_back(o.imu_specific_force_mps2.y());
      trace.roll.push_back(o.euler_rad.x());
    }
  }
  return trace;
}

void expect_within_percent(const std::vector<double>& a, const std::vector<double>& b) {
  ASSERT_EQ(a.size(), b.size());
  double peak = 0.0, worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    peak = std::max(peak, std::fabs(b[i]));
    worst = std::max(worst, std::fabs(a[i] - b[i]));
  }
  EXPECT_GT(peak, 0.0);
  EXPECT_LT(worst, 0.01 * peak);
}

TEST(TwinTrackPhysics, StepSteerConvergesBetween1msAnd0_1ms) {
  const Trace coarse = step_steer(1e-3);
  const Trace fine = step_steer(1e-4);
  expect_within_percent(coarse.yaw_rate, fine.yaw_rate);
  expect_within_percent(coarse.lateral_acceleration, fine.lateral_acceleration);
  expect_within_percent(coarse.roll, fine.roll);
}

// From 70 m/s: a steered second, then hard braking; 1 ms agrees with 0.1 ms.
Eigen::Vector3d high_speed_run(double dt) {
  auto model = test::make_original_model();
  model->reset({70.0, 0.0});
  VehicleInputs in;
  in.steer_angle_rad = {0.01, 0.01, 0, 0};
  in.drive_torque_Nm = {1000, 1000, 1500, 1500};  // power-limited at this speed
  if (!test::run(*model, in, 1.0, dt)) return Eigen::Vector3d::Constant(NAN);
  in = {};
  in.brake_torque_Nm = {1200, 1200, 800, 800};
  if (!test::run(*model, in, 1.0, dt)) return Eigen::Vector3d::Constant(NAN);
  const VehicleOutputs& o = model->outputs();
  return {o.speed_over_ground_mps, o.angular_rate_body_radps.z(), o.position_earth_m.y()};
}

TEST(TwinTrackPhysics, StableAt70mpsAtBothSteps) {
  const Eigen::Vector3d coarse = high_speed_run(1e-3);
  const Eigen::Vector3d fine = high_speed_run(1e-4);
  ASSERT_TRUE(coarse.allFinite());
  ASSERT_TRUE(fine.allFinite());
  EXPECT_LT(fine.x(), 68.0);
  EXPECT_NEAR(coarse.x(), fine.x(), 0.01 * fine.x());
  EXPECT_NEAR(coarse.y(), fine.y(), 0.01 * std::fabs(fine.y()) + 1e-3);
  EXPECT_NEAR(coarse.z(), fine.z(), 0.01 * std::fabs(fine.z()) + 0.01);
}

}  // namespace
// The torque-rate limiter acts once per loop period: the commanded torque ramps at
// 60 000 N m/s, i.e. 60 N m per 1 ms frame, whatever the integrator's sub-step, and the
// launch is the same with 1 ms and 0.1 ms sub-steps.
struct Launch {
  std::vector<double> torque_Nm;  // rear-left applied torque per frame
  double speed_mps = 0.0;         // after 3 s
};

Launch full_torque_launch(double max_substep_s) {
  TwinTrackParams p = test::original_params();
  p.max_substep_s = max_substep_s;
  auto model = test::make_model(p, test::original_tire(), test::original_tire());
  VehicleInputs in;
  in.drive_torque_Nm = {1200.0, 1200.0, 2000.0, 2000.0};
  Launch launch;
  for (int k = 0; k < 3000; ++k) {
    if (model->step(in, 1e-3) != StepStatus::kOk) return {};
    launch.torque_Nm.push_back(model->outputs().wheel[kRearLeft].drive_torque_Nm);
  }
  launch.speed_mps = model->outputs().speed_over_ground_mps;
  return launch;
}

TEST(TwinTrackPhysics, TorqueRateLimitActsOncePerLoopPeriod) {
  const Launch coarse = full_torque_launch(1e-3);
  const Launch fine = full_torque_launch(1e-4);
  ASSERT_EQ(coarse.torque_Nm.size(), 3000u);
  ASSERT_EQ(fine.torque_Nm.size(), 3000u);
  for (int k = 0; k < 40; ++k) {  // 2000 N m reached after 34 frames; no power limit yet
    const double ramp = std::min(60.0 * (k + 1), 2000.0);
    EXPECT_NEAR(coarse.torque_Nm[static_cast<std::size_t>(k)], ramp, 1e-9) << k;
    EXPECT_NEAR(fine.torque_Nm[static_cast<std::size_t>(k)], ramp, 1e-9) << k;
  }
  std::printf("launch speed after 3 s: %.6f m/s (1 ms sub-steps), %.6f m/s (0.1 ms)\n",
              coarse.speed_mps, fine.speed_mps);
  EXPECT_NEAR(coarse.speed_mps, fine.speed_mps, 1e-3 * fine.speed_mps);
}

}  // namespace hil::model
