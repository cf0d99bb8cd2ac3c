#pragma once
// HIL_COMMAND message -> validated rt::Command for the loop's command queue.
#include <optional>
#include <string>

#include "hil/hil_command_t.hpp"
#include "hil/rt/command.hpp"

namespace hil::monitor {

struct CommandDecodeResult {
  std::optional<rt::Command> command;  // empty: rejected
  std::string error;                   // why it was rejected
};

// Rejects unknown commands, identifiers beyond 11 (standard) or 29 (extended)
// bits, negative counts, a zero delay, an infinite reset value, a friction scale
// that is negative or not finite; never passes on a half-valid command.
CommandDecodeResult to_command(const hil::hil_command_t& message);

}  // namespace hil::monitor
