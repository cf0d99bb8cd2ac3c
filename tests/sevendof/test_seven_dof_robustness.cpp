// Bad input is rejected and counted, the last valid state kept; step(dt) of several periods.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "seven_dof_test_vehicle.hpp"

namespace hil::model {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(SevenDofRobustness, NonFiniteInputIsRejectedCountedAndStateKept) {
  SevenDofModel model(test::plain_vehicle());
  model.reset(InitialCondition{20.0, 0.0});
  ASSERT_EQ(model.step(test::steer_front(0.02), 1e-3), StepStatus::kOk);
  const SevenDofState before = model.state();
  const double time_before = model.outputs().time_s;

  VehicleInputs bad = test::steer_front(0.02);
  bad.steer_angle_rad[kFrontRight] = kNaN;
  EXPECT_EQ(model.step(bad, 1e-3), StepStatus::kRejectedInput);
  bad = VehicleInputs{};
  bad.drive_torque_Nm[kRearLeft] = kInf;
  EXPECT_EQ(model.step(bad, 1e-3), StepStatus::kRejectedInput);
  bad = VehicleInputs{};
  bad.brake_torque_Nm[kFrontLeft] = -kInf;
  EXPECT_EQ(model.step(bad, 1e-3), StepStatus::kRejectedInput);
  bad = VehicleInputs{};
  bad.brake_torque_Nm[kFrontLeft] = -5.0;  // a brake torque is a magnitude
  EXPECT_EQ(model.step(bad, 1e-3), StepStatus::kRejectedInput);
  EXPECT_EQ(model.step(VehicleInputs{}, kNaN), StepStatus::kRejectedInput);
  EXPECT_EQ(model.step(VehicleInputs{}, 0.0), StepStatus::kRejectedInput);
  EXPECT_EQ(model.step(VehicleInputs{}, -1e-3), StepStatus::kRejectedInput);
  EXPECT_EQ(model.rejected_steps(), 7u);

  const SevenDofState after = model.state();
  EXPECT_EQ(after.Vx_mps, before.Vx_mps);
  EXPECT_EQ(after.Vy_mps, before.Vy_mps);
  EXPECT_EQ(after.yaw_rate_radps, before.yaw_rate_radps);
  EXPECT_EQ(after.omega_radps, before.omega_radps);
  EXPECT_EQ(model.outputs().time_s, time_before);
  EXPECT_TRUE(model.outputs().imu_specific_force_mps2.allFinite());

  EXPECT_EQ(model.step(test::steer_front(0.02), 1e-3), StepStatus::kOk);
  EXPECT_EQ(model.rejected_steps(), 7u);
}

TEST(SevenDofRobustness, InvalidRoadFrictionIsIgnoredAndCounted) {
  SevenDofModel model(test::plain_vehicle());
  model.set_road_friction(kNaN);
  model.set_road_friction(-1.0);
  EXPECT_EQ(model.rejected_steps(), 2u);
  model.reset(InitialCondition{10.0, 0.0});
  VehicleInputs in;
  in.brake_torque_Nm = {3000.0, 3000.0, 3000.0, 3000.0};  // locks the wheels
  for (int k = 0; k < 100; ++k) ASSERT_EQ(model.step(in, 1e-3), StepStatus::kOk);
  // Friction unchanged (1): a locked wheel's force is the sliding value D sin(C pi/2 ...) at
  // kappa = -1, far above what a low-mu road would give.
  EXPECT_LT(model.outputs().imu_specific_force_mps2.x(), -8.0);
}

TEST(SevenDofRobustness, LowRoadFrictionScalesTheForces) {
  SevenDofModel model(test::plain_vehicle());
  model.set_road_friction(0.3);
  model.reset(InitialCondition{10.0, 0.0});
  VehicleInputs in;
  in.brake_torque_Nm = {3000.0, 3000.0, 3000.0, 3000.0};
  for (int k = 0; k < 100; ++k) ASSERT_EQ(model.step(in, 1e-3), StepStatus::kOk);
  // Locked wheels at kappa = -1: Fx = 0.3 * D sin(C atan(B(1-E) + E atan B)) per unit load.
  const double B = 7.0, C = 1.6, E = -0.5;
  const double mu = 0.3 * 8600.0 / 4000.0 * std::sin(C * std::atan(B - E * (B - std::atan(B))));
  EXPECT_NEAR(model.outputs().imu_specific_force_mps2.x(), -mu * 9.81, 0.01 * mu * 9.81);
}

// After a deadline miss the loop calls step() with several periods: same result as single
// periods (the model sub-steps at no more than max_substep_s).
TEST(SevenDofRobustness, StepOfSeveralPeriodsEqualsSinglePeriods) {
  SevenDofModel a(test::plain_vehicle());
  SevenDofModel b(test::plain_vehicle());
  a.reset(InitialCondition{20.0, 0.0});
  b.reset(InitialCondition{20.0, 0.0});
  const VehicleInputs in = test::steer_front(0.03);
  for (int k = 0; k < 5; ++k) ASSERT_EQ(a.step(in, 1e-3), StepStatus::kOk);
  ASSERT_EQ(b.step(in, 5e-3), StepStatus::kOk);
  EXPECT_NEAR(a.state().yaw_rate_radps, b.state().yaw_rate_radps, 1e-12);
  EXPECT_NEAR(a.state().Vy_mps, b.state().Vy_mps, 1e-12);
  EXPECT_NEAR(a.outputs().time_s, b.outputs().time_s, 1e-15);
  EXPECT_GE(b.last_substep_count(), 5);
}

TEST(SevenDofRobustness, OverlongStepIsRejected) {
  SevenDofModel model(test::plain_vehicle());
  EXPECT_EQ(model.step(VehicleInputs{}, 0.5), StepStatus::kRejectedInput);
  EXPECT_EQ(model.rejected_steps(), 1u);
}

TEST(SevenDofRobustness, ExtremeInputsStayFinite) {
  SevenDofModel model(test::plain_vehicle());
  model.reset(InitialCondition{60.0, 0.0});
  VehicleInputs in = test::steer_front(0.6);
  in.drive_torque_Nm = {1e5, -1e5, 1e5, 1e5};
  for (int k = 0; k < 3000; ++k) {
    const StepStatus st = model.step(in, 1e-3);
    ASSERT_NE(st, StepStatus::kRejectedInput);
  }
  EXPECT_TRUE(model.outputs().velocity_body_mps.allFinite());
}

TEST(SevenDofRobustness, NonFiniteInitialConditionStartsAtRestAndIsCounted) {
  SevenDofModel model(test::plain_vehicle());
  model.reset(InitialCondition{kNaN, 0.0});
  EXPECT_EQ(model.rejected_steps(), 1u);
  EXPECT_EQ(model.state().Vx_mps, 0.0);
  EXPECT_EQ(model.step(VehicleInputs{}, 1e-3), StepStatus::kOk);
}

TEST(SevenDofRobustness, ConstructorRejectsUnusableParameters) {
  SevenDofParams p = test::plain_vehicle();
  p.mass_kg = 0.0;
  EXPECT_THROW(SevenDofModel{p}, std::invalid_argument);
  p = test::plain_vehicle();
  p.low_speed_mps = kNaN;
  EXPECT_THROW(SevenDofModel{p}, std::invalid_argument);
}

}  // namespace
}  // namespace hil::model
