#include "hil/monitor/command_message.hpp"

#include <cmath>

#include "hil/can/frame.hpp"

namespace hil::monitor {
namespace {

CommandDecodeResult rejected(std::string why) { return {std::nullopt, std::move(why)}; }

std::optional<FaultKind> to_fault_kind(std::int8_t kind) {
  switch (kind) {
    case hil::hil_command_t::FAULT_DROP:
      return FaultKind::kDrop;
    case hil::hil_command_t::FAULT_DELAY:
      return FaultKind::kDelay;
    case hil::hil_command_t::FAULT_CORRUPT_COUNTER:
      return FaultKind::kCorruptCounter;
    case hil::hil_command_t::FAULT_CORRUPT_CRC:
      return FaultKind::kCorruptCrc;
    default:
      return std::nullopt;
  }
}

CommandDecodeResult to_fault_command(const hil::hil_command_t& message, Command command) {
  if (message.fault_message_id < 0 ||
      static_cast<std::uint32_t>(message.fault_message_id) > can::kMaxExtendedId) {
    return rejected("fault_message_id " + std::to_string(message.fault_message_id) +
                    " is not a CAN identifier");
  }
  command.fault_message_id = static_cast<std::uint32_t>(message.fault_message_id);
  if (command.kind == CommandKind::kFaultClear) return {command, {}};

  const std::optional<FaultKind> fault = to_fault_kind(message.fault_kind);
  if (!fault) return rejected("unknown fault_kind " + std::to_string(message.fault_kind));
  if (message.fault_delay_ticks < 0 || message.fault_frame_count < 0) {
    return rejected("negative fault_delay_ticks or fault_frame_count");
  }
  if (*fault == FaultKind::kDelay && message.fault_delay_ticks == 0) {
    return rejected("FAULT_DELAY needs fault_delay_ticks > 0");
  }
  command.fault = *fault;
  command.fault_delay_ticks = static_cast<std::uint32_t>(message.fault_delay_ticks);
  command.fault_frame_count = static_cast<std::uint32_t>(message.fault_frame_count);
  return {command, {}};
}

}  // namespace

CommandDecodeResult to_command(const hil::hil_command_t& message) {
  Command command;
  command.sequence = message.sequence;
  switch (message.command) {
    case hil::hil_command_t::RESET:
      if (!std::isfinite(message.reset_speed_mps) || !std::isfinite(message.reset_yaw_rad)) {
        return rejected("RESET with a non-finite speed or yaw");
      }
      command.kind = CommandKind::kReset;
      command.reset = {message.reset_speed_mps, message.reset_yaw_rad};
      return {command, {}};
    case hil::hil_command_t::PAUSE:
      command.kind = CommandKind::kPause;
      return {command, {}};
    case hil::hil_command_t::RESUME:
      command.kind = CommandKind::kResume;
      return {command, {}};
    case hil::hil_command_t::FAULT_INJECT:
      command.kind = CommandKind::kFaultInject;
      return to_fault_command(message, command);
    case hil::hil_command_t::FAULT_CLEAR:
      command.kind = CommandKind::kFaultClear;
      return to_fault_command(message, command);
    default:
      return rejected("unknown command " + std::to_string(message.command));
  }
}

}  // namespace hil::monitor
