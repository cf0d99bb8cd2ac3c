#include "hil/monitor/command_message.hpp"

#include <cmath>
#include <utility>

#include "hil/can/frame.hpp"

namespace hil::monitor {
namespace {

using rt::CommandType;

CommandDecodeResult rejected(std::string why) { return {std::nullopt, std::move(why)}; }

// NaN asks for the default; infinity is no value at all.
bool finite_or_default(double value) { return std::isnan(value) || std::isfinite(value); }

std::optional<CommandType> to_type(std::int8_t command) {
  switch (command) {
    case hil::hil_command_t::RESET:
      return CommandType::kReset;
    case hil::hil_command_t::PAUSE:
      return CommandType::kPause;
    case hil::hil_command_t::RESUME:
      return CommandType::kResume;
    case hil::hil_command_t::SET_ROAD_FRICTION:
      return CommandType::kSetRoadFriction;
    case hil::hil_command_t::FAULT_DROP:
      return CommandType::kFaultDrop;
    case hil::hil_command_t::FAULT_DELAY:
      return CommandType::kFaultDelay;
    case hil::hil_command_t::FAULT_HOLD_COUNTER:
      return CommandType::kFaultHoldCounter;
    case hil::hil_command_t::FAULT_SKIP_COUNTER:
      return CommandType::kFaultSkipCounter;
    case hil::hil_command_t::FAULT_CORRUPT_CHECKSUM:
      return CommandType::kFaultCorruptChecksum;
    case hil::hil_command_t::FAULT_CLEAR:
      return CommandType::kFaultClear;
    default:
      return std::nullopt;
  }
}

CommandDecodeResult to_fault(const hil::hil_command_t& message, rt::Command command) {
  const std::uint32_t max_id = message.extended ? can::kMaxExtendedId : can::kMaxStandardId;
  if (message.message_id < 0 || static_cast<std::uint32_t>(message.message_id) > max_id) {
    return rejected("message_id " + std::to_string(message.message_id) + " is not a " +
                    (message.extended ? "29" : "11") + "-bit CAN identifier");
  }
  if (message.count < 0 || message.delay_ticks < 0) {
    return rejected("negative count or delay_ticks");
  }
  if (command.type == CommandType::kFaultDelay && message.delay_ticks == 0) {
    return rejected("FAULT_DELAY needs delay_ticks > 0");
  }
  command.message_id = static_cast<std::uint32_t>(message.message_id);
  command.extended = message.extended != 0;
  command.count = static_cast<std::uint32_t>(message.count);
  command.delay_ticks = static_cast<std::uint32_t>(message.delay_ticks);
  return {command, {}};
}

}  // namespace

CommandDecodeResult to_command(const hil::hil_command_t& message) {
  const std::optional<CommandType> type = to_type(message.command);
  if (!type) return rejected("unknown command " + std::to_string(message.command));
  rt::Command command;
  command.type = *type;
  switch (*type) {
    case CommandType::kReset:
      if (!finite_or_default(message.value) || !finite_or_default(message.yaw_rad)) {
        return rejected("RESET with an infinite speed or yaw");
      }
      command.value = message.value;
      command.yaw_rad = message.yaw_rad;
      return {command, {}};
    case CommandType::kPause:
    case CommandType::kResume:
      return {command, {}};
    case CommandType::kSetRoadFriction:
      if (!std::isfinite(message.value) || message.value < 0.0) {
        return rejected("SET_ROAD_FRICTION needs a finite scale >= 0, got " +
                        std::to_string(message.value));
      }
      command.value = message.value;
      return {command, {}};
    default:
      return to_fault(message, command);
  }
}

}  // namespace hil::monitor
