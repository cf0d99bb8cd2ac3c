#pragma once
// The shared key of HIL_COMMAND and the HMAC-SHA256 tag over a command's canonical
// bytes (docs/lcm.md, "Signed commands"): what a sender signs and the simulator checks.
#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

#include "hil/hil_command_t.hpp"

namespace hil::monitor {

inline constexpr std::size_t kCommandTagBytes = 32;       // HMAC-SHA256
inline constexpr std::size_t kMinCommandKeyBytes = 32;    // HMAC-SHA256's own strength
inline constexpr std::size_t kMaxCommandKeyBytes = 4096;  // a key, not a data file
inline constexpr std::size_t kCanonicalCommandBytes = 46;

// Key bytes, wiped when destroyed.
class CommandKey {
 public:
  // Throws std::invalid_argument for fewer than kMinCommandKeyBytes or more than the maximum.
  explicit CommandKey(std::vector<std::uint8_t> bytes);
  ~CommandKey();
  CommandKey(const CommandKey&) = default;
  CommandKey& operator=(const CommandKey&) = default;
  CommandKey(CommandKey&&) = default;
  CommandKey& operator=(CommandKey&&) = default;
  std::span<const std::uint8_t> bytes() const { return bytes_; }

 private:
  std::vector<std::uint8_t> bytes_;
};

// The key is the file's bytes exactly. Throws rt::ConfigError naming the file when it
// cannot be read, is no regular file, is readable or writable by group or others,
// or holds fewer than kMinCommandKeyBytes (or more than kMaxCommandKeyBytes).
CommandKey load_command_key(const std::filesystem::path& file);

// "HILCMD1\0", then sequence .. delay_ticks in declaration order, big-endian, as LCM
// encodes them (doubles as their IEEE 754 bits, boolean as its byte).
std::array<std::uint8_t, kCanonicalCommandBytes> canonical_command_bytes(
    const hil::hil_command_t& command);

std::array<std::uint8_t, kCommandTagBytes> command_tag(const CommandKey& key,
                                                       const hil::hil_command_t& command);
// Sets tag_length and tag.
void sign_command(const CommandKey& key, hil::hil_command_t& command);
// A tag of kCommandTagBytes equal to command_tag(), compared in constant time.
bool command_tag_valid(const CommandKey& key, const hil::hil_command_t& command);

// HMAC-SHA256 of message under a key of any length (libsodium).
std::array<std::uint8_t, kCommandTagBytes> hmac_sha256(std::span<const std::uint8_t> key,
                                                       std::span<const std::uint8_t> message);

}  // namespace hil::monitor
