#pragma once
// rt::Snapshot -> HIL_STATE message. Fills every field; allocates nothing.
#include "hil/hil_state_t.hpp"
#include "hil/rt/snapshot.hpp"

// The message holds every input age the snapshot can carry.
static_assert(sizeof(hil::hil_state_t::input_age_ns) / sizeof(std::int64_t) ==
              hil::rt::kMaxInputMessages);

namespace hil::monitor {

void fill_state_message(const rt::Snapshot& snapshot, hil::hil_state_t& message);

}  // namespace hil::monitor
