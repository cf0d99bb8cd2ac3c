#pragma once
// Puts the calling test process in a private network namespace where multicast
// goes over loopback only: nothing a test sends can reach another host or another
// test, whatever the host's routes. Call first thing in a test, before any thread.
#include <string>

namespace hil::test {

enum class MulticastRoute { kLoopback, kNone };

// kLoopback: lo up with a route for 224.0.0.0/4. kNone: lo up and no multicast
// route at all (for testing a publisher whose sends fail). Returns "" when ready,
// otherwise why it cannot be done (the test should skip with that reason).
std::string isolate_network(MulticastRoute route = MulticastRoute::kLoopback);

}  // namespace hil::test
