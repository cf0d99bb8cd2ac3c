// libFuzzer target: one HIL_COMMAND datagram through the command gate with a key set.
// Byte 0 picks the path: even, the rest is the datagram as received (no forgery may
// pass: an accepted command carries a valid tag); odd, the rest is decoded, signed
// with the key and re-encoded, so that the checks behind the tag are reached (an
// authentic command is never refused as unsigned or forged, and one that is fresh
// and valid is accepted with exactly what to_command() makes of it).
#include <sodium.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "hil/hil_command_t.hpp"
#include "hil/monitor/command_gate.hpp"
#include "hil/monitor/command_message.hpp"

namespace {

using hil::monitor::CommandVerdict;

constexpr std::int64_t kStart = 1'800'000'000'000'000'000;
constexpr std::int64_t kNow = kStart + 10'000'000'000;
constexpr std::int64_t kWindow = hil::monitor::kDefaultMaxClockOffsetNs;

const hil::monitor::CommandKey& key() {
  static const hil::monitor::CommandKey k(std::vector<std::uint8_t>(32, 0x5a));
  return k;
}

void require(bool condition) {
  if (!condition) std::abort();
}

// The tag check done again with libsodium's one-shot API, not command_tag_valid():
// an accepted forgery must not pass because the oracle shares the bug.
bool tag_matches(const hil::hil_command_t& message) {
  if (message.tag_length != 32 || message.tag.size() != 32) return false;
  const auto bytes = hil::monitor::canonical_command_bytes(message);
  std::uint8_t expected[crypto_auth_hmacsha256_BYTES];
  crypto_auth_hmacsha256(expected, bytes.data(), bytes.size(), key().bytes().data());
  return std::memcmp(expected, message.tag.data(), sizeof expected) == 0;
}

bool decode(const std::uint8_t* data, std::size_t size, hil::hil_command_t& message) {
  try {
    return message.decode(data, 0, static_cast<int>(size)) >= 0;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1 || size > 4096) return 0;
  hil::monitor::CommandPolicy policy;
  policy.enabled = true;
  policy.key = key();
  hil::monitor::CommandGate gate(policy, kStart);
  const bool sign = (data[0] & 1) != 0;
  ++data;
  --size;

  if (!sign) {
    const hil::monitor::CommandCheck check = gate.check(data, size, kNow);
    require(check.command.has_value() == (check.verdict == CommandVerdict::kAccepted));
    if (check.command) {
      hil::hil_command_t message;
      require(decode(data, size, message));
      require(tag_matches(message));
    }
    return 0;
  }

  hil::hil_command_t message;
  if (!decode(data, size, message)) return 0;
  hil::monitor::sign_command(key(), message);
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(message.getEncodedSize()));
  require(message.encode(bytes.data(), 0, static_cast<int>(bytes.size())) > 0);
  const hil::monitor::CommandCheck check = gate.check(bytes.data(), bytes.size(), kNow);
  require(check.verdict != CommandVerdict::kUnsigned && check.verdict != CommandVerdict::kBadTag &&
          check.verdict != CommandVerdict::kDisabled);
  const bool fresh = message.sequence > kStart && message.sequence >= kNow - kWindow &&
                     message.sequence <= kNow + kWindow;
  const hil::monitor::CommandDecodeResult expected = hil::monitor::to_command(message);
  if (!fresh) {
    require(check.verdict == CommandVerdict::kReplayed || check.verdict == CommandVerdict::kClock);
  } else if (!expected.command) {
    require(check.verdict == CommandVerdict::kInvalid);
  } else {
    require(check.verdict == CommandVerdict::kAccepted);
    const hil::rt::Command& a = *check.command;
    const hil::rt::Command& b = *expected.command;
    require(a.type == b.type && a.message_id == b.message_id && a.extended == b.extended &&
            a.count == b.count && a.delay_ticks == b.delay_ticks);
    // The same bytes again: a replay.
    require(gate.check(bytes.data(), bytes.size(), kNow).verdict == CommandVerdict::kReplayed);
  }
  return 0;
}
