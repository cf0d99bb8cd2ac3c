#include "hil/rt/command.hpp"

namespace hil::rt {

const char* to_string(CommandType type) {
  switch (type) {
    case CommandType::kReset:
      return "reset";
    case CommandType::kPause:
      return "pause";
    case CommandType::kResume:
      return "resume";
    case CommandType::kSetRoadFriction:
      return "set_road_friction";
    case CommandType::kFaultDrop:
      return "fault_drop";
    case CommandType::kFaultDelay:
      return "fault_delay";
    case CommandType::kFaultHoldCounter:
      return "fault_hold_counter";
    case CommandType::kFaultSkipCounter:
      return "fault_skip_counter";
    case CommandType::kFaultCorruptChecksum:
      return "fault_corrupt_checksum";
    case CommandType::kFaultClear:
      return "fault_clear";
  }
  return "unknown";
}

}  // namespace hil::rt
