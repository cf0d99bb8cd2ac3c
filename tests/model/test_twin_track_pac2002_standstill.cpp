// Twin-track model on the PAC2002 tire (config/tires/ctu_rimac_275_35R20.tir): a car
// that stops while it still slides sideways stands still. The slips come from the
// relaxation states, which are defined at standstill, so the tire's steady-state fade
// of Fy below VXLOW must not remove the side grip (docs/model.md, low-speed method).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <vector>

#include "hil/model/tire_factory.hpp"
#include "test_support.hpp"

namespace hil::model {
namespace {

constexpr double kDt = 1e-3;
constexpr double kCreepLimit_mps = 1e-3;  // the standstill limit

std::filesystem::path tir_file() {
  const char* dir = std::getenv("HIL_SOURCE_DIR");
  return std::filesystem::path(dir ? dir : HIL_TEST_SOURCE_DIR) /
         "config/tires/ctu_rimac_275_35R20.tir";
}

std::unique_ptr<TwinTrackModel> pac2002_model() {
  std::vector<std::string> notes;
  std::shared_ptr<const TireModel> tire = load_tir_file(tir_file(), &notes);
  return std::make_unique<TwinTrackModel>(test::original_params(), tire, tire);
}

bool all_wheels_stopped(const VehicleOutputs& o) {
  return std::all_of(o.wheel.begin(), o.wheel.end(),
                     [](const WheelOutputs& w) { return w.omega_radps == 0.0; });
}

// Slides sideways at 2 m/s (well above VXLOW = 1 m/s) with locked wheels; the slide
// ends after about |v| / (mu g) = 0.4 s. From 2 s on, every body velocity component
// stays below 1 mm/s for 3 s.
TEST(TwinTrackPac2002Standstill, StopsWhileSlidingSidewaysAndStandsStill) {
  auto model = pac2002_model();
  const VehicleOutputs& o = model->outputs();
  TwinTrackState sliding = model->state();  // static equilibrium on the springs
  sliding.velocity_body_mps.x() = 3.0;
  sliding.velocity_body_mps.y() = 2.0;
  model->set_state(sliding);
  VehicleInputs brake;
  brake.brake_torque_Nm = {2000, 2000, 2000, 2000};

  ASSERT_TRUE(test::run(*model, brake, 2.0));
  ASSERT_TRUE(all_wheels_stopped(o));

  double worst_vx = 0.0, worst_vy = 0.0;
  const Eigen::Vector3d parked = o.position_earth_m;
  for (int k = 0; k < 3000; ++k) {
    ASSERT_EQ(model->step(brake, kDt), StepStatus::kOk);
    worst_vx = std::max(worst_vx, std::fabs(o.velocity_body_mps.x()));
    worst_vy = std::max(worst_vy, std::fabs(o.velocity_body_mps.y()));
  }
  EXPECT_LT(worst_vx, kCreepLimit_mps);
  EXPECT_LT(worst_vy, kCreepLimit_mps);
  // 1 mm/s over 3 s would be 3 mm of creep.
  EXPECT_LT((o.position_earth_m - parked).norm(), 3e-3);
  std::printf(
      "standing after a sideways slide: max |vx| %.3g m/s, max |vy| %.3g m/s, moved %.3g m\n",
      worst_vx, worst_vy, (o.position_earth_m - parked).norm());
}

// Braking hard in a turn at 10 m/s: the wheels lock while the car yaws and slides, and
// it stops after about 1 s. From 3 s on it stands still (the case of a car
// that stops while drifting).
TEST(TwinTrackPac2002Standstill, BrakesToAStopInATurnAndStandsStill) {
  auto model = pac2002_model();
  const VehicleOutputs& o = model->outputs();
  model->reset(InitialCondition{.speed_mps = 10.0});
  VehicleInputs turn;
  turn.steer_angle_rad = {0.1, 0.1, 0.0, 0.0};
  ASSERT_TRUE(test::run(*model, turn, 1.0));
  ASSERT_GT(std::fabs(o.velocity_body_mps.y()), 0.05);  // it really is sliding sideways
  VehicleInputs brake = turn;
  brake.brake_torque_Nm = {2000, 2000, 2000, 2000};
  ASSERT_TRUE(test::run(*model, brake, 3.0));
  ASSERT_TRUE(all_wheels_stopped(o));
  double worst_vx = 0.0, worst_vy = 0.0, worst_yaw_rate = 0.0;
  for (int k = 0; k < 3000; ++k) {
    ASSERT_EQ(model->step(brake, kDt), StepStatus::kOk);
    worst_vx = std::max(worst_vx, std::fabs(o.velocity_body_mps.x()));
    worst_vy = std::max(worst_vy, std::fabs(o.velocity_body_mps.y()));
    worst_yaw_rate = std::max(worst_yaw_rate, std::fabs(o.angular_rate_body_radps.z()));
  }
  EXPECT_LT(worst_vx, kCreepLimit_mps);
  EXPECT_LT(worst_vy, kCreepLimit_mps);
  // 1 mm/s at a wheel 1.6 m from the CG.
  EXPECT_LT(worst_yaw_rate, kCreepLimit_mps / 1.6);
  std::printf(
      "standing after braking in a turn: max |vx| %.3g m/s, max |vy| %.3g m/s, "
      "max |r| %.3g rad/s\n",
      worst_vx, worst_vy, worst_yaw_rate);
}

}  // namespace
}  // namespace hil::model
