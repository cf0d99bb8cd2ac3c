#pragma once
// What the monitor itself did, so that a lost or silent LCM is visible.
#include <cstdint>

namespace hil::monitor {

struct MonitorCounters {
  bool lcm_available = false;  // the LCM instance could be created
  std::uint64_t states_published = 0;
  std::uint64_t stats_published = 0;
  std::uint64_t frames_published = 0;
  std::uint64_t states_not_seen = 0;  // states due whose snapshot never reached the monitor
  std::uint64_t not_published = 0;    // messages due while LCM was unavailable
  std::uint64_t publish_errors = 0;   // lcm_publish failures
  std::uint64_t commands_received = 0;
  std::uint64_t commands_rejected = 0;  // undecodable or invalid HIL_COMMAND messages
};

}  // namespace hil::monitor
