// Cost of simulating 1 ms with the 7-DOF model (issue 3 goal: <= 1 us on this machine).
#include <benchmark/benchmark.h>

#include "seven_dof_test_vehicle.hpp"

namespace hil::model {
namespace {

// Cornering at 20 m/s: one RK4 sub-step per millisecond plus the output evaluation.
void BM_SevenDof_1ms_Cornering(benchmark::State& state) {
  SevenDofModel model(test::plain_vehicle());
  model.reset(InitialCondition{20.0, 0.0});
  VehicleInputs in = test::steer_front(0.03);
  in.drive_torque_Nm[kRearLeft] = in.drive_torque_Nm[kRearRight] = 200.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(model.step(in, 1e-3));
    benchmark::ClobberMemory();
    if (model.state().Vx_mps > 30.0) model.reset(InitialCondition{20.0, 0.0});
  }
}
BENCHMARK(BM_SevenDof_1ms_Cornering);

// The text's three-wheel case at the same conditions.
void BM_SevenDof_1ms_TextCase(benchmark::State& state) {
  SevenDofModel model(test::text_vehicle());
  model.reset(InitialCondition{20.0, 0.0});
  const VehicleInputs in = test::steer_front(0.03);
  for (auto _ : state) {
    benchmark::DoNotOptimize(model.step(in, 1e-3));
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_SevenDof_1ms_TextCase);

// Worst case: near standstill the tire/wheel modes are stiff and the model sub-steps.
void BM_SevenDof_1ms_LowSpeedLaunch(benchmark::State& state) {
  SevenDofModel model(test::plain_vehicle());
  VehicleInputs in;
  in.drive_torque_Nm[kRearLeft] = in.drive_torque_Nm[kRearRight] = 300.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(model.step(in, 1e-3));
    benchmark::ClobberMemory();
    if (model.state().Vx_mps > 1.0) model.reset(InitialCondition{});
  }
}
BENCHMARK(BM_SevenDof_1ms_LowSpeedLaunch);

}  // namespace
}  // namespace hil::model

BENCHMARK_MAIN();
