#include "service_notifier.hpp"

#ifdef HIL_HAVE_SYSTEMD
#include <systemd/sd-daemon.h>
#endif

namespace hil::sim {
namespace {

void notify(const std::string& state) {
#ifdef HIL_HAVE_SYSTEMD
  sd_notify(0, state.c_str());
#else
  (void)state;
#endif
}

}  // namespace

ServiceNotifier::ServiceNotifier() {
#ifdef HIL_HAVE_SYSTEMD
  std::uint64_t usec = 0;
  if (sd_watchdog_enabled(0, &usec) > 0 && usec > 0) {
    watchdog_ = true;
    interval_ = std::chrono::microseconds(usec / 2);
  }
#endif
}

void ServiceNotifier::ready() { notify("READY=1"); }

void ServiceNotifier::stopping() { notify("STOPPING=1"); }

void ServiceNotifier::status(const std::string& text) { notify("STATUS=" + text); }

void ServiceNotifier::keep_alive(std::uint64_t tick, std::chrono::steady_clock::time_point now) {
  if (!watchdog_ || now - last_ping_ < interval_) return;
  if (have_tick_ && tick == last_tick_) return;  // the loop is not advancing: no ping
  have_tick_ = true;
  last_tick_ = tick;
  last_ping_ = now;
  notify("WATCHDOG=1");
}

}  // namespace hil::sim
