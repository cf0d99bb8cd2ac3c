// Per-tick cost of the engine without the model (receive, checks, decode,
// fallbacks, encode, E2E, send, snapshot hand-off) with the default hil.yaml/hil.dbc,
// and, for scale, the same tick with the real twin-track model.
#include <benchmark/benchmark.h>

#include "engine_rig.hpp"
#include "fixed_queue_bus.hpp"
#include "hil/model/vehicle_factory.hpp"

namespace hil::rt::test {
namespace {

// The ECU's three command messages; 240 frames each keep every counter sequence
// continuous when replayed in a loop (240 is a multiple of 15 and of 16).
std::vector<can::Frame> ecu_frames(const SimConfig& config, const dbc::Database& database) {
  std::vector<std::unique_ptr<EcuMessage>> ecu;
  for (const InputMessageConfig& in : config.inputs) {
    ecu.push_back(std::make_unique<EcuMessage>(*database.find(in.message), in.e2e));
  }
  ecu[0]->set("TorqueCmd_FL", 100.0);
  ecu[2]->set("SteerCmd_FrontAngle", 1.5);
  std::vector<can::Frame> frames;
  for (int i = 0; i < 240; ++i) {
    for (auto& m : ecu) frames.push_back(m->frame());
  }
  return frames;
}

// frames_every: a set of the three commands every this many ticks (10: the DBC's cycle).
void run_ticks(benchmark::State& state, model::VehicleModel& model, std::uint64_t frames_every) {
  const SimConfig config = load_sim_config(source_dir() / "config" / "hil.yaml");
  const dbc::Database database = dbc::parse_file(config.dbc_file);
  FixedQueueBus bus;
  auto handoff = std::make_unique<Handoff>();
  Engine engine(config, database, model, bus, *handoff);
  const std::vector<can::Frame> frames = ecu_frames(config, database);
  std::size_t next = 0;
  LoopStats stats;
  TickContext context;
  context.period_ns = config.loop.period_ns;
  std::uint64_t frames_in = 0;
  for (auto _ : state) {
    if (context.tick % frames_every == 0) {
      for (int i = 0; i < 3; ++i) {
        bus.inject(frames[next]);
        next = (next + 1) % frames.size();
      }
      frames_in += 3;
    }
    benchmark::DoNotOptimize(engine.on_tick(context, stats));
    ++context.tick;
  }
  if (engine.snapshot().rx.rejected() != 0) state.SkipWithError("frames rejected");
  state.counters["frames_in_per_tick"] =
      benchmark::Counter(static_cast<double>(frames_in), benchmark::Counter::kAvgIterations);
  state.counters["frames_out_per_tick"] = benchmark::Counter(
      static_cast<double>(engine.snapshot().rx.frames_out), benchmark::Counter::kAvgIterations);
}

void BM_EngineTickWithoutModel(benchmark::State& state) {
  ModelDouble model;
  run_ticks(state, model, static_cast<std::uint64_t>(state.range(0)));
}
BENCHMARK(BM_EngineTickWithoutModel)->Arg(10)->Arg(1)->ArgName("frames_every");

void BM_EngineTickWithTwinTrackModel(benchmark::State& state) {
  const SimConfig config = load_sim_config(source_dir() / "config" / "hil.yaml");
  std::unique_ptr<model::VehicleModel> model = model::load_vehicle_model(config.vehicle_file);
  model->reset(model::InitialCondition{15.0, 0.0});
  run_ticks(state, *model, 10);
}
BENCHMARK(BM_EngineTickWithTwinTrackModel);

void BM_SnapshotHandOff(benchmark::State& state) {
  auto handoff = std::make_unique<Handoff>();
  Snapshot snapshot;
  for (auto _ : state) {
    handoff->snapshots.write_slot() = snapshot;
    handoff->snapshots.publish();
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_SnapshotHandOff);

}  // namespace
}  // namespace hil::rt::test

BENCHMARK_MAIN();
