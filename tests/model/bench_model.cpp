// Cost of simulating 1 ms (one step(1e-3): one RK4 step + output evaluation) of the
// twin-track model with the simplified tire and with PAC2002, on a manoeuvre that
// keeps every tire in combined slip. Goals (issue 3): <= 2 us and <= 5 us per 1 ms.
// Each benchmark also reports the ratio to real time (simulated / wall time).
#include <benchmark/benchmark.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>

#include "hil/model/twin_track.hpp"
#include "model_loaders.hpp"

namespace {

using namespace hil::model;

std::filesystem::path vehicle_file() {
  return std::filesystem::path(HIL_TEST_SOURCE_DIR) / "config/vehicles/ctu_twintrack.yaml";
}

void simulate(benchmark::State& state, const YAML::Node& root) {
  auto model = load_twin_track_model(root, vehicle_file());
  model->reset({20.0, 0.0});
  VehicleInputs in;
  in.drive_torque_Nm = {300, 300, 400, 400};
  long k = 0;
  for (auto _ : state) {
    const double steer = 0.04 * std::sin(2.0 * static_cast<double>(k++) * 1e-3);
    in.steer_angle_rad = {steer, steer, 0.0, 0.0};
    benchmark::DoNotOptimize(model->step(in, 1e-3));
    if (k % 20000 == 0) model->reset({20.0, 0.0});
  }
  state.counters["x_real_time"] = benchmark::Counter(1e-3 * static_cast<double>(state.iterations()),
                                                     benchmark::Counter::kIsRate);
}

void BM_TwinTrackSimplified_1ms(benchmark::State& state) {
  simulate(state, YAML::LoadFile(vehicle_file().string()));
}
BENCHMARK(BM_TwinTrackSimplified_1ms);

void BM_TwinTrackPac2002_1ms(benchmark::State& state) {
  YAML::Node root = YAML::LoadFile(vehicle_file().string());
  root["tire"] = YAML::Load("{type: pac2002, file: ../tires/ctu_rimac_275_35R20.tir}");
  simulate(state, root);
}
BENCHMARK(BM_TwinTrackPac2002_1ms);

}  // namespace

BENCHMARK_MAIN();
