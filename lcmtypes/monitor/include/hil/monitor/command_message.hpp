#pragma once
// HIL_COMMAND message -> validated Command.
#include <optional>
#include <string>

#include "hil/hil_command_t.hpp"
#include "hil/monitor/command.hpp"

namespace hil::monitor {

struct CommandDecodeResult {
  std::optional<Command> command;  // empty: rejected
  std::string error;               // why it was rejected
};

// Rejects unknown commands and fault kinds, identifiers beyond 29 bits, negative
// counts and non-finite reset values; never applies a half-valid command.
CommandDecodeResult to_command(const hil::hil_command_t& message);

}  // namespace hil::monitor
