// The command gate: off by default; with a key only signed, fresh commands pass;
// every refusal names its cause. Times are handed in (this host's CLOCK_REALTIME).
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "hil/monitor/command_gate.hpp"

using hil::hil_command_t;
using namespace hil::monitor;

namespace {

constexpr std::int64_t kStart = 1'800'000'000'000'000'000;  // the receiver's start, ns
constexpr std::int64_t kSecond = 1'000'000'000;

CommandKey key_of(std::uint8_t fill) { return CommandKey(std::vector<std::uint8_t>(32, fill)); }

CommandPolicy signed_policy() {
  CommandPolicy policy;
  policy.enabled = true;
  policy.key = key_of(0x11);
  return policy;
}

hil_command_t pause_at(std::int64_t sequence) {
  hil_command_t c{};
  c.sequence = sequence;
  c.command = hil_command_t::PAUSE;
  return c;
}

std::vector<std::uint8_t> encode(const hil_command_t& c) {
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(c.getEncodedSize()));
  EXPECT_GT(c.encode(bytes.data(), 0, static_cast<int>(bytes.size())), 0);
  return bytes;
}

std::vector<std::uint8_t> signed_with(const CommandKey& key, hil_command_t c) {
  sign_command(key, c);
  return encode(c);
}

CommandVerdict verdict_of(CommandGate& gate, const std::vector<std::uint8_t>& bytes,
                          std::int64_t now) {
  return gate.check(bytes.data(), bytes.size(), now).verdict;
}

}  // namespace

TEST(CommandGate, EverythingIsRefusedAsDisabledByDefault) {
  CommandGate gate(CommandPolicy{}, kStart);
  const std::vector<std::uint8_t> pause = encode(pause_at(kStart + 1));
  const CommandCheck check = gate.check(pause.data(), pause.size(), kStart + 1);
  EXPECT_EQ(check.verdict, CommandVerdict::kDisabled);
  EXPECT_FALSE(check.command);
  const std::uint8_t junk[3] = {1, 2, 3};  // not even decoded while off
  EXPECT_EQ(gate.check(junk, sizeof junk, kStart).verdict, CommandVerdict::kDisabled);
  // A key does not enable anything by itself.
  CommandPolicy keyed = signed_policy();
  keyed.enabled = false;
  CommandGate keyed_gate(keyed, kStart);
  EXPECT_EQ(verdict_of(keyed_gate, signed_with(*keyed.key, pause_at(kStart + 1)), kStart + 1),
            CommandVerdict::kDisabled);
}

TEST(CommandGate, WithoutAKeyUnsignedCommandsPassAndSequencesAreNotChecked) {
  CommandPolicy policy;
  policy.enabled = true;
  CommandGate gate(policy, kStart);
  const CommandCheck check = gate.check(encode(pause_at(7)).data(), encode(pause_at(7)).size(), 0);
  EXPECT_EQ(check.verdict, CommandVerdict::kAccepted);
  ASSERT_TRUE(check.command);
  EXPECT_EQ(check.command->type, hil::rt::CommandType::kPause);
  EXPECT_EQ(verdict_of(gate, encode(pause_at(7)), 0), CommandVerdict::kAccepted);
}

TEST(CommandGate, ASignedFreshCommandIsAcceptedOnceAndItsReplayRefused) {
  CommandPolicy policy = signed_policy();
  CommandGate gate(policy, kStart);
  const std::vector<std::uint8_t> pause = signed_with(*policy.key, pause_at(kStart + kSecond));
  const CommandCheck check = gate.check(pause.data(), pause.size(), kStart + kSecond);
  EXPECT_EQ(check.verdict, CommandVerdict::kAccepted);
  ASSERT_TRUE(check.command);
  EXPECT_EQ(check.sequence, kStart + kSecond);
  EXPECT_EQ(verdict_of(gate, pause, kStart + kSecond), CommandVerdict::kReplayed);
  // An older, authentic one (sent earlier, delivered late) is a replay too.
  EXPECT_EQ(
      verdict_of(gate, signed_with(*policy.key, pause_at(kStart + kSecond - 1)), kStart + kSecond),
      CommandVerdict::kReplayed);
  EXPECT_EQ(
      verdict_of(gate, signed_with(*policy.key, pause_at(kStart + kSecond + 1)), kStart + kSecond),
      CommandVerdict::kAccepted);
}

