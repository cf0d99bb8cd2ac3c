#include "log_file.hpp"

#include <fcntl.h>
#include <lcm/lcm.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace hil::log {
namespace {

std::uint64_t read_be(const std::uint8_t* p, int bytes) {
  std::uint64_t value = 0;
  for (int i = 0; i < bytes; ++i) value = (value << 8) | p[i];
  return value;
}

struct EventHeader {
  std::uint32_t sync;
  std::int64_t event_number;
  std::int64_t timestamp_us;
  std::int32_t channel_length;
  std::int32_t data_length;
};

EventHeader parse_header(const std::uint8_t* p) {
  return {static_cast<std::uint32_t>(read_be(p, 4)), static_cast<std::int64_t>(read_be(p + 4, 8)),
          static_cast<std::int64_t>(read_be(p + 12, 8)),
          static_cast<std::int32_t>(static_cast<std::uint32_t>(read_be(p + 20, 4))),
          static_cast<std::int32_t>(static_cast<std::uint32_t>(read_be(p + 24, 4)))};
}

std::string runtime_error_text(const std::string& what, const std::string& path) {
  return what + " '" + path + "': " + std::strerror(errno);
}

}  // namespace

LogFile::LogFile(const std::string& path) : path_(path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error(runtime_error_text("cannot open log", path));
  struct stat info {};
  if (::fstat(fd, &info) != 0) {
    const std::string text = runtime_error_text("cannot stat log", path);
    ::close(fd);
    throw std::runtime_error(text);
  }
  size_ = static_cast<std::uint64_t>(info.st_size);
  if (size_ > 0) {
    void* mapped = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, fd, 0);
    if (mapped == MAP_FAILED) {
      const std::string text = runtime_error_text("cannot map log", path);
      ::close(fd);
      throw std::runtime_error(text);
    }
    bytes_ = static_cast<const std::uint8_t*>(mapped);
  }
  ::close(fd);
}

LogFile::~LogFile() {
  if (bytes_ != nullptr) ::munmap(const_cast<std::uint8_t*>(bytes_), size_);
}

void LogFile::rewind() {
  position_ = 0;
  valid_events_ = 0;
  last_event_number_ = -1;
  damage_.clear();
}

// Whether a complete, self-consistent event starts at offset; why not otherwise.
bool LogFile::plausible_event_at(std::uint64_t offset, std::string* why) const {
  const std::uint64_t remaining = size_ - offset;
  if (remaining < kEventHeaderSize) {
    if (why)
      *why = "truncated event header (" + std::to_string(remaining) + " of " +
             std::to_string(kEventHeaderSize) + " bytes)";
    return false;
  }
  const EventHeader header = parse_header(bytes_ + offset);
  if (header.sync != kLogSyncWord) {
    if (why) *why = "no sync word";
    return false;
  }
  if (header.channel_length <= 0 || header.channel_length > LCM_MAX_CHANNEL_NAME_LENGTH) {
    if (why) *why = "invalid channel length " + std::to_string(header.channel_length);
    return false;
  }
  if (header.data_length < 0) {
    if (why) *why = "invalid data length " + std::to_string(header.data_length);
    return false;
  }
  const std::uint64_t body = static_cast<std::uint64_t>(header.channel_length) +
                             static_cast<std::uint64_t>(header.data_length);
  if (body > remaining - kEventHeaderSize) {
    if (why)
      *why = "event claims " + std::to_string(body) + " bytes of channel and data, " +
             std::to_string(remaining - kEventHeaderSize) + " remain in the file";
    return false;
  }
  const std::uint8_t* channel = bytes_ + offset + kEventHeaderSize;
  for (std::int32_t i = 0; i < header.channel_length; ++i) {
    if (channel[i] < 0x21 || channel[i] > 0x7E) {
      if (why) *why = "channel name is not printable ASCII";
      return false;
    }
  }
  return true;
}

std::uint64_t LogFile::find_sync(std::uint64_t from, std::uint64_t limit) const {
  std::uint64_t i = from;
  while (i + 4 <= limit) {
    const void* hit = std::memchr(bytes_ + i, kLogSyncWord >> 24, limit - 3 - i);
    if (hit == nullptr) break;
    i = static_cast<std::uint64_t>(static_cast<const std::uint8_t*>(hit) - bytes_);
    if (read_be(bytes_ + i, 4) == kLogSyncWord) return i;
    ++i;
  }
  return limit;
}

// A data length corrupted to a larger value swallows the events after it. The
// event that should follow (number + 1) starting inside the data gives it away.
std::uint64_t LogFile::next_event_inside(std::uint64_t from, std::uint64_t end,
                                         std::int64_t event_number) const {
  for (std::uint64_t at = find_sync(from, end); at < end; at = find_sync(at + 1, end)) {
    if (plausible_event_at(at, nullptr) &&
        parse_header(bytes_ + at).event_number == event_number + 1) {
      return at;
    }
  }
  return end;
}

void LogFile::add_damage(std::uint64_t offset, std::uint64_t length, std::string what) {
  damage_.push_back({offset, length, last_event_number_, valid_events_, std::move(what)});
}

bool LogFile::next(LogEvent& event) {
  while (position_ < size_) {
    std::string why;
    if (!plausible_event_at(position_, &why)) {
      // Skip to the next sync word that starts a plausible event; everything in
      // between is one damaged region, described by what was wrong at its start.
      std::uint64_t resume = find_sync(position_ + 1, size_);
      while (resume < size_ && !plausible_event_at(resume, nullptr)) {
        resume = find_sync(resume + 1, size_);
      }
      const bool at_end = resume >= size_;
      add_damage(position_, resume - position_,
                 why + (at_end ? "; nothing valid after it (truncated or corrupted end)"
                               : "; resynced at offset " + std::to_string(resume)));
      position_ = resume;
      continue;
    }
    const EventHeader header = parse_header(bytes_ + position_);
    const std::uint8_t* channel = bytes_ + position_ + kEventHeaderSize;
    const auto channel_length = static_cast<std::size_t>(header.channel_length);
    const auto data_length = static_cast<std::size_t>(header.data_length);
    const std::uint64_t data_start = position_ + kEventHeaderSize + channel_length;
    const std::uint64_t end = data_start + data_length;
    const std::uint64_t swallowed = next_event_inside(data_start, end, header.event_number);
    if (swallowed < end) {
      add_damage(position_, swallowed - position_,
                 "event " + std::to_string(header.event_number) + " claims " +
                     std::to_string(data_length) + " data bytes but event " +
                     std::to_string(header.event_number + 1) + " starts at offset " +
                     std::to_string(swallowed) + " (corrupted data length)");
      position_ = swallowed;
      continue;
    }
    event.event_number = header.event_number;
    event.timestamp_us = header.timestamp_us;
    event.channel = std::string_view(reinterpret_cast<const char*>(channel), channel_length);
    event.data = std::span<const std::uint8_t>(channel + channel_length, data_length);
    event.offset = position_;
    event.index = valid_events_++;
    last_event_number_ = header.event_number;
    position_ = end;
    return true;
  }
  return false;
}

}  // namespace hil::log
