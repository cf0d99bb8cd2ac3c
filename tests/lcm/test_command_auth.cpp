// The command key file and the HMAC-SHA256 tag. References: RFC 4231 (HMAC-SHA256
// test vectors) and Python's hmac/struct modules for the canonical bytes and tags of
// whole commands (the worked example of docs/lcm.md), never this code's own output.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "hil/monitor/command_auth.hpp"
#include "hil/rt/config_error.hpp"

namespace fs = std::filesystem;
using hil::hil_command_t;
using namespace hil::monitor;

namespace {

std::string hex(std::span<const std::uint8_t> bytes) {
  std::string text;
  char digits[3];
  for (const std::uint8_t b : bytes) {
    std::snprintf(digits, sizeof digits, "%02x", b);
    text += digits;
  }
  return text;
}

CommandKey example_key() {  // docs/lcm.md: the bytes 0x00 .. 0x1f
  std::vector<std::uint8_t> bytes(32);
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<std::uint8_t>(i);
  return CommandKey(bytes);
}

// docs/lcm.md's example: FAULT_DROP on 0x200 (standard), count 5.
hil_command_t example_fault_drop() {
  hil_command_t c{};
  c.sequence = 1'700'000'000'000'000'000;
  c.command = hil_command_t::FAULT_DROP;
  c.message_id = 0x200;
  c.count = 5;
  return c;
}

class KeyFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hil_command_key_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, std::size_t size, mode_t mode) {
    const fs::path file = dir_ / name;
    std::ofstream(file, std::ios::binary) << std::string(size, 'k');
    ::chmod(file.c_str(), mode);
    return file;
  }
  fs::path dir_;
};

