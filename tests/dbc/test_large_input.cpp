// A 100 MB DBC file (generated here, in a temporary directory) must fail with a
// clear error, quickly and within bounded memory, not exhaust the machine.
// HIL_DBC_LARGE_MB shrinks it (for slow sanitizer builds).
#include <sys/resource.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include "test_support.hpp"

namespace hil::dbc::test {
namespace {

std::size_t target_bytes() {
  const char* mb = std::getenv("HIL_DBC_LARGE_MB");
  const long value = mb != nullptr ? std::strtol(mb, nullptr, 10) : 100;
  return static_cast<std::size_t>(value > 0 ? value : 100) << 20;
}

long peak_rss_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024;  // ru_maxrss is in KiB on Linux
}

// target_bytes() of messages: distinct ones (or one repeated) well past the
// limit, then, since the parser never gets there, one repeated 1 MB chunk.
std::string repeated_messages(bool unique_ids) {
  auto block = [&](std::uint32_t i) {
    return "BO_ " + std::to_string(unique_ids ? (0x80000000u | i) : 100u) + " Msg" +
           std::to_string(i) +
           ": 8 A\n SG_ Speed : 0|16@1+ (0.01,0) [0|655.35] \"km/h\" B\n"
           " SG_ Torque : 23|12@0- (0.5,0) [-1000|1000] \"Nm\" B\n\n";
  };
  std::string text = "VERSION \"large\"\n\nBU_: A B\n\n";
  std::uint32_t i = 0;
  for (; i < kMaxMessages + 1000; ++i) text += block(i);
  std::string chunk;
  while (chunk.size() < (1u << 20)) chunk += block(i++);
  text.reserve(target_bytes() + chunk.size());
  while (text.size() < target_bytes()) text += chunk;
  return text;
}

void expect_limit_error(const ParseError& e) {
  // Three header lines and a blank one; message k (from 0) starts at line 5 + 4 k,
  // and the one after the limit is k = 65536.
  EXPECT_EQ(e.line(), 5 + 65536 * 4) << e.what();
  EXPECT_NE(std::string(e.what()).find("expected at most 65536 messages"), std::string::npos)
      << e.what();
}

TEST(LargeInput, HundredMegabyteFileOfDistinctMessagesFailsClearly) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("hil_dbc_large_" + std::to_string(std::random_device{}()));
  std::filesystem::create_directories(dir);
  const auto path = dir / "large.dbc";
  {
    const std::string text = repeated_messages(true);
    std::ofstream(path, std::ios::binary)
        .write(text.data(), static_cast<std::streamsize>(text.size()));
  }
  ASSERT_GE(std::filesystem::file_size(path), target_bytes());
  try {
    parse_file(path);
    ADD_FAILURE() << "a file with more than kMaxMessages messages parsed";
  } catch (const ParseError& e) {
    expect_limit_error(e);
  }
  std::filesystem::remove_all(dir);
  // The whole file is read (100 MB) plus at most 65536 small messages.
  EXPECT_LT(peak_rss_mb(), 1024);
}

TEST(LargeInput, HundredMegabytesOfOneRepeatedMessageFailsClearly) {
  const std::string text = repeated_messages(false);
  try {
    parse_string(text, "same.dbc");
    ADD_FAILURE() << "a text with more than kMaxMessages messages parsed";
  } catch (const ParseError& e) {
    expect_limit_error(e);
  }
  EXPECT_LT(peak_rss_mb(), 1024);
}

TEST(LargeInput, OverSizedFileIsRefusedBeforeReading) {
  // A sparse file: its size is beyond the limit, its blocks cost nothing.
  const auto dir = std::filesystem::temp_directory_path() /
                   ("hil_dbc_huge_" + std::to_string(std::random_device{}()));
  std::filesystem::create_directories(dir);
  const auto path = dir / "huge.dbc";
  std::ofstream(path) << "VERSION \"\"\n";
  std::filesystem::resize_file(path, kMaxFileBytes + 1);
  try {
    parse_file(path);
    ADD_FAILURE();
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("expected a DBC file of at most 256 MB"),
              std::string::npos)
        << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hil::dbc::test
