#pragma once
#include <iosfwd>
#include <string>

#include "hil/monitor/monitor_counters.hpp"
#include "hil/rt/sim_config.hpp"
#include "hil/rt/snapshot.hpp"

namespace hil::sim {

// Whether HIL_COMMAND is taken, how and where (commands.url: the URL in effect):
// printed at start and in the report.
std::string describe_commands(const rt::CommandSettings& commands, bool lcm);

// The statistics printed when hil-sim stops; monitor: null without LCM.
void print_final_report(std::ostream& out, const rt::Snapshot& snapshot,
                        const rt::SimConfig& config, const monitor::MonitorCounters* monitor);

}  // namespace hil::sim
