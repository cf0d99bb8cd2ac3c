// Cost of one PAC2002 evaluate() (combined slip, all moments) on the original
// vehicle's tire, over a spread of operating points so that branch prediction and
// the math library see realistic variety. Reported as ns per call.
#include <benchmark/benchmark.h>

#include <array>

#include "hil/model/pac2002.hpp"
#include "hil/model/tir_file.hpp"

namespace {

hil::model::Pac2002Tire rimac_tire() {
  return hil::model::Pac2002Tire(
      hil::model::read_tir_file(HIL_TEST_SOURCE_DIR "/config/tires/ctu_rimac_275_35R20.tir")
          .parameters);
}

void BM_Pac2002Evaluate(benchmark::State& state) {
  const hil::model::Pac2002Tire tire = rimac_tire();
  std::array<hil::model::TireInput, 64> inputs{};
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const double x = static_cast<double>(i) / static_cast<double>(inputs.size());
    inputs[i].Fz_N = 2000.0 + 4000.0 * x;
    inputs[i].kappa = -0.3 + 0.6 * x;
    inputs[i].alpha_rad = 0.2 - 0.4 * x;
    inputs[i].gamma_rad = 0.01;
    inputs[i].Vx_mps = 0.5 + 40.0 * x;
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const hil::model::TireForces f = tire.evaluate(inputs[i]);
    benchmark::DoNotOptimize(f);
    i = (i + 1) % inputs.size();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Pac2002Evaluate);

}  // namespace

BENCHMARK_MAIN();
