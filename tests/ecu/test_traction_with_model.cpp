// The traction controller against the simulator's own plant: the default vehicle
// (twin-track model, config/vehicles/ctu_twintrack.yaml) on a 0.3 road, with the
// bus cycles between them as over CAN: wheel speeds sampled every 10 ms and seen by
// the ECU `seen_at` ms later, torque frames every 10 ms at 5 ms in the cycle. The
// quarter car in test_controllers.cpp hid a limit cycle that this plant shows at the
// late phases with three times the gains (1.27 against 2.63 m/s^2). References: the same launch without control (the wheels spin), and
// the tire's own curve, whose Fx at slip 0.1 is 0.85 of its peak and at full spin
// 0.72 (B 7, C 1.6, E -0.5 worked by hand), so control must accelerate harder.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "hil/model/vehicle_factory.hpp"
#include "traction_controller.hpp"

namespace hil::ecu {
namespace {

std::filesystem::path default_vehicle() {
  const char* dir = std::getenv("HIL_SOURCE_DIR");
  return std::filesystem::path(dir != nullptr ? dir : ".") / "config/vehicles/ctu_twintrack.yaml";
}

struct LaunchResult {
  double median_slip = 0.0;   // rear left, from 1 s on
  double max_slip = 0.0;      // from 1 s on
  double acceleration = 0.0;  // m/s^2 from 1 s to the end
};

LaunchResult launch(bool with_tc, int seen_at) {
  auto model = model::load_vehicle_model(default_vehicle());
  model->reset({0.0, 0.0});
  model->set_road_friction(0.3);
  TractionController tc({.layout = DriveLayout::kRear, .slip_target = 0.1});
  WheelSpeeds sampled{}, seen{};
  double applied_Nm = 0.0, v_at_1s = 0.0;
  std::vector<double> slips;
  model::VehicleInputs in;
  for (int step = 0; step < 6000; ++step) {
    const model::VehicleOutputs& o = model->outputs();
    if (step % 10 == 0) {
      for (std::size_t w = 0; w < kWheels; ++w) sampled[w] = o.wheel[w].speed_mps;
    }
    if (step % 10 == seen_at) seen = sampled;
    PerWheelTorque torque{0.0, 0.0, 800.0, 800.0};
    if (with_tc) torque = tc.update(torque, seen, 1e-3);
    if (step % 10 == 5) applied_Nm = torque[kRL];
    in.drive_torque_Nm = {0.0, 0.0, applied_Nm, applied_Nm};
    EXPECT_EQ(model->step(in, 1e-3), model::StepStatus::kOk);
    if (step == 1000) v_at_1s = o.speed_over_ground_mps;
    if (step >= 1000) slips.push_back(o.wheel[2].slip_ratio);
  }
  LaunchResult r;
  std::sort(slips.begin(), slips.end());
  r.median_slip = slips[slips.size() / 2];
  r.max_slip = slips.back();
  r.acceleration = (model->outputs().speed_over_ground_mps - v_at_1s) / 5.0;
  return r;
}

TEST(TractionWithModel, HoldsTheTargetAndBeatsSpinningAtEveryBusPhase) {
  const LaunchResult spinning = launch(false, 0);
  EXPECT_GT(spinning.median_slip, 0.5);
  for (const int seen_at : {0, 3, 6, 8, 9}) {
    const LaunchResult r = launch(true, seen_at);
    EXPECT_NEAR(r.median_slip, 0.1, 0.03) << "seen at " << seen_at;
    EXPECT_LT(r.max_slip, 0.2) << "seen at " << seen_at;
    // 0.85 / 0.72 of the spinning launch's force on the driven axle; more than the
    // spinning acceleration by a margin, less than that ratio allows (drag, front tires).
    EXPECT_GT(r.acceleration, 1.05 * spinning.acceleration) << "seen at " << seen_at;
    EXPECT_LT(r.acceleration, 0.85 / 0.72 * spinning.acceleration) << "seen at " << seen_at;
  }
}

}  // namespace
}  // namespace hil::ecu
