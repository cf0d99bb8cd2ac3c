#pragma once
// A careful reader of LCM log files (the format lcm-logger writes). Unlike
// lcm_eventlog_read_next_event() it does not stop at the first bad header and it
// says where the damage is: every event is checked (sync word, channel name,
// lengths within the file) and after damage it resyncs at the next sync word
// that starts a plausible event.
//
// Format, per event, big-endian: sync word 0xEDA1DA01, int64 event number,
// int64 timestamp (us since the epoch), int32 channel length, int32 data length,
// channel (not terminated), data.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace hil::log {

inline constexpr std::uint32_t kLogSyncWord = 0xEDA1DA01;
inline constexpr std::size_t kEventHeaderSize = 4 + 8 + 8 + 4 + 4;

struct LogEvent {
  std::int64_t event_number = 0;
  std::int64_t timestamp_us = 0;
  std::string_view channel;
  std::span<const std::uint8_t> data;
  std::uint64_t offset = 0;  // byte offset of its sync word
  std::uint64_t index = 0;   // 0-based position among the valid events
};

// A region of the file that holds no valid event.
struct LogDamage {
  std::uint64_t offset = 0;       // first byte of the region
  std::uint64_t length = 0;       // bytes skipped
  std::int64_t after_event = -1;  // event number of the last valid event before it, -1 none
  std::uint64_t after_index = 0;  // how many valid events precede it
  std::string what;
};

class LogFile {
 public:
  // Throws std::runtime_error naming the path when it cannot be opened or mapped.
  explicit LogFile(const std::string& path);
  ~LogFile();
  LogFile(const LogFile&) = delete;
  LogFile& operator=(const LogFile&) = delete;

  // The next valid event; false at the end of the file. The views stay valid for
  // the lifetime of the LogFile.
  bool next(LogEvent& event);
  void rewind();

  const std::vector<LogDamage>& damage() const { return damage_; }
  std::uint64_t size() const { return size_; }
  const std::string& path() const { return path_; }

 private:
  bool plausible_event_at(std::uint64_t offset, std::string* why) const;
  std::uint64_t find_sync(std::uint64_t from, std::uint64_t limit) const;
  std::uint64_t next_event_inside(std::uint64_t from, std::uint64_t end,
                                  std::int64_t event_number) const;
  void add_damage(std::uint64_t offset, std::uint64_t length, std::string what);

  std::string path_;
  const std::uint8_t* bytes_ = nullptr;
  std::uint64_t size_ = 0;
  std::uint64_t position_ = 0;
  std::uint64_t valid_events_ = 0;
  std::int64_t last_event_number_ = -1;
  std::vector<LogDamage> damage_;
};

}  // namespace hil::log
