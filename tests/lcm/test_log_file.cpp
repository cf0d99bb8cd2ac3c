// The log reader against files written by LCM's own eventlog writer, intact and
// damaged in the ways a crash, a full disk or a bad copy damages them. Offsets
// come from the documented format: 28 header bytes + channel + data per event.
#include <gtest/gtest.h>
#include <lcm/eventlog.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "log_file.hpp"

namespace {

struct WrittenEvent {
  std::string channel;
  std::vector<std::uint8_t> data;
  std::int64_t timestamp_us;
  std::uint64_t offset;  // where it starts, by the format
};

class LogFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = (std::filesystem::temp_directory_path() /
             ("hil_log_file_" + std::to_string(::getpid()) + ".lcmlog"))
                .string();
    lcm_eventlog_t* log = lcm_eventlog_create(path_.c_str(), "w");
    ASSERT_NE(log, nullptr);
    std::uint64_t offset = 0;
    for (int i = 0; i < kEvents; ++i) {
      WrittenEvent e;
      e.channel = i % 3 == 0 ? "HIL_STATS" : "HIL_STATE";
      e.data.resize(static_cast<std::size_t>(20 + (i * 7) % 50));
      for (std::size_t b = 0; b < e.data.size(); ++b) {
        e.data[b] = static_cast<std::uint8_t>(i * 31 + static_cast<int>(b));
      }
      e.timestamp_us = 1'700'000'000'000'000 + i * 1000;
      e.offset = offset;
      offset += 28 + e.channel.size() + e.data.size();
      lcm_eventlog_event_t event{};
      event.timestamp = e.timestamp_us;
      event.channellen = static_cast<std::int32_t>(e.channel.size());
      event.datalen = static_cast<std::int32_t>(e.data.size());
      event.channel = e.channel.data();
      event.data = e.data.data();
      ASSERT_EQ(lcm_eventlog_write_event(log, &event), 0);
      written_.push_back(std::move(e));
    }
    lcm_eventlog_destroy(log);
    ASSERT_EQ(std::filesystem::file_size(path_), offset);
  }
  void TearDown() override { std::filesystem::remove(path_); }

  std::uint64_t size_of(int i) const {
    return 28 + written_[static_cast<std::size_t>(i)].channel.size() +
           written_[static_cast<std::size_t>(i)].data.size();
  }
  std::uint64_t offset_of(int i) const { return written_[static_cast<std::size_t>(i)].offset; }

  void overwrite(std::uint64_t offset, const std::vector<std::uint8_t>& bytes) const {
    std::fstream file(path_, std::ios::in | std::ios::out | std::ios::binary);
    file.seekp(static_cast<std::streamoff>(offset));
    file.write(reinterpret_cast<const char*>(bytes.data()),
               static_cast<std::streamsize>(bytes.size()));
  }

  // Event numbers of everything the reader returns, each checked against what was written.
  std::vector<std::int64_t> read_all(hil::log::LogFile& log) const {
    std::vector<std::int64_t> numbers;
    hil::log::LogEvent event;
    while (log.next(event)) {
      numbers.push_back(event.event_number);
      if (event.event_number < 0 || event.event_number >= kEvents) continue;
      const WrittenEvent& w = written_[static_cast<std::size_t>(event.event_number)];
      EXPECT_EQ(event.channel, w.channel);
      EXPECT_EQ(event.timestamp_us, w.timestamp_us);
      EXPECT_EQ(event.offset, w.offset);
      EXPECT_TRUE(std::equal(event.data.begin(), event.data.end(), w.data.begin(), w.data.end()))
          << "event " << event.event_number;
    }
    return numbers;
  }

  static std::vector<std::int64_t> all_but(int missing) {
    std::vector<std::int64_t> numbers;
    for (int i = 0; i < kEvents; ++i) {
      if (i != missing) numbers.push_back(i);
    }
    return numbers;
  }

  static constexpr int kEvents = 50;
  std::string path_;
  std::vector<WrittenEvent> written_;
};

}  // namespace

TEST_F(LogFileTest, IntactLogReadsEveryEventAsLcmWroteIt) {
  hil::log::LogFile log(path_);
  EXPECT_EQ(read_all(log), all_but(-1));
  EXPECT_TRUE(log.damage().empty());

  // LCM's own reader agrees on the intact file.
  lcm_eventlog_t* reference = lcm_eventlog_create(path_.c_str(), "r");
  ASSERT_NE(reference, nullptr);
  int count = 0;
  while (lcm_eventlog_event_t* event = lcm_eventlog_read_next_event(reference)) {
    EXPECT_EQ(event->eventnum, count);
    EXPECT_EQ(std::string(event->channel), written_[static_cast<std::size_t>(count)].channel);
    lcm_eventlog_free_event(event);
    ++count;
  }
  lcm_eventlog_destroy(reference);
  EXPECT_EQ(count, kEvents);
}

