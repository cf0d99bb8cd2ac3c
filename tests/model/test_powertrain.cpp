// Powertrain chain of Figure 4: power limit -> rate limiter -> saturation.
#include <gtest/gtest.h>

#include "hil/model/powertrain.hpp"

namespace hil::model {
namespace {

PowertrainParams awd() {
  PowertrainParams p;
  p.driven = {true, true, true, true};
  p.max_torque_Nm = {1200, 1200, 2000, 2000};
  p.torque_rate_limit_Nmps = 60000;
  p.power_limit_W = {150e3, 150e3, 200e3, 200e3};
  return p;
}

// Runs long enough for the rate limiter to settle.
PerWheel settle(Powertrain& pt, const PerWheel& cmd, const PerWheel& omega) {
  for (int k = 0; k < 1000; ++k) pt.update(cmd, omega, 1e-3);
  return pt.applied_Nm();
}

TEST(Powertrain, PerWheelPowerLimit) {
  Powertrain pt(awd());
  // omega 250 rad/s: front 150 kW / 250 = 600 N m, rear 200 kW / 250 = 800 N m.
  const PerWheel t = settle(pt, {1000, -1000, 1500, 1500}, {250, 250, 250, -250});
  EXPECT_DOUBLE_EQ(t[0], 600.0);
  EXPECT_DOUBLE_EQ(t[1], -600.0);  // regenerative torque is limited alike
  EXPECT_DOUBLE_EQ(t[2], 800.0);
  EXPECT_DOUBLE_EQ(t[3], 800.0);
}

TEST(Powertrain, SaturationAndStandstill) {
  Powertrain pt(awd());
  // At omega = 0 no power flows; only the torque saturation limits.
  const PerWheel t = settle(pt, {5000, 5000, -5000, 100}, {0, 0, 0, 0});
  EXPECT_DOUBLE_EQ(t[0], 1200.0);
  EXPECT_DOUBLE_EQ(t[2], -2000.0);
  EXPECT_DOUBLE_EQ(t[3], 100.0);
}

TEST(Powertrain, RateLimiter) {
  Powertrain pt(awd());
  // 60000 N m/s over 1 ms = 60 N m per step.
  pt.update({1000, 30, 0, 0}, {0, 0, 0, 0}, 1e-3);
  EXPECT_DOUBLE_EQ(pt.applied_Nm()[0], 60.0);
  EXPECT_DOUBLE_EQ(pt.applied_Nm()[1], 30.0);
  pt.update({1000, 30, 0, 0}, {0, 0, 0, 0}, 1e-3);
  EXPECT_DOUBLE_EQ(pt.applied_Nm()[0], 120.0);
  pt.update({0, 30, 0, 0}, {0, 0, 0, 0}, 0.5e-3);
  EXPECT_DOUBLE_EQ(pt.applied_Nm()[0], 90.0);
}

TEST(Powertrain, OnlyDrivenWheelsGetTorque) {
  PowertrainParams p = awd();
  p.driven = {false, true, true, false};
  Powertrain pt(p);
  const PerWheel t = settle(pt, {500, 500, 500, 500}, {10, 10, 10, 10});
  EXPECT_EQ(t[0], 0.0);
  EXPECT_DOUBLE_EQ(t[1], 500.0);
  EXPECT_DOUBLE_EQ(t[2], 500.0);
  EXPECT_EQ(t[3], 0.0);
}

TEST(Powertrain, PerAxlePowerLimitIsShared) {
  PowertrainParams p = awd();
  p.power_limit_mode = PowerLimitMode::kPerAxle;
  p.power_limit_W = {100e3, 100e3, 150e3, 150e3};  // front axle 200 kW, rear 300 kW
  Powertrain pt(p);
  // Front: 1000 + 600 N m at 200 rad/s = 320 kW > 200 kW -> scale 0.625: 625, 375.
  // Rear: 1000 + 500 at 200 rad/s = 300 kW = limit -> unchanged.
  const PerWheel t = settle(pt, {1000, 600, 1000, 500}, {200, 200, 200, 200});
  EXPECT_DOUBLE_EQ(t[0], 625.0);
  EXPECT_DOUBLE_EQ(t[1], 375.0);
  EXPECT_DOUBLE_EQ(t[2], 1000.0);
  EXPECT_DOUBLE_EQ(t[3], 500.0);
}

}  // namespace
}  // namespace hil::model
