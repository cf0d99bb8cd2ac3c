// libFuzzer target: a hil.yaml as a user may write it. The loader either gives a
// configuration or throws ConfigError, and so does the check against hil.dbc; a
// configuration both accept builds an Engine (without throwing) that runs a few ticks. Anything else
// (another exception, a crash, a sanitizer report, unbounded memory) is a finding.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "engine_fuzzing.hpp"
#include "hil/rt/config_error.hpp"

namespace {

const hil::dbc::Database& database() {
  static const hil::dbc::Database db = hil::dbc::parse_file(HIL_DEFAULT_DBC);
  return db;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hil::rt;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  SimConfig config;
  try {
    config = parse_sim_config(text, "fuzz/hil.yaml");
    validate_sim_config(config, database());
  } catch (const ConfigError&) {
    return 0;
  }
  test::FuzzWorld& world = test::fuzz_world();
  test::ModelDouble model;
  // What validate_sim_config accepted, the engine builds: no exception from here on.
  Engine engine(config, database(), model, world.sim_bus, *world.handoff);
  LoopStats stats;
  std::uint64_t tick = 0;
  for (int i = 0; i < 3; ++i) test::fuzz_tick(engine, config, tick, 1, stats);
  return 0;
}