std::string load_error(const fs::path& file) {
  try {
    load_command_key(file);
  } catch (const hil::rt::ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(CommandAuth, HmacSha256MatchesRfc4231) {
  // RFC 4231 test case 2 (a key shorter than ours may be) and 6 (longer than a block).
  const std::string jefe = "Jefe", what = "what do ya want for nothing?";
  EXPECT_EQ(hex(hmac_sha256({reinterpret_cast<const std::uint8_t*>(jefe.data()), jefe.size()},
                            {reinterpret_cast<const std::uint8_t*>(what.data()), what.size()})),
            "5bdcc146bf60754e6a042426089575c75a003f089d2739839dec58b964ec3843");
  const std::vector<std::uint8_t> key(131, 0xaa);
  const std::string data = "Test Using Larger Than Block-Size Key - Hash Key First";
  EXPECT_EQ(
      hex(hmac_sha256(key, {reinterpret_cast<const std::uint8_t*>(data.data()), data.size()})),
      "60e431591ee0b67f0d8a26aacbf5b77f8e0bc6213728c5140546040f0ee37f54");
}

TEST(CommandAuth, CanonicalBytesAndTagMatchAnIndependentImplementation) {
  // Python: b"HILCMD1\0" + struct.pack(">qbddibii", ...), hmac.new(key, c, sha256).
  const hil_command_t drop = example_fault_drop();
  EXPECT_EQ(hex(canonical_command_bytes(drop)),
            "48494c434d44310017979cfe362a0000050000000000000000000000000000000000000200"
            "000000000500000000");
  EXPECT_EQ(hex(command_tag(example_key(), drop)),
            "d36eea2d8e84dd7183ab0b38624464226f12b00fd3d42379b4490b90ab466f31");

  hil_command_t reset{};
  reset.sequence = 1'700'000'000'000'000'001;
  reset.command = hil_command_t::RESET;
  reset.value = 20.0;
  reset.yaw_rad = std::numeric_limits<double>::quiet_NaN();  // 0x7ff8000000000000
  EXPECT_EQ(hex(canonical_command_bytes(reset)),
            "48494c434d44310017979cfe362a00010140340000000000007ff8000000000000000000000000"
            "00000000000000");
  EXPECT_EQ(hex(command_tag(example_key(), reset)),
            "3b676eb0f0f54427623f67da76f4358d55e3cf256961bc7f43c05b085ca2e525");
}

TEST(CommandAuth, SignedCommandVerifiesAndAnyChangeBreaksTheTag) {
  const CommandKey key = example_key();
  hil_command_t c = example_fault_drop();
  sign_command(key, c);
  EXPECT_EQ(c.tag_length, 32);
  EXPECT_TRUE(command_tag_valid(key, c));

  // Every field is covered.
  const auto altered = [&](auto change) {
    hil_command_t copy = c;
    change(copy);
    return command_tag_valid(key, copy);
  };
  EXPECT_FALSE(altered([](hil_command_t& m) { ++m.sequence; }));
  EXPECT_FALSE(altered([](hil_command_t& m) { m.command = hil_command_t::FAULT_DELAY; }));
  EXPECT_FALSE(altered([](hil_command_t& m) { m.value = 1.0; }));
  EXPECT_FALSE(altered([](hil_command_t& m) { m.yaw_rad = -0.0; }));  // bits, not value
  EXPECT_FALSE(altered([](hil_command_t& m) { m.message_id = 0x201; }));
  EXPECT_FALSE(altered([](hil_command_t& m) { m.extended = 1; }));
  EXPECT_FALSE(altered([](hil_command_t& m) { m.count = 6; }));
  EXPECT_FALSE(altered([](hil_command_t& m) { m.delay_ticks = 1; }));
  EXPECT_FALSE(altered([](hil_command_t& m) { m.tag[31] ^= 1; }));
  EXPECT_FALSE(altered([](hil_command_t& m) {  // a truncated tag
    m.tag.resize(16);
    m.tag_length = 16;
  }));
  EXPECT_FALSE(altered([](hil_command_t& m) {
    m.tag.clear();
    m.tag_length = 0;
  }));

  std::vector<std::uint8_t> other(32, 0x55);
  EXPECT_FALSE(command_tag_valid(CommandKey(other), c));
}

TEST(CommandAuth, KeysShorterThan32BytesAreRefused) {
  EXPECT_THROW(CommandKey(std::vector<std::uint8_t>(31, 1)), std::invalid_argument);
  EXPECT_NO_THROW(CommandKey(std::vector<std::uint8_t>(32, 1)));
}

TEST_F(KeyFile, AKeyReadableOnlyByItsOwnerIsLoaded) {
  EXPECT_EQ(load_command_key(write("k400", 32, 0400)).bytes().size(), 32u);
  EXPECT_EQ(load_command_key(write("k600", 64, 0600)).bytes().size(), 64u);
}

TEST_F(KeyFile, GroupOrOtherPermissionsAreRefused) {
  for (const mode_t mode : {0440, 0404, 0640, 0604, 0620, 0602, 0644, 0700 | 0001}) {
    std::string name = "mode";  // not "k" + ...: GCC 12's -Wrestrict false positive
    name += std::to_string(mode);
    const fs::path file = write(name, 32, mode);
    const std::string error = load_error(file);
    EXPECT_NE(error.find("group or others"), std::string::npos)
        << std::oct << mode << ": " << error;
    EXPECT_NE(error.find(file.string()), std::string::npos) << error;
  }
}

TEST_F(KeyFile, ShortEmptyHugeMissingOrNonRegularFilesAreRefused) {
  EXPECT_NE(load_error(write("short", 31, 0400)).find("holds 31 bytes"), std::string::npos);
  EXPECT_NE(load_error(write("empty", 0, 0400)).find("holds 0 bytes"), std::string::npos);
  EXPECT_NE(load_error(write("huge", kMaxCommandKeyBytes + 1, 0400)).find("more than"),
            std::string::npos);
  EXPECT_NE(load_error(dir_ / "missing").find("cannot open"), std::string::npos);
  fs::create_directory(dir_ / "dir");
  ::chmod((dir_ / "dir").c_str(), 0700);
  EXPECT_NE(load_error(dir_ / "dir").find("no regular file"), std::string::npos);
}
