#pragma once
// One tick of the simulator, in this order:
//   1. commands from the monitor (reset, pause, resume, friction, fault injection)
//   2. Bus::poll(), then drain received frames: ID (preindexed) -> length -> E2E
//      checksum/counter -> decode -> finite and in-range -> latest value per input
//   3. per input message: timeout -> fallback (torque ramps to 0, steering holds,
//      brake as configured); recovery on the next valid frame
//   4. the model steps by the tick's periods (bounded sub-steps after a miss)
//   5. every transmitted message that is due (own cycle time, staggered phase) is
//      encoded, counter and checksum generated, fault injection applied, and sent
//   6. a Snapshot goes to the monitor through the triple buffer
// After construction nothing allocates, locks or logs.
#include <memory>

#include "hil/can/bus.hpp"
#include "hil/can/bus_options.hpp"
#include "hil/dbc/database.hpp"
#include "hil/model/vehicle_model.hpp"
#include "hil/rt/handoff.hpp"
#include "hil/rt/periodic_loop.hpp"
#include "hil/rt/sim_config.hpp"

namespace hil::rt {

// Checks a configuration against its DBC; throws ConfigError naming the YAML line.
void validate_sim_config(const SimConfig& config, const dbc::Database& database);

// What the bus must be opened with for this configuration: exact-ID receive filters
// for the input messages (the kernel drops every other ID), and CAN FD when any
// message received or sent is an FD frame. Throws ConfigError as validate_sim_config.
can::BusOptions required_bus_options(const SimConfig& config, const dbc::Database& database);

class Engine final : public TickHandler {
 public:
  // config and database must outlive the engine. Throws ConfigError.
  Engine(const SimConfig& config, const dbc::Database& database, model::VehicleModel& model,
         can::Bus& bus, Handoff& handoff);
  ~Engine() override;
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;

  TickResult on_tick(const TickContext& context, const LoopStats& stats) override;

  // The snapshot of the last tick (what was published), for the loop's own thread.
  const Snapshot& snapshot() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace hil::rt
