// HIL_COMMAND -> rt::Command: valid commands pass whole, anything invalid is rejected.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "hil/monitor/command_message.hpp"

using hil::hil_command_t;
using hil::monitor::to_command;
using hil::rt::CommandType;

namespace {

hil_command_t command_of(std::int8_t kind) {
  hil_command_t message{};
  message.sequence = 42;
  message.command = kind;
  return message;
}

hil_command_t fault_of(std::int8_t kind, std::int32_t id, bool extended = false) {
  hil_command_t message = command_of(kind);
  message.message_id = id;
  message.extended = extended ? 1 : 0;
  return message;
}

}  // namespace

TEST(CommandMessage, PauseResumeResetAndFrictionDecode) {
  auto pause = to_command(command_of(hil_command_t::PAUSE));
  ASSERT_TRUE(pause.command);
  EXPECT_EQ(pause.command->type, CommandType::kPause);
  auto resume = to_command(command_of(hil_command_t::RESUME));
  ASSERT_TRUE(resume.command);
  EXPECT_EQ(resume.command->type, CommandType::kResume);

  hil_command_t reset = command_of(hil_command_t::RESET);
  reset.value = 13.9;
  reset.yaw_rad = -0.25;
  auto decoded = to_command(reset);
  ASSERT_TRUE(decoded.command);
  EXPECT_EQ(decoded.command->type, CommandType::kReset);
  EXPECT_EQ(decoded.command->value, 13.9);
  EXPECT_EQ(decoded.command->yaw_rad, -0.25);

  reset.value = std::nan("");  // the configured initial speed
  decoded = to_command(reset);
  ASSERT_TRUE(decoded.command);
  EXPECT_TRUE(std::isnan(decoded.command->value));

  hil_command_t friction = command_of(hil_command_t::SET_ROAD_FRICTION);
  friction.value = 0.3;
  decoded = to_command(friction);
  ASSERT_TRUE(decoded.command);
  EXPECT_EQ(decoded.command->type, CommandType::kSetRoadFriction);
  EXPECT_EQ(decoded.command->value, 0.3);
}

TEST(CommandMessage, EveryFaultKindDecodes) {
  const std::pair<std::int8_t, CommandType> kinds[] = {
      {hil_command_t::FAULT_DROP, CommandType::kFaultDrop},
      {hil_command_t::FAULT_HOLD_COUNTER, CommandType::kFaultHoldCounter},
      {hil_command_t::FAULT_SKIP_COUNTER, CommandType::kFaultSkipCounter},
      {hil_command_t::FAULT_CORRUPT_CHECKSUM, CommandType::kFaultCorruptChecksum},
      {hil_command_t::FAULT_CLEAR, CommandType::kFaultClear}};
  for (const auto& [kind, type] : kinds) {
    hil_command_t message = fault_of(kind, 0x123);
    message.count = 10;
    auto decoded = to_command(message);
    ASSERT_TRUE(decoded.command) << decoded.error;
    EXPECT_EQ(decoded.command->type, type);
    EXPECT_EQ(decoded.command->message_id, 0x123u);
    EXPECT_FALSE(decoded.command->extended);
    EXPECT_EQ(decoded.command->count, 10u);
  }
  hil_command_t delay = fault_of(hil_command_t::FAULT_DELAY, 0x18DAF110, true);
  delay.delay_ticks = 5;
  auto decoded = to_command(delay);
  ASSERT_TRUE(decoded.command) << decoded.error;
  EXPECT_EQ(decoded.command->type, CommandType::kFaultDelay);
  EXPECT_EQ(decoded.command->message_id, 0x18DAF110u);
  EXPECT_TRUE(decoded.command->extended);
  EXPECT_EQ(decoded.command->delay_ticks, 5u);

  auto clear_all = to_command(fault_of(hil_command_t::FAULT_CLEAR, 0));
  ASSERT_TRUE(clear_all.command);
  EXPECT_EQ(clear_all.command->message_id, 0u);
}

TEST(CommandMessage, InvalidCommandsAreRejectedWithAReason) {
  EXPECT_FALSE(to_command(command_of(0)).command);
  EXPECT_FALSE(to_command(command_of(99)).command);

  hil_command_t reset = command_of(hil_command_t::RESET);
  reset.value = std::numeric_limits<double>::infinity();
  const auto infinite_reset = to_command(reset);
  EXPECT_FALSE(infinite_reset.command);
  EXPECT_FALSE(infinite_reset.error.empty());

  hil_command_t friction = command_of(hil_command_t::SET_ROAD_FRICTION);
  friction.value = -0.1;
  EXPECT_FALSE(to_command(friction).command);
  friction.value = std::nan("");
  EXPECT_FALSE(to_command(friction).command);

  hil_command_t delay = fault_of(hil_command_t::FAULT_DELAY, 0x100);
  EXPECT_FALSE(to_command(delay).command);  // a delay of nothing
  delay.delay_ticks = -2;
  EXPECT_FALSE(to_command(delay).command);

  hil_command_t drop = fault_of(hil_command_t::FAULT_DROP, 0x100);
  drop.count = -1;
  EXPECT_FALSE(to_command(drop).command);
  EXPECT_FALSE(to_command(fault_of(hil_command_t::FAULT_DROP, 0x800)).command);  // > 11 bits
  EXPECT_TRUE(to_command(fault_of(hil_command_t::FAULT_DROP, 0x800, true)).command);
  EXPECT_FALSE(to_command(fault_of(hil_command_t::FAULT_DROP, 0x20000000, true)).command);
  EXPECT_FALSE(to_command(fault_of(hil_command_t::FAULT_DROP, -1, true)).command);
}
