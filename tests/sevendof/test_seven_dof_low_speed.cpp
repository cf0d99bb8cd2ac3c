// Low speed at a 1 ms step: start from standstill, brake to standstill, stand still; no creep
// above 1 mm/s, no wheel-speed chatter.
#include <gtest/gtest.h>

#include <cmath>

#include "seven_dof_test_vehicle.hpp"

namespace hil::model {
namespace {

constexpr double kDt = 1e-3;
constexpr double kG = 9.81;

// Number of reversals of the direction of change of a signal (chatter shows as many).
struct ReversalCounter {
  double last = 0.0;
  double last_change = 0.0;
  int reversals = 0;
  bool first = true;
  void add(double v) {
    if (!first) {
      const double change = v - last;
      if (std::abs(change) > 1e-9) {
        if (change * last_change < 0) ++reversals;
        last_change = change;
      }
    }
    first = false;
    last = v;
  }
};

TEST(SevenDofLowSpeed, LaunchFromStandstillAcceleratesSmoothly) {
  SevenDofModel model(test::plain_vehicle());
  VehicleInputs in;
  in.drive_torque_Nm[kRearLeft] = in.drive_torque_Nm[kRearRight] = 500.0;
  ReversalCounter wheel_rl, wheel_fl, speed;
  for (int k = 0; k < 2000; ++k) {
    ASSERT_EQ(model.step(in, kDt), StepStatus::kOk);
    wheel_rl.add(model.outputs().wheel[kRearLeft].omega_radps);
    wheel_fl.add(model.outputs().wheel[kFrontLeft].omega_radps);
    speed.add(model.state().Vx_mps);
  }
  EXPECT_EQ(wheel_rl.reversals, 0);
  EXPECT_EQ(wheel_fl.reversals, 0);
  EXPECT_EQ(speed.reversals, 0);
  // Physics: (m + 4 J / R^2) a = 2 tau / R at small slip.
  const double a = 2 * 500.0 / 0.33 / (1300.0 + 4 * 1.0 / (0.33 * 0.33));
  EXPECT_NEAR(model.state().Vx_mps, a * 2.0, 0.01 * a * 2.0);
}

TEST(SevenDofLowSpeed, BrakesToStandstillAndStandsStill) {
  SevenDofParams p = test::plain_vehicle();
  p.rolling_resistance = 0.0113;
  SevenDofModel model(p);
  model.reset(InitialCondition{10.0, 0.0});
  VehicleInputs in;
  in.brake_torque_Nm = {700.0, 700.0, 400.0, 400.0};
  // Physics: (m + 4 J/R^2) a = (sum Tb + f m g R) / R while the wheels roll.
  const double a = (2200.0 / 0.33 + 0.0113 * 1300.0 * kG) / (1300.0 + 4 * 1.0 / (0.33 * 0.33));
  double stop_time = -1.0;
  for (int k = 0; k < 6000; ++k) {
    ASSERT_EQ(model.step(in, kDt), StepStatus::kOk);
    const double t = (k + 1) * kDt;
    if (stop_time < 0 && model.state().Vx_mps < 1e-3) stop_time = t;
    if (stop_time > 0 && t > stop_time + 0.05) {
      // Stood still: no creep, no reversing, wheels held at exactly zero.
      ASSERT_LT(std::abs(model.state().Vx_mps), 1e-3) << t;
      ASSERT_LT(std::abs(model.state().Vy_mps), 1e-6) << t;
      for (const WheelOutputs& w : model.outputs().wheel) ASSERT_EQ(w.omega_radps, 0.0) << t;
    }
  }
  EXPECT_NEAR(stop_time, 10.0 / a, 0.02 * 10.0 / a);
  EXPECT_LT(std::abs(model.state().Vx_mps), 1e-6);
  EXPECT_LT(std::abs(model.state().x_m - 0.5 * 10.0 * 10.0 / a), 0.3);
  // Released brake after the stop: nothing moves (no stored energy).
  for (int k = 0; k < 2000; ++k) ASSERT_EQ(model.step(VehicleInputs{}, kDt), StepStatus::kOk);
  EXPECT_LT(std::abs(model.state().Vx_mps), 1e-3);
}

TEST(SevenDofLowSpeed, BrakeHoldsAgainstSmallerDriveTorque) {
  SevenDofModel model(test::plain_vehicle());
  VehicleInputs in;
  in.drive_torque_Nm[kRearLeft] = in.drive_torque_Nm[kRearRight] = 300.0;
  in.brake_torque_Nm = {400.0, 400.0, 400.0, 400.0};
  for (int k = 0; k < 3000; ++k) ASSERT_EQ(model.step(in, kDt), StepStatus::kOk);
  EXPECT_EQ(model.state().Vx_mps, 0.0);
  for (const WheelOutputs& w : model.outputs().wheel) {
    EXPECT_EQ(w.omega_radps, 0.0);
  }
  // The brake reports the torque it holds (opposing the drive), not its full capacity.
  EXPECT_NEAR(model.outputs().wheel[kRearLeft].brake_torque_Nm, -300.0, 1e-9);
  // More drive than brake: the wheel breaks away and the car moves forward.
  in.drive_torque_Nm[kRearLeft] = in.drive_torque_Nm[kRearRight] = 900.0;
  for (int k = 0; k < 1000; ++k) ASSERT_EQ(model.step(in, kDt), StepStatus::kOk);
  EXPECT_GT(model.state().Vx_mps, 0.1);
}

TEST(SevenDofLowSpeed, StandstillWithoutInputsStaysExactlyAtRest) {
  SevenDofParams p = test::plain_vehicle();
  p.rolling_resistance = 0.0113;
  SevenDofModel model(p);
  for (int k = 0; k < 5000; ++k) ASSERT_EQ(model.step(VehicleInputs{}, kDt), StepStatus::kOk);
  EXPECT_EQ(model.state().Vx_mps, 0.0);
  EXPECT_EQ(model.state().x_m, 0.0);
}

TEST(SevenDofLowSpeed, RollsToAStopUnderRollingResistanceAlone) {
  SevenDofParams p = test::plain_vehicle();
  p.rolling_resistance = 0.0113;
  SevenDofModel model(p);
  model.reset(InitialCondition{0.5, 0.0});
  ReversalCounter speed;
  for (int k = 0; k < 8000; ++k) {
    ASSERT_EQ(model.step(VehicleInputs{}, kDt), StepStatus::kOk);
    speed.add(model.state().Vx_mps);
  }
  EXPECT_LT(std::abs(model.state().Vx_mps), 1e-3);
  EXPECT_EQ(speed.reversals, 0);
}

TEST(SevenDofLowSpeed, ReversesUnderNegativeTorqueAndBrakesToStop) {
  SevenDofModel model(test::plain_vehicle());
  VehicleInputs in;
  in.drive_torque_Nm[kRearLeft] = in.drive_torque_Nm[kRearRight] = -300.0;
  for (int k = 0; k < 2000; ++k) ASSERT_EQ(model.step(in, kDt), StepStatus::kOk);
  EXPECT_LT(model.state().Vx_mps, -1.0);
  in = VehicleInputs{};
  in.brake_torque_Nm = {500.0, 500.0, 500.0, 500.0};
  for (int k = 0; k < 3000; ++k) ASSERT_EQ(model.step(in, kDt), StepStatus::kOk);
  EXPECT_LT(std::abs(model.state().Vx_mps), 1e-3);
}

}  // namespace
}  // namespace hil::model
