// Twin-track model on the PAC2002 tire (config/tires/ctu_rimac_275_35R20.tir, a LEFT tire
// with conicity and ply-steer terms): with the tire mirrored on the right wheels the car
// is symmetric, so it runs straight with the wheel straight, launches without yawing and
// corners equally hard both ways. The references are those of a symmetric car (zero
// drift, zero yaw, equal peaks), not values of the model.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <numbers>
#include <vector>

#include "hil/model/mirrored_tire.hpp"
#include "hil/model/tire_factory.hpp"
#include "test_support.hpp"

namespace hil::model {
namespace {

constexpr double kDt = 1e-3;

std::shared_ptr<const TireModel> rimac_tire() {
  std::vector<std::string> notes;
  return load_tir_file(std::filesystem::path(HIL_TEST_SOURCE_DIR) /
                           "config/tires/ctu_rimac_275_35R20.tir",
                       &notes);
}

std::unique_ptr<TwinTrackModel> pac2002_model() {
  const std::shared_ptr<const TireModel> tire = rimac_tire();
  return std::make_unique<TwinTrackModel>(test::original_params(), tire, tire);
}

TEST(MirroredTire, IsTheMirrorImageOfTheMeasuredTire) {
  const std::shared_ptr<const TireModel> left = rimac_tire();
  ASSERT_EQ(left->mounted_side(), TireSide::kLeft);
  const std::shared_ptr<const TireModel> right = mount_on_side(left, TireSide::kRight);
  EXPECT_EQ(right->mounted_side(), TireSide::kRight);
  EXPECT_EQ(mount_on_side(left, TireSide::kLeft), left);
  for (double alpha : {-0.1, -0.02, 0.0, 0.03, 0.2}) {
    TireInput in;
    in.Fz_N = 4500.0;
    in.kappa = 0.04;
    in.alpha_rad = alpha;
    in.gamma_rad = 0.01;
    in.Vx_mps = 20.0;
    TireInput mirrored = in;
    mirrored.alpha_rad = -alpha;
    mirrored.gamma_rad = -in.gamma_rad;
    const TireForces r = right->evaluate(in);
    const TireForces l = left->evaluate(mirrored);
    EXPECT_EQ(r.Fx_N, l.Fx_N);
    EXPECT_EQ(r.Fy_N, -l.Fy_N);
    EXPECT_EQ(r.Mz_Nm, -l.Mz_Nm);
    EXPECT_EQ(r.Mx_Nm, -l.Mx_Nm);
    EXPECT_EQ(r.My_Nm, l.My_Nm);
  }
  // The file's own asymmetry, which the mirror cancels across the axle: a side force at
  // zero slip.
  TireInput straight;
  straight.Fz_N = 4500.0;
  straight.Vx_mps = 20.0;
  EXPECT_GT(std::abs(left->evaluate(straight).Fy_N), 10.0);
  EXPECT_EQ(right->evaluate(straight).Fy_N, -left->evaluate(straight).Fy_N);
}

TEST(TwinTrackSymmetry, RunsStraightWithTheWheelStraight) {
  auto model = pac2002_model();
  model->reset(InitialCondition{.speed_mps = 20.0});
  ASSERT_TRUE(test::run(*model, VehicleInputs{}, 30.0, kDt));
  const VehicleOutputs& o = model->outputs();
  std::printf("zero steer from 20 m/s, 30 s: %.1f m travelled, lateral drift %.3g m\n",
              o.position_earth_m.x(), o.position_earth_m.y());
  EXPECT_GT(o.position_earth_m.x(), 300.0);
  EXPECT_LT(std::abs(o.position_earth_m.y()), 0.01);
}

TEST(TwinTrackSymmetry, StraightFullTorqueLaunchDoesNotYaw) {
  auto model = pac2002_model();
  VehicleInputs launch;
  launch.drive_torque_Nm = {1200.0, 1200.0, 2000.0, 2000.0};  // the powertrain's maxima
  double worst_yaw = 0.0;
  for (int k = 0; k < 6000; ++k) {
    ASSERT_EQ(model->step(launch, kDt), StepStatus::kOk);
    worst_yaw = std::max(worst_yaw, std::abs(model->outputs().euler_rad.z()));
  }
  const double worst_yaw_deg = worst_yaw * 180.0 / std::numbers::pi;
  std::printf("full-torque launch, 6 s: %.1f m/s, max |yaw| %.3g deg\n",
              model->outputs().velocity_body_mps.x(), worst_yaw_deg);
  EXPECT_GT(model->outputs().velocity_body_mps.x(), 20.0);
  EXPECT_LT(worst_yaw_deg, 0.5);
}

// Steer ramp at 25 m/s (speed held by the drive torque) to 0.1 rad over 5 s: the largest
// lateral acceleration turning left equals the one turning right.
double peak_lateral_acceleration(double steer_sign) {
  auto model = pac2002_model();
  model->reset(InitialCondition{.speed_mps = 25.0});
  const VehicleOutputs& o = model->outputs();
  double peak = 0.0;
  for (int k = 0; k < 5000; ++k) {
    VehicleInputs in;
    const double steer = steer_sign * 0.1 * (k + 1) / 5000.0;
    in.steer_angle_rad = {steer, steer, 0.0, 0.0};
    const double torque = std::clamp(400.0 * (25.0 - o.velocity_body_mps.x()), 0.0, 1000.0);
    in.drive_torque_Nm = {0.0, 0.0, torque, torque};
    if (model->step(in, kDt) != StepStatus::kOk) return 0.0;
    peak = std::max(peak, std::abs(o.imu_specific_force_mps2.y()));
  }
  return peak;
}

TEST(TwinTrackSymmetry, PeakLateralAccelerationEqualLeftAndRight) {
  const double left = peak_lateral_acceleration(1.0);
  const double right = peak_lateral_acceleration(-1.0);
  std::printf("peak lateral acceleration: left %.4f g, right %.4f g\n", left / test::kGravity,
              right / test::kGravity);
  EXPECT_GT(left, 0.7 * test::kGravity);  // the ramp reaches the limit
  EXPECT_NEAR(left, right, 1e-3 * left);
}

}  // namespace
}  // namespace hil::model
