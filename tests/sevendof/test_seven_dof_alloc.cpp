// No heap allocation and no lock per step: counted over 10 000 steps of the model and of a
// manoeuvre's evaluation.
#include <gtest/gtest.h>

#include <limits>

#include "counting_scope.hpp"
#include "hil/model/manoeuvre.hpp"
#include "seven_dof_test_vehicle.hpp"

namespace hil::model {
namespace {

TEST(SevenDofAllocation, StepAndManoeuvreAllocateNothing) {
  SevenDofModel model(test::plain_vehicle());
  ScenarioSpec spec;
  spec.duration_s = 10.0;
  spec.steering.shape = SteerShape::kSineWithDwell;
  spec.steering.angle_rad = 0.05;
  spec.steering.start_s = 1.0;
  spec.longitudinal.mode = LongitudinalMode::kSpeedHold;
  spec.longitudinal.target_speed_mps = 15.0;
  spec.longitudinal.kp_Nm_per_mps = 500.0;
  spec.longitudinal.ki_Nm_per_m = 100.0;
  spec.tables.brake_torque_Nm[kFrontLeft] = TimeTable({{0.0, 0.0}, {5.0, 0.0}, {6.0, 200.0}});
  Manoeuvre manoeuvre(spec);
  model.reset(InitialCondition{15.0, 0.0});
  hil::test::CountingScope counting;
  for (int k = 0; k < 10000; ++k) {
    const VehicleOutputs& o = model.outputs();
    const VehicleInputs in =
        manoeuvre.inputs(o.time_s, {o.speed_over_ground_mps, o.angular_rate_body_radps.z()});
    ASSERT_EQ(model.step(in, 1e-3), StepStatus::kOk);
  }
  // Include the rejection path and the low-speed sub-stepping.
  VehicleInputs bad;
  bad.steer_angle_rad[0] = std::numeric_limits<double>::quiet_NaN();
  model.step(bad, 1e-3);
  model.reset(InitialCondition{0.0, 0.0});
  for (int k = 0; k < 100; ++k) model.step(VehicleInputs{}, 1e-3);
  EXPECT_EQ(counting.allocations(), 0);
  EXPECT_EQ(counting.mutex_locks(), 0);
}

}  // namespace
}  // namespace hil::model