TEST(CommandGate, UnsignedForgedAndTamperedCommandsAreRefusedByCause) {
  CommandPolicy policy = signed_policy();
  CommandGate gate(policy, kStart);
  const std::int64_t now = kStart + kSecond;
  EXPECT_EQ(verdict_of(gate, encode(pause_at(now)), now), CommandVerdict::kUnsigned);
  EXPECT_EQ(verdict_of(gate, signed_with(key_of(0x22), pause_at(now)), now),
            CommandVerdict::kBadTag);
  hil_command_t tampered = pause_at(now);
  sign_command(*policy.key, tampered);
  tampered.command = hil_command_t::RESUME;
  EXPECT_EQ(verdict_of(gate, encode(tampered), now), CommandVerdict::kBadTag);
  hil_command_t short_tag = pause_at(now);
  short_tag.tag_length = 1;
  short_tag.tag = {0};
  EXPECT_EQ(verdict_of(gate, encode(short_tag), now), CommandVerdict::kBadTag);
  // None of the refused ones consumed the sequence: the genuine one still passes.
  EXPECT_EQ(verdict_of(gate, signed_with(*policy.key, pause_at(now)), now),
            CommandVerdict::kAccepted);
}

TEST(CommandGate, SequencesFarFromTheClockOrFromBeforeTheStartAreRefused) {
  CommandPolicy policy = signed_policy();
  policy.max_clock_offset_ns = 5 * kSecond;
  CommandGate gate(policy, kStart);
  const std::int64_t now = kStart + 60 * kSecond;
  // Signed before this receiver started (a capture replayed across a restart).
  EXPECT_EQ(verdict_of(gate, signed_with(*policy.key, pause_at(kStart)), now),
            CommandVerdict::kReplayed);
  // After the start, but older than the window allows.
  EXPECT_EQ(verdict_of(gate, signed_with(*policy.key, pause_at(now - 5 * kSecond - 1)), now),
            CommandVerdict::kClock);
  // From the future (a sender clock ahead; or a sequence that would block all later ones).
  EXPECT_EQ(verdict_of(gate, signed_with(*policy.key, pause_at(now + 5 * kSecond + 1)), now),
            CommandVerdict::kClock);
  EXPECT_EQ(verdict_of(gate, signed_with(*policy.key, pause_at(INT64_MAX)), INT64_MIN + 1),
            CommandVerdict::kClock);  // no overflow on the difference
  // At the window's edges it passes.
  EXPECT_EQ(verdict_of(gate, signed_with(*policy.key, pause_at(now - 5 * kSecond)), now),
            CommandVerdict::kAccepted);
  EXPECT_EQ(verdict_of(gate, signed_with(*policy.key, pause_at(now + 5 * kSecond)), now),
            CommandVerdict::kAccepted);
}

TEST(CommandGate, AnAuthenticInvalidCommandIsInvalidAndUsesUpItsSequence) {
  CommandPolicy policy = signed_policy();
  CommandGate gate(policy, kStart);
  const std::int64_t now = kStart + kSecond;
  hil_command_t friction = pause_at(now);
  friction.command = hil_command_t::SET_ROAD_FRICTION;
  friction.value = -1.0;
  const std::vector<std::uint8_t> bytes = signed_with(*policy.key, friction);
  const CommandCheck check = gate.check(bytes.data(), bytes.size(), now);
  EXPECT_EQ(check.verdict, CommandVerdict::kInvalid);
  EXPECT_NE(check.error.find("SET_ROAD_FRICTION"), std::string::npos) << check.error;
  EXPECT_EQ(verdict_of(gate, bytes, now), CommandVerdict::kReplayed);
}

TEST(CommandGate, UndecodableDatagramsAreInvalidNeverAnException) {
  CommandPolicy policy = signed_policy();
  CommandGate gate(policy, kStart);
  const std::uint8_t junk[5] = {1, 2, 3, 4, 5};
  EXPECT_EQ(gate.check(junk, sizeof junk, kStart).verdict, CommandVerdict::kInvalid);
  EXPECT_EQ(gate.check(nullptr, 0, kStart).verdict, CommandVerdict::kInvalid);
  // A valid header and fields with a negative tag_length: lcm-gen's decoder would
  // resize the tag vector to ~2^64 bytes.
  hil_command_t c = pause_at(kStart + 1);
  std::vector<std::uint8_t> bytes = encode(c);
  const std::size_t tag_length_at = bytes.size() - 2;  // int16, big-endian, last field
  bytes[tag_length_at] = 0xFF;
  bytes[tag_length_at + 1] = 0xFF;
  EXPECT_EQ(verdict_of(gate, bytes, kStart + 1), CommandVerdict::kInvalid);
  // A length beyond the datagram.
  bytes[tag_length_at] = 0x00;
  bytes[tag_length_at + 1] = 0x20;
  EXPECT_EQ(verdict_of(gate, bytes, kStart + 1), CommandVerdict::kInvalid);
}
