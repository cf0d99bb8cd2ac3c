#include "hil/monitor/command_gate.hpp"

#include <limits>
#include <stdexcept>
#include <utility>

#include "hil/hil_command_t.hpp"
#include "hil/monitor/command_message.hpp"

namespace hil::monitor {
namespace {

CommandCheck verdict(CommandVerdict why, std::optional<std::int64_t> sequence, std::string error) {
  return {why, std::nullopt, sequence, std::move(error)};
}

// |a - b| > limit; a difference beyond int64 is too far.
bool too_far(std::int64_t a, std::int64_t b, std::int64_t limit) {
  std::int64_t difference = 0;
  if (__builtin_sub_overflow(a, b, &difference)) return true;
  return difference > limit || difference < -limit;
}

}  // namespace

const char* to_string(CommandVerdict verdict) {
  switch (verdict) {
    case CommandVerdict::kAccepted:
      return "accepted";
    case CommandVerdict::kDisabled:
      return "disabled";
    case CommandVerdict::kInvalid:
      return "invalid";
    case CommandVerdict::kUnsigned:
      return "unsigned";
    case CommandVerdict::kBadTag:
      return "bad tag";
    case CommandVerdict::kReplayed:
      return "replayed";
    case CommandVerdict::kClock:
      return "clock";
    case CommandVerdict::kQueueFull:
      return "queue full";
  }
  return "unknown";
}

CommandGate::CommandGate(CommandPolicy policy, std::int64_t start_realtime_ns)
    : policy_(std::move(policy)), last_sequence_(start_realtime_ns) {
  if (policy_.max_clock_offset_ns <= 0) {
    throw std::invalid_argument("the commands' clock window must be > 0");
  }
}

CommandCheck CommandGate::check(const void* data, std::size_t size, std::int64_t now_realtime_ns) {
  if (!policy_.enabled) {
    return verdict(CommandVerdict::kDisabled, std::nullopt,
                   "commands are off (hil.yaml commands.enabled, hil-sim --accept-commands)");
  }
  hil::hil_command_t message;
  int decoded = -1;
  if (size <= static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    try {
      decoded = message.decode(data, 0, static_cast<int>(size));
    } catch (const std::exception&) {  // e.g. a negative tag_length: vector::resize throws
      decoded = -1;
    }
  }
  if (decoded < 0) {
    return verdict(CommandVerdict::kInvalid, std::nullopt,
                   "not a hil_command_t (" + std::to_string(size) + " bytes)");
  }
  if (policy_.key) {
    if (message.tag_length == 0) {
      return verdict(CommandVerdict::kUnsigned, message.sequence,
                     "no tag, and a key is set: only signed commands are taken");
    }
    if (!command_tag_valid(*policy_.key, message)) {
      return verdict(CommandVerdict::kBadTag, message.sequence,
                     "the tag does not match the command (wrong key, or altered)");
    }
    if (message.sequence <= last_sequence_) {
      return verdict(CommandVerdict::kReplayed, message.sequence,
                     "sequence not above the last one taken (" + std::to_string(last_sequence_) +
                         ", or this process's start)");
    }
    if (too_far(message.sequence, now_realtime_ns, policy_.max_clock_offset_ns)) {
      return verdict(CommandVerdict::kClock, message.sequence,
                     "sequence " + std::to_string(message.sequence) + " is more than " +
                         std::to_string(policy_.max_clock_offset_ns / 1'000'000) +
                         " ms from this host's clock (" + std::to_string(now_realtime_ns) +
                         " ns): the clocks disagree, or the command is old");
    }
    last_sequence_ = message.sequence;
  }
  CommandDecodeResult result = to_command(message);
  if (!result.command) {
    return verdict(CommandVerdict::kInvalid, message.sequence, std::move(result.error));
  }
  return {CommandVerdict::kAccepted, result.command, message.sequence, {}};
}

}  // namespace hil::monitor
