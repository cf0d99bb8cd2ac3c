#pragma once
// What the monitor itself did, so that a lost or silent LCM is visible.
#include <cstdint>

namespace hil::monitor {

// HIL_COMMAND datagrams not passed to the loop, by cause (CommandVerdict, queue full).
struct CommandRejections {
  std::uint64_t disabled = 0;
  std::uint64_t invalid = 0;
  std::uint64_t unsigned_commands = 0;
  std::uint64_t bad_tag = 0;
  std::uint64_t replayed = 0;
  std::uint64_t clock = 0;
  std::uint64_t queue_full = 0;
};

struct MonitorCounters {
  bool lcm_available = false;  // the LCM instance could be created
  bool commands_enabled = false;
  bool commands_authenticated = false;  // a key is set
  std::uint64_t states_published = 0;
  std::uint64_t stats_published = 0;
  std::uint64_t frames_published = 0;
  std::uint64_t states_not_seen = 0;  // states due whose snapshot never reached the monitor
  std::uint64_t not_published = 0;    // messages due while LCM was unavailable
  std::uint64_t publish_errors = 0;   // lcm_publish failures
  std::uint64_t commands_received = 0;
  std::uint64_t commands_rejected = 0;  // every cause of commands_rejected_by
  CommandRejections commands_rejected_by;
};

}  // namespace hil::monitor
