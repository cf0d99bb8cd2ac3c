#pragma once
// sd_notify for systemd (Type=notify): READY once the loop runs, WATCHDOG only
// while the loop advances, STATUS lines, STOPPING. A no-op outside systemd.
#include <chrono>
#include <cstdint>
#include <string>

namespace hil::sim {

class ServiceNotifier {
 public:
  ServiceNotifier();
  void ready();
  void stopping();
  void status(const std::string& text);
  // Call often; pings the watchdog at half its interval, and only if `tick`
  // has moved since the last ping (a stuck loop lets systemd restart us).
  void keep_alive(std::uint64_t tick, std::chrono::steady_clock::time_point now);

 private:
  bool watchdog_ = false;
  std::chrono::microseconds interval_{0};
  std::chrono::steady_clock::time_point last_ping_{};
  std::uint64_t last_tick_ = 0;
  bool have_tick_ = false;
};

}  // namespace hil::sim
