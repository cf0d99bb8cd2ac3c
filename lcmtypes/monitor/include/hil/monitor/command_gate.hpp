#pragma once
// Who may command the simulator: every HIL_COMMAND datagram passes this gate before
// it can reach the loop. Off unless enabled; with a key, only commands whose tag is
// valid and whose sequence is new and near this host's clock (docs/lcm.md).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "hil/monitor/command_auth.hpp"
#include "hil/rt/command.hpp"

namespace hil::monitor {

inline constexpr std::int64_t kDefaultMaxClockOffsetNs = 5'000'000'000;

struct CommandPolicy {
  bool enabled = false;
  std::optional<CommandKey> key;  // empty: commands are taken unsigned
  // Signed commands: |sequence - this host's CLOCK_REALTIME| must not exceed this.
  std::int64_t max_clock_offset_ns = kDefaultMaxClockOffsetNs;
};

enum class CommandVerdict : std::uint8_t {
  kAccepted,
  kDisabled,   // commands are off
  kInvalid,    // not a hil_command_t, or its content is invalid
  kUnsigned,   // no tag while a key is set
  kBadTag,     // a tag of the wrong length or value
  kReplayed,   // sequence not above the last signed one taken (or signed before the start)
  kClock,      // sequence too far from this host's clock
  kQueueFull,  // passed the gate, but the loop's queue was full (the publisher's verdict)
};

const char* to_string(CommandVerdict verdict);

struct CommandCheck {
  CommandVerdict verdict = CommandVerdict::kInvalid;
  std::optional<rt::Command> command;    // set only when accepted
  std::optional<std::int64_t> sequence;  // as received, when decoded
  std::string error;                     // why not accepted
};

class CommandGate {
 public:
  // start_realtime_ns: this host's CLOCK_REALTIME at start-up. A signed command whose
  // sequence is not above it was signed before this process ran: a replay across restarts.
  CommandGate(CommandPolicy policy, std::int64_t start_realtime_ns);

  // One received datagram; now_realtime_ns: this host's CLOCK_REALTIME now. The
  // sequence of an authentic command is consumed even when its content is invalid.
  CommandCheck check(const void* data, std::size_t size, std::int64_t now_realtime_ns);

  const CommandPolicy& policy() const { return policy_; }

 private:
  CommandPolicy policy_;
  std::int64_t last_sequence_;
};

}  // namespace hil::monitor
