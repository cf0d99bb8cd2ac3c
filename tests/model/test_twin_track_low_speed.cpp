// Low speed at the 1 ms loop step: start from standstill, brake to standstill, stand
// still (no creep above 1 mm/s, no wheel-speed chatter, no reversal), brake holding
// against drive torque, coasting to a stop on rolling resistance alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "test_support.hpp"

namespace hil::model {
namespace {

constexpr double kDt = 1e-3;

TEST(TwinTrackLowSpeed, StartBrakeToStandstillAndStandStill) {
  auto model = test::make_original_model();
  const VehicleOutputs& o = model->outputs();
  VehicleInputs drive;
  drive.drive_torque_Nm = {300, 300, 300, 300};
  // Launch: the wheel speed rises without oscillating (at most the one overshoot of the
  // tire-wheel mode in the first few milliseconds).
  int direction_changes = 0;
  double previous = 0.0, previous_change = 0.0;
  for (int k = 0; k < 3000; ++k) {
    ASSERT_EQ(model->step(drive, kDt), StepStatus::kOk);
    const double change = o.wheel[kRearLeft].omega_radps - previous;
    if (change * previous_change < 0.0) ++direction_changes;
    if (change != 0.0) previous_change = change;
    previous = o.wheel[kRearLeft].omega_radps;
  }
  EXPECT_LE(direction_changes, 2);
  EXPECT_GT(o.speed_over_ground_mps, 5.0);

  VehicleInputs brake;
  brake.brake_torque_Nm = {1500, 1500, 1500, 1500};
  int stopped_at = -1;
  int restarts = 0;
  for (int k = 0; k < 5000; ++k) {
    ASSERT_EQ(model->step(brake, kDt), StepStatus::kOk);
    for (const auto& w : o.wheel) ASSERT_GE(w.omega_radps, 0.0) << "wheel reversed at " << k;
    const bool all_stopped = std::all_of(
        o.wheel.begin(), o.wheel.end(), [](const WheelOutputs& w) { return w.omega_radps == 0.0; });
    if (all_stopped && stopped_at < 0) stopped_at = k;
    if (!all_stopped && stopped_at >= 0) ++restarts;
    if (k >= 3000) {
      // Standing: no creep.
      EXPECT_LT(o.velocity_body_mps.norm(), 1e-3) << k;
      EXPECT_LT(o.speed_over_ground_mps, 1e-3) << k;
    }
  }
  EXPECT_GE(stopped_at, 0);
  EXPECT_EQ(restarts, 0);  // once stopped, the braked wheels stay exactly at zero
  const Eigen::Vector3d parked = o.position_earth_m;
  ASSERT_TRUE(test::run(*model, brake, 2.0));
  EXPECT_LT((o.position_earth_m - parked).norm(), 1e-3);
}

TEST(TwinTrackLowSpeed, BrakeHoldsAgainstSmallerDriveTorqueThenReleases) {
  auto model = test::make_original_model();
  const VehicleOutputs& o = model->outputs();
  VehicleInputs in;
  in.brake_torque_Nm = {1000, 1000, 1000, 1000};
  in.drive_torque_Nm = {800, 800, 800, 800};
  for (int k = 0; k < 3000; ++k) {
    ASSERT_EQ(model->step(in, kDt), StepStatus::kOk);
    for (const auto& w : o.wheel) {
      ASSERT_EQ(w.omega_radps, 0.0);
      // The brake holds the drive torque (shared with the rolling resistance's stiction,
      // 0.0113 Fz r) minus what the tire carries while the body settles on it.
      if (k > 1000) {
        const double share = 1000.0 / (1000.0 + 0.0113 * w.Fz_N * 0.33);
        ASSERT_NEAR(w.brake_torque_Nm, -share * (w.drive_torque_Nm - 0.33 * w.Fx_N), 1e-6);
        ASSERT_NEAR(w.drive_torque_Nm, 800.0, 1e-9);
      }
    }
    ASSERT_LT(o.speed_over_ground_mps, 1e-3);
  }
  in.drive_torque_Nm = {1200, 1200, 1200, 1200};
  ASSERT_TRUE(test::run(*model, in, 1.0));
  EXPECT_GT(o.velocity_body_mps.x(), 0.3);
  for (const auto& w : o.wheel) {
    EXPECT_GT(w.omega_radps, 0.0);
    EXPECT_DOUBLE_EQ(w.brake_torque_Nm, -1000.0);  // sliding brake opposes rotation
  }
}

TEST(TwinTrackLowSpeed, CoastsToAStopOnRollingResistanceWithoutReversing) {
  auto model = test::make_original_model();
  model->reset({0.3, 0.0});
  const VehicleOutputs& o = model->outputs();
  int stopped_at = -1;
  for (int k = 0; k < 6000; ++k) {
    ASSERT_EQ(model->step(VehicleInputs{}, kDt), StepStatus::kOk);
    // The body may rock back on the tires' compliance by a few mm/s when the wheels
    // stop; it does not roll backwards.
    ASSERT_GT(o.velocity_body_mps.x(), -5e-3) << k;
    for (const auto& w : o.wheel) ASSERT_GE(w.omega_radps, 0.0) << k;
    if (stopped_at < 0 && o.wheel[kFrontLeft].omega_radps == 0.0) stopped_at = k;
    if (stopped_at >= 0 && k > stopped_at + 1000) {
      ASSERT_LT(o.speed_over_ground_mps, 1e-3) << k;
    }
  }
  ASSERT_GT(stopped_at, 0);
  // Deceleration fr g / (1 + 4 J / (m r^2)) = 0.1085 m/s^2: stopped after about 2.8 s.
}

TEST(TwinTrackLowSpeed, ReversesWhenDrivenBackwards) {
  auto model = test::make_original_model();
  VehicleInputs in;
  in.drive_torque_Nm = {-200, -200, -200, -200};
  ASSERT_TRUE(test::run(*model, in, 2.0));
  EXPECT_LT(model->outputs().velocity_body_mps.x(), -1.0);
  in.drive_torque_Nm = {};
  in.brake_torque_Nm = {800, 800, 800, 800};
  ASSERT_TRUE(test::run(*model, in, 3.0));
  EXPECT_LT(model->outputs().speed_over_ground_mps, 1e-3);
  for (const auto& w : model->outputs().wheel) EXPECT_EQ(w.omega_radps, 0.0);
}

TEST(TwinTrackLowSpeed, TurnsAtWalkingPaceWithFullLock) {
  auto model = test::make_original_model();
  VehicleInputs in;
  in.steer_angle_rad = {0.5, 0.5, 0.0, 0.0};
  in.drive_torque_Nm = {0, 0, 150, 150};
  ASSERT_TRUE(test::run(*model, in, 4.0));
  const VehicleOutputs& o = model->outputs();
  EXPECT_GT(o.angular_rate_body_radps.z(), 0.1);  // turning left
  EXPECT_LT(o.speed_over_ground_mps, 5.0);
}

}  // namespace
}  // namespace hil::model
