#pragma once
// rt::Snapshot -> HIL_STATE message. Fills every field; allocates nothing.
#include "hil/hil_state_t.hpp"
#include "hil/rt/snapshot.hpp"

namespace hil::monitor {

void fill_state_message(const rt::Snapshot& snapshot, hil::hil_state_t& message);

}  // namespace hil::monitor
