#pragma once
#include <iosfwd>

#include "hil/rt/sim_config.hpp"
#include "hil/rt/snapshot.hpp"

namespace hil::sim {

// The statistics printed when hil-sim stops.
void print_final_report(std::ostream& out, const rt::Snapshot& snapshot,
                        const rt::SimConfig& config);

}  // namespace hil::sim
