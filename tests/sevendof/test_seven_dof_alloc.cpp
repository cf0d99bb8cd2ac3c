// No heap allocation per step: operator new counted over 10 000 steps of the model and of a
// manoeuvre's evaluation.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "hil/model/manoeuvre.hpp"
#include "seven_dof_test_vehicle.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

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
  const long before = g_allocations.load();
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
  EXPECT_EQ(g_allocations.load() - before, 0);
}

}  // namespace
}  // namespace hil::model
