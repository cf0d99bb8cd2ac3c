#pragma once
// A command from an operator to the running simulator, decoded from HIL_COMMAND
// and validated. The rt engine takes it through its wait-free command queue.
#include <cstdint>

#include "hil/model/vehicle_model.hpp"

namespace hil::monitor {

enum class CommandKind : std::uint8_t { kReset, kPause, kResume, kFaultInject, kFaultClear };

enum class FaultKind : std::uint8_t { kNone, kDrop, kDelay, kCorruptCounter, kCorruptCrc };

struct Command {
  CommandKind kind = CommandKind::kPause;
  std::int64_t sequence = 0;            // chosen by the sender
  model::InitialCondition reset{};      // kReset
  std::uint32_t fault_message_id = 0;   // kFaultInject/kFaultClear: a message the sim sends
  FaultKind fault = FaultKind::kNone;   // kFaultInject
  std::uint32_t fault_delay_ticks = 0;  // FaultKind::kDelay
  std::uint32_t fault_frame_count = 0;  // frames to affect; 0 = until cleared
};

}  // namespace hil::monitor
