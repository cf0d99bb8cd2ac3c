// HIL_COMMAND -> Command: valid commands pass whole, anything invalid is rejected.
#include <gtest/gtest.h>

#include <cmath>

#include "hil/monitor/command_message.hpp"

using hil::hil_command_t;
using hil::monitor::CommandKind;
using hil::monitor::FaultKind;
using hil::monitor::to_command;

namespace {

hil_command_t command_of(std::int8_t kind) {
  hil_command_t message{};
  message.sequence = 42;
  message.command = kind;
  return message;
}

}  // namespace

TEST(CommandMessage, PauseResumeAndResetDecode) {
  auto pause = to_command(command_of(hil_command_t::PAUSE));
  ASSERT_TRUE(pause.command);
  EXPECT_EQ(pause.command->kind, CommandKind::kPause);
  EXPECT_EQ(pause.command->sequence, 42);
  auto resume = to_command(command_of(hil_command_t::RESUME));
  ASSERT_TRUE(resume.command);
  EXPECT_EQ(resume.command->kind, CommandKind::kResume);

  hil_command_t reset = command_of(hil_command_t::RESET);
  reset.reset_speed_mps = 13.9;
  reset.reset_yaw_rad = -0.25;
  auto decoded = to_command(reset);
  ASSERT_TRUE(decoded.command);
  EXPECT_EQ(decoded.command->kind, CommandKind::kReset);
  EXPECT_EQ(decoded.command->reset.speed_mps, 13.9);
  EXPECT_EQ(decoded.command->reset.yaw_rad, -0.25);
}

TEST(CommandMessage, FaultInjectionDecodes) {
  hil_command_t message = command_of(hil_command_t::FAULT_INJECT);
  message.fault_message_id = 0x123;
  message.fault_kind = hil_command_t::FAULT_DELAY;
  message.fault_delay_ticks = 5;
  message.fault_frame_count = 10;
  auto decoded = to_command(message);
  ASSERT_TRUE(decoded.command) << decoded.error;
  EXPECT_EQ(decoded.command->kind, CommandKind::kFaultInject);
  EXPECT_EQ(decoded.command->fault, FaultKind::kDelay);
  EXPECT_EQ(decoded.command->fault_message_id, 0x123u);
  EXPECT_EQ(decoded.command->fault_delay_ticks, 5u);
  EXPECT_EQ(decoded.command->fault_frame_count, 10u);

  message.fault_kind = hil_command_t::FAULT_CORRUPT_CRC;
  message.fault_delay_ticks = 0;
  decoded = to_command(message);
  ASSERT_TRUE(decoded.command);
  EXPECT_EQ(decoded.command->fault, FaultKind::kCorruptCrc);

  hil_command_t clear = command_of(hil_command_t::FAULT_CLEAR);
  clear.fault_message_id = 0x1FFFFFFF;
  decoded = to_command(clear);
  ASSERT_TRUE(decoded.command);
  EXPECT_EQ(decoded.command->kind, CommandKind::kFaultClear);
  EXPECT_EQ(decoded.command->fault_message_id, 0x1FFFFFFFu);
}

TEST(CommandMessage, InvalidCommandsAreRejectedWithAReason) {
  EXPECT_FALSE(to_command(command_of(0)).command);
  EXPECT_FALSE(to_command(command_of(99)).command);

  hil_command_t reset = command_of(hil_command_t::RESET);
  reset.reset_speed_mps = std::nan("");
  const auto nan_reset = to_command(reset);
  EXPECT_FALSE(nan_reset.command);
  EXPECT_FALSE(nan_reset.error.empty());

  hil_command_t fault = command_of(hil_command_t::FAULT_INJECT);
  fault.fault_message_id = 0x100;
  fault.fault_kind = 9;
  EXPECT_FALSE(to_command(fault).command);  // unknown fault kind
  fault.fault_kind = hil_command_t::FAULT_DELAY;
  fault.fault_delay_ticks = 0;
  EXPECT_FALSE(to_command(fault).command);  // a delay of nothing
  fault.fault_delay_ticks = 2;
  fault.fault_frame_count = -1;
  EXPECT_FALSE(to_command(fault).command);  // negative count
  fault.fault_frame_count = 0;
  fault.fault_message_id = 0x20000000;
  EXPECT_FALSE(to_command(fault).command);  // beyond 29 bits
  fault.fault_message_id = -1;
  EXPECT_FALSE(to_command(fault).command);
}
