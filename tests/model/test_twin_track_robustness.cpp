// Bad input, sub-stepping of long steps, no heap allocation in step().
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>

#include "counting_scope.hpp"
#include "test_support.hpp"

namespace hil::model {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(TwinTrackRobustness, NoHeapAllocationInStep) {
  auto model = test::make_original_model();
  VehicleInputs in;
  hil::test::CountingScope counting;
  for (int k = 0; k < 10000; ++k) {
    const double t = k * 1e-3;
    in.steer_angle_rad = {0.05 * std::sin(t), 0.05 * std::sin(t), 0, 0};
    in.drive_torque_Nm = {400, 400, 600, 600};
    in.brake_torque_Nm = t > 7.0 ? PerWheel{2000, 2000, 2000, 2000} : PerWheel{};
    // Includes the sub-stepped and rejected paths.
    const double dt = k % 1000 == 999 ? 3e-3 : 1e-3;
    model->step(in, dt);
    if (k % 2500 == 0) model->step(VehicleInputs{{kNaN, 0, 0, 0}, {}, {}}, 1e-3);
  }
  EXPECT_EQ(counting.allocations(), 0);
  EXPECT_EQ(counting.mutex_locks(), 0);
  EXPECT_GT(model->outputs().time_s, 9.0);
}

TEST(TwinTrackRobustness, NonFiniteInputIsRejectedCountedAndStateKept) {
  auto model = test::make_original_model();
  model->reset({10.0, 0.0});
  ASSERT_TRUE(test::run(*model, VehicleInputs{}, 0.1));
  const VehicleOutputs before = model->outputs();
  const TwinTrackState state_before = model->state();
  std::uint64_t expected_rejections = 0;
  const auto expect_rejected = [&](const VehicleInputs& in, double dt) {
    EXPECT_EQ(model->step(in, dt), StepStatus::kRejectedInput);
    EXPECT_EQ(model->rejected_steps(), ++expected_rejections);
    EXPECT_EQ(model->outputs().time_s, before.time_s);
    EXPECT_EQ(model->state().velocity_body_mps, state_before.velocity_body_mps);
    EXPECT_EQ(model->state().wheel_omega_radps, state_before.wheel_omega_radps);
  };
  VehicleInputs bad;
  bad.steer_angle_rad[1] = kNaN;
  expect_rejected(bad, 1e-3);
  bad = {};
  bad.drive_torque_Nm[2] = kInf;
  expect_rejected(bad, 1e-3);
  bad = {};
  bad.brake_torque_Nm[3] = -kInf;
  expect_rejected(bad, 1e-3);
  bad = {};
  bad.brake_torque_Nm[0] = -5.0;  // a brake cannot pull
  expect_rejected(bad, 1e-3);
  expect_rejected(VehicleInputs{}, kNaN);
  expect_rejected(VehicleInputs{}, 0.0);
  expect_rejected(VehicleInputs{}, -1e-3);
  expect_rejected(VehicleInputs{}, 2.0);  // longer than max_step_s: a stalled loop
  model->set_road_friction(kNaN);
  EXPECT_EQ(model->rejected_steps(), ++expected_rejections);
  // And it carries on normally.
  EXPECT_EQ(model->step(VehicleInputs{}, 1e-3), StepStatus::kOk);
  EXPECT_GT(model->outputs().time_s, before.time_s);
}

TEST(TwinTrackRobustness, StateThatWouldOverflowIsRejectedAndKept) {
  auto model = test::make_original_model();
  TwinTrackState s = model->state();
  s.wheel_omega_radps[0] = 1e300;  // its slip velocity overflows the tire state
  s.tire_deflection_x_m[0] = 1e300;
  model->set_state(s);
  EXPECT_EQ(model->step(VehicleInputs{}, 1e-3), StepStatus::kRejectedState);
  EXPECT_EQ(model->rejected_steps(), 1u);
  EXPECT_EQ(model->state().wheel_omega_radps[0], 1e300);
}

TEST(TwinTrackRobustness, LongStepEqualsItsSubSteps) {
  // After a deadline miss the loop calls step(3 * period): the model sub-steps to its
  // 1 ms bound, which is what three 1 ms steps do. The torque-rate limiter acts once per
  // call (per loop period), so the comparison starts once the 500 N m are reached
  // (8.3 ms at 60 000 N m/s) and the power limit (150 kW) is far.
  auto once = test::make_original_model();
  auto thrice = test::make_original_model();
  once->reset({15.0, 0.0});
  thrice->reset({15.0, 0.0});
  VehicleInputs in;
  in.steer_angle_rad = {0.03, 0.03, 0, 0};
  in.drive_torque_Nm = {500, 500, 500, 500};
  for (int k = 0; k < 10; ++k) {
    ASSERT_EQ(once->step(in, 1e-3), StepStatus::kOk);
    ASSERT_EQ(thrice->step(in, 1e-3), StepStatus::kOk);
  }
  for (int k = 0; k < 200; ++k) {
    ASSERT_EQ(once->step(in, 3e-3), StepStatus::kOk);
    for (int j = 0; j < 3; ++j) ASSERT_EQ(thrice->step(in, 1e-3), StepStatus::kOk);
  }
  const VehicleOutputs& a = once->outputs();
  const VehicleOutputs& b = thrice->outputs();
  EXPECT_NEAR(a.time_s, b.time_s, 1e-12);
  EXPECT_NEAR((a.position_earth_m - b.position_earth_m).norm(), 0.0, 1e-9);
  EXPECT_NEAR((a.velocity_body_mps - b.velocity_body_mps).norm(), 0.0, 1e-9);
  EXPECT_NEAR(a.wheel[kFrontLeft].omega_radps, b.wheel[kFrontLeft].omega_radps, 1e-9);
}

TEST(TwinTrackRobustness, RoadFrictionScalesTheSlidingDeceleration) {
  auto model = test::make_original_model();
  model->set_road_friction(0.3);
  model->reset({15.0, 0.0});
  VehicleInputs in;
  in.brake_torque_Nm = {3000, 3000, 3000, 3000};
  ASSERT_TRUE(test::run(*model, in, 0.5));
  const double v0 = model->outputs().speed_over_ground_mps;
  ASSERT_TRUE(test::run(*model, in, 0.5));
  const double decel = (v0 - model->outputs().speed_over_ground_mps) / 0.5;
  // 0.3 * 1.52916 g plus a little aero drag (< 0.03 m/s^2 here).
  EXPECT_NEAR(decel, 0.3 * 1.52916 * test::kGravity, 0.05);
}

}  // namespace
}  // namespace hil::model
