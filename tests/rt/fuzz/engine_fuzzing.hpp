#pragma once
// What the engine's fuzz targets share: one bus and one hand-off for the process
// (large, and carrying nothing from one input to the next, since every tick drains
// both ends), and a lock-step tick.
#include <array>
#include <memory>

#include "../engine_rig.hpp"

namespace hil::rt::test {

struct FuzzWorld {
  can::VirtualMedium medium;
  can::VirtualBus sim_bus{medium};
  can::VirtualBus ecu_bus{medium};
  std::unique_ptr<Handoff> handoff = std::make_unique<Handoff>();
};

inline FuzzWorld& fuzz_world() {
  static FuzzWorld world;
  return world;
}

// One tick standing for `periods` periods; next_tick advances past them. Whatever
// the engine sent is drained.
inline void fuzz_tick(Engine& engine, const SimConfig& config, std::uint64_t& next_tick,
                      std::uint32_t periods, LoopStats& stats) {
  TickContext context;
  context.periods = periods;
  next_tick += periods - 1;
  context.tick = next_tick++;
  context.period_ns = config.loop.period_ns;
  context.deadline_ns = static_cast<std::int64_t>(context.tick + 1) * context.period_ns;
  context.wake_ns = context.deadline_ns;
  engine.on_tick(context, stats);
  std::array<can::Frame, 64> drained;
  while (fuzz_world().ecu_bus.receive(drained) != 0) {
  }
}

}  // namespace hil::rt::test
