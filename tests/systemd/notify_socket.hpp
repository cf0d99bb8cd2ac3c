#pragma once
// The receiving end of the sd_notify protocol, as systemd's manager holds it: an
// AF_UNIX datagram socket whose path goes into NOTIFY_SOCKET (sd_notify(3)). Each
// datagram is one notification, newline-separated VAR=VALUE assignments.
#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace hil::systemd::testing {

struct Notification {
  std::string text;                               // e.g. "WATCHDOG=1"
  std::chrono::steady_clock::time_point arrived;  // when we read it
};

class NotifySocket {
 public:
  NotifySocket();  // binds a fresh path under TMPDIR; throws on failure
  ~NotifySocket();
  NotifySocket(const NotifySocket&) = delete;
  NotifySocket& operator=(const NotifySocket&) = delete;

  const std::string& path() const { return path_; }
  // The next datagram, waiting at most `limit` (a hang guard, not a timing assertion).
  std::optional<Notification> receive(std::chrono::milliseconds limit);
  // Everything queued now, without waiting.
  std::vector<Notification> drain();
  // Reads until a datagram with exactly the assignment `line` arrives (other datagrams
  // are kept in `seen`); false if `limit` passes first.
  bool wait_for(const std::string& line, std::chrono::milliseconds limit,
                std::vector<Notification>* seen = nullptr);

 private:
  int fd_ = -1;
  std::string path_;
};

// True if datagram `text` carries the assignment `line` (one of its lines).
bool has_assignment(const std::string& text, const std::string& line);

}  // namespace hil::systemd::testing
