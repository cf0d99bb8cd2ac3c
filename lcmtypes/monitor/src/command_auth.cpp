#include "hil/monitor/command_auth.hpp"

#include <fcntl.h>
#include <sodium.h>
#include <sys/stat.h>
#include <unistd.h>

#include <bit>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

#include "hil/rt/config_error.hpp"

namespace hil::monitor {
namespace {

void require_sodium() {
  if (sodium_init() < 0) throw std::runtime_error("libsodium cannot be initialised");
}

template <typename Int>
std::uint8_t* put_big_endian(std::uint8_t* out, Int value) {
  using Unsigned = std::make_unsigned_t<Int>;
  const auto bits = static_cast<Unsigned>(value);
  for (int shift = 8 * (static_cast<int>(sizeof(Int)) - 1); shift >= 0; shift -= 8) {
    *out++ = static_cast<std::uint8_t>(bits >> shift);
  }
  return out;
}

// Closes the descriptor on every path out of load_command_key().
struct FileDescriptor {
  int fd;
  ~FileDescriptor() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

CommandKey::CommandKey(std::vector<std::uint8_t> bytes) : bytes_(std::move(bytes)) {
  if (bytes_.size() < kMinCommandKeyBytes || bytes_.size() > kMaxCommandKeyBytes) {
    const std::size_t size = bytes_.size();
    sodium_memzero(bytes_.data(), bytes_.size());
    throw std::invalid_argument("a command key needs " + std::to_string(kMinCommandKeyBytes) +
                                ".." + std::to_string(kMaxCommandKeyBytes) + " bytes, got " +
                                std::to_string(size));
  }
}

CommandKey::~CommandKey() { sodium_memzero(bytes_.data(), bytes_.size()); }

CommandKey load_command_key(const std::filesystem::path& file) {
  const std::string name = file.string();
  const FileDescriptor fd{::open(name.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY)};
  if (fd.fd < 0) {
    throw rt::ConfigError(name + ": cannot open the command key file: " + std::strerror(errno));
  }
  // fstat on the open descriptor: the file checked is the file read.
  struct stat info {};
  if (::fstat(fd.fd, &info) != 0 || !S_ISREG(info.st_mode)) {
    throw rt::ConfigError(name + ": the command key file is no regular file");
  }
  if ((info.st_mode & (S_IRWXG | S_IRWXO)) != 0) {
    char mode[8];
    std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(info.st_mode & 07777));
    throw rt::ConfigError(name + ": the command key file has mode " + mode +
                          ": group or others may read or write it; make it 0400 (or 0600), "
                          "owned by the user hil-sim runs as");
  }
  std::vector<std::uint8_t> bytes(kMaxCommandKeyBytes + 1);
  std::size_t size = 0;
  while (size < bytes.size()) {
    const ssize_t got = ::read(fd.fd, bytes.data() + size, bytes.size() - size);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) {
      sodium_memzero(bytes.data(), bytes.size());
      throw rt::ConfigError(name + ": cannot read the command key file: " + std::strerror(errno));
    }
    if (got == 0) break;
    size += static_cast<std::size_t>(got);
  }
  if (size < kMinCommandKeyBytes || size > kMaxCommandKeyBytes) {
    sodium_memzero(bytes.data(), bytes.size());
    throw rt::ConfigError(
        name + ": the command key file holds " +
        (size > kMaxCommandKeyBytes ? "more than " + std::to_string(kMaxCommandKeyBytes)
                                    : std::to_string(size)) +
        " bytes; a key needs " + std::to_string(kMinCommandKeyBytes) + ".." +
        std::to_string(kMaxCommandKeyBytes) + " (e.g. head -c 32 /dev/urandom > FILE)");
  }
  std::vector<std::uint8_t> key(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(size));
  sodium_memzero(bytes.data(), bytes.size());
  return CommandKey(std::move(key));
}

std::array<std::uint8_t, kCanonicalCommandBytes> canonical_command_bytes(
    const hil::hil_command_t& command) {
  std::array<std::uint8_t, kCanonicalCommandBytes> bytes{};
  constexpr char kDomain[8] = {'H', 'I', 'L', 'C', 'M', 'D', '1', '\0'};
  std::memcpy(bytes.data(), kDomain, sizeof kDomain);
  std::uint8_t* out = bytes.data() + sizeof kDomain;
  out = put_big_endian(out, command.sequence);
  out = put_big_endian(out, command.command);
  out = put_big_endian(out, std::bit_cast<std::uint64_t>(command.value));
  out = put_big_endian(out, std::bit_cast<std::uint64_t>(command.yaw_rad));
  out = put_big_endian(out, command.message_id);
  out = put_big_endian(out, command.extended);
  out = put_big_endian(out, command.count);
  put_big_endian(out, command.delay_ticks);
  return bytes;
}

std::array<std::uint8_t, kCommandTagBytes> hmac_sha256(std::span<const std::uint8_t> key,
                                                       std::span<const std::uint8_t> message) {
  require_sodium();
  crypto_auth_hmacsha256_state state;
  std::array<std::uint8_t, kCommandTagBytes> tag{};
  crypto_auth_hmacsha256_init(&state, key.data(), key.size());
  crypto_auth_hmacsha256_update(&state, message.data(), message.size());
  crypto_auth_hmacsha256_final(&state, tag.data());
  sodium_memzero(&state, sizeof state);
  return tag;
}

std::array<std::uint8_t, kCommandTagBytes> command_tag(const CommandKey& key,
                                                       const hil::hil_command_t& command) {
  return hmac_sha256(key.bytes(), canonical_command_bytes(command));
}

void sign_command(const CommandKey& key, hil::hil_command_t& command) {
  const auto tag = command_tag(key, command);
  command.tag_length = static_cast<std::int16_t>(tag.size());
  command.tag.assign(tag.begin(), tag.end());
}

bool command_tag_valid(const CommandKey& key, const hil::hil_command_t& command) {
  if (command.tag_length != static_cast<std::int16_t>(kCommandTagBytes) ||
      command.tag.size() != kCommandTagBytes) {
    return false;
  }
  const auto expected = command_tag(key, command);
  return crypto_verify_32(expected.data(), command.tag.data()) == 0;
}

}  // namespace hil::monitor