TEST_F(LogFileTest, TruncatedInTheLastHeaderReportsWhere) {
  std::filesystem::resize_file(path_, offset_of(kEvents - 1) + 10);
  hil::log::LogFile log(path_);
  EXPECT_EQ(read_all(log), all_but(kEvents - 1));
  ASSERT_EQ(log.damage().size(), 1u);
  const hil::log::LogDamage& d = log.damage()[0];
  EXPECT_EQ(d.offset, offset_of(kEvents - 1));
  EXPECT_EQ(d.length, 10u);
  EXPECT_EQ(d.after_event, kEvents - 2);
  EXPECT_EQ(d.after_index, static_cast<std::uint64_t>(kEvents - 1));
  EXPECT_NE(d.what.find("truncated"), std::string::npos) << d.what;
}

TEST_F(LogFileTest, TruncatedInTheLastPayloadReportsWhere) {
  const std::uint64_t cut = offset_of(kEvents - 1) + size_of(kEvents - 1) - 3;
  std::filesystem::resize_file(path_, cut);
  hil::log::LogFile log(path_);
  EXPECT_EQ(read_all(log), all_but(kEvents - 1));
  ASSERT_EQ(log.damage().size(), 1u);
  EXPECT_EQ(log.damage()[0].offset, offset_of(kEvents - 1));
  EXPECT_EQ(log.damage()[0].length, size_of(kEvents - 1) - 3);
  EXPECT_NE(log.damage()[0].what.find("remain"), std::string::npos) << log.damage()[0].what;
}

TEST_F(LogFileTest, CorruptedSyncWordSkipsThatEventOnly) {
  overwrite(offset_of(20), {0x00, 0x11, 0x22, 0x33});
  hil::log::LogFile log(path_);
  EXPECT_EQ(read_all(log), all_but(20));
  ASSERT_EQ(log.damage().size(), 1u);
  EXPECT_EQ(log.damage()[0].offset, offset_of(20));
  EXPECT_EQ(log.damage()[0].length, size_of(20));
  EXPECT_EQ(log.damage()[0].after_event, 19);
}

TEST_F(LogFileTest, CorruptedChannelLengthSkipsThatEventOnly) {
  overwrite(offset_of(20) + 20, {0x7F, 0xFF, 0xFF, 0xFF});
  hil::log::LogFile log(path_);
  EXPECT_EQ(read_all(log), all_but(20));
  ASSERT_EQ(log.damage().size(), 1u);
  EXPECT_EQ(log.damage()[0].offset, offset_of(20));
  EXPECT_EQ(log.damage()[0].length, size_of(20));
  EXPECT_NE(log.damage()[0].what.find("channel length"), std::string::npos);
}

TEST_F(LogFileTest, DataLengthCorruptedLargerDoesNotSwallowTheEventsAfterIt) {
  // Claims 1000 more bytes than it has: still inside the file, so only the next
  // event's header found inside the claimed data tells.
  const std::uint32_t claimed = static_cast<std::uint32_t>(written_[20].data.size() + 1000);
  overwrite(offset_of(20) + 24, {0, 0, static_cast<std::uint8_t>(claimed >> 8),
                                 static_cast<std::uint8_t>(claimed & 0xFF)});
  hil::log::LogFile log(path_);
  EXPECT_EQ(read_all(log), all_but(20));
  ASSERT_EQ(log.damage().size(), 1u);
  EXPECT_EQ(log.damage()[0].offset, offset_of(20));
  EXPECT_EQ(log.damage()[0].length, size_of(20));
  EXPECT_NE(log.damage()[0].what.find("corrupted data length"), std::string::npos);
}

TEST_F(LogFileTest, GarbageBetweenEventsIsReportedAndSkipped) {
  // Rewrite the file with 13 foreign bytes between events 10 and 11.
  std::ifstream in(path_, std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  const std::vector<char> garbage(13, static_cast<char>(0xED));  // even sync-word bytes
  bytes.insert(bytes.begin() + static_cast<std::ptrdiff_t>(offset_of(11)), garbage.begin(),
               garbage.end());
  std::ofstream(path_, std::ios::binary | std::ios::trunc)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));

  hil::log::LogFile log(path_);
  hil::log::LogEvent event;
  int count = 0;
  while (log.next(event)) {
    EXPECT_EQ(event.event_number, count);
    ++count;
  }
  EXPECT_EQ(count, kEvents);
  ASSERT_EQ(log.damage().size(), 1u);
  EXPECT_EQ(log.damage()[0].offset, offset_of(11));
  EXPECT_EQ(log.damage()[0].length, 13u);
  EXPECT_EQ(log.damage()[0].after_event, 10);
}

TEST_F(LogFileTest, EmptyFileHasNoEventsAndNoDamage) {
  std::filesystem::resize_file(path_, 0);
  hil::log::LogFile log(path_);
  hil::log::LogEvent event;
  EXPECT_FALSE(log.next(event));
  EXPECT_TRUE(log.damage().empty());
}

TEST(LogFile, MissingFileThrowsNamingIt) {
  try {
    hil::log::LogFile log("/nonexistent/run.lcmlog");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/run.lcmlog"), std::string::npos);
  }
}
