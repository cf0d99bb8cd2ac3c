#pragma once
// rt::Snapshot (+ the monitor's own counters) -> HIL_STATS message.
#include "hil/hil_stats_t.hpp"
#include "hil/monitor/monitor_counters.hpp"
#include "hil/rt/snapshot.hpp"

namespace hil::monitor {

// Reuses message's histogram storage: allocates only the first time.
void fill_stats_message(const rt::Snapshot& snapshot, const MonitorCounters& monitor,
                        hil::hil_stats_t& message);

std::int8_t to_lcm_bus_state(can::BusState state);

}  // namespace hil::monitor
