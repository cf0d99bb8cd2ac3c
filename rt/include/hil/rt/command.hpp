#pragma once
// What the monitor thread (hil-sim's, or the LCM subscriber of HIL_COMMAND) asks
// the real-time loop to do. Plain data: it travels by value through a wait-free queue.
#include <cstdint>

namespace hil::rt {

enum class CommandType : std::uint8_t {
  kReset,  // model to the initial condition (value: speed in m/s), clear the fault latch
  kPause,  // freeze the model; frames keep going out with frozen values
  kResume,
  kSetRoadFriction,  // value: friction scale for every tire (1 = nominal)
  // Fault injection on a transmitted message (message_id; 0 with kFaultClear: all).
  kFaultDrop,             // do not send the next `count` frames (0: until cleared)
  kFaultDelay,            // send each frame delay_ticks periods later (until cleared)
  kFaultHoldCounter,      // counter stuck for the next `count` frames (0: until cleared)
  kFaultSkipCounter,      // counter jumps ahead by `count` once
  kFaultCorruptChecksum,  // wrong checksum in the next `count` frames (0: until cleared)
  kFaultClear,            // end every fault on message_id (0: on all messages)
};

struct Command {
  CommandType type = CommandType::kReset;
  std::uint32_t message_id = 0;  // CAN identifier of a transmitted message
  bool extended = false;
  std::uint32_t count = 0;
  std::uint32_t delay_ticks = 0;
  double value = 0.0;
  double yaw_rad = 0.0;  // kReset
};

const char* to_string(CommandType type);

}  // namespace hil::rt
