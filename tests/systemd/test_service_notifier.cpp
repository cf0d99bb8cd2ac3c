// hil-sim's side of the systemd service contract (ServiceNotifier), against a
// notification socket of our own. The reference is the protocol, not our code:
// sd_notify(3): READY=1, STOPPING=1, STATUS=..., WATCHDOG=1, one datagram each, to
// the AF_UNIX socket named by NOTIFY_SOCKET; sd_watchdog_enabled(3): the watchdog is
// on when WATCHDOG_USEC is set (microseconds) and WATCHDOG_PID, if set, is our PID;
// the daemon should ping at half that interval. Time is handed in, so no clock is read.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <chrono>
#include <string>

#include "notify_socket.hpp"
#include "service_notifier.hpp"

namespace hil::systemd::testing {
namespace {

using std::chrono::milliseconds;
using std::chrono::steady_clock;

constexpr milliseconds kWatchdog{2000};  // WatchdogSec=2s, as in our units

class ServiceNotifierTest : public ::testing::Test {
 protected:
  void SetUp() override {
    setenv("NOTIFY_SOCKET", socket_.path().c_str(), 1);
    setenv("WATCHDOG_USEC", std::to_string(kWatchdog.count() * 1000).c_str(), 1);
    setenv("WATCHDOG_PID", std::to_string(getpid()).c_str(), 1);
  }
  void TearDown() override {
    unsetenv("NOTIFY_SOCKET");
    unsetenv("WATCHDOG_USEC");
    unsetenv("WATCHDOG_PID");
  }
  // Calls keep_alive every `step` for `span`, the tick advancing if `advancing`;
  // returns the times (offsets from `start`) at which a WATCHDOG=1 datagram came.
  std::vector<milliseconds> run(sim::ServiceNotifier& notifier, steady_clock::time_point start,
                                milliseconds span, bool advancing, std::uint64_t& tick) {
    std::vector<milliseconds> pings;
    const milliseconds step{10};
    for (milliseconds t{0}; t < span; t += step) {
      if (advancing) ++tick;
      notifier.keep_alive(tick, start + t);
      for (const Notification& n : socket_.drain()) {
        EXPECT_EQ(n.text, "WATCHDOG=1");
        pings.push_back(t);
      }
    }
    return pings;
  }
  NotifySocket socket_;
};

TEST_F(ServiceNotifierTest, SendsReadyStatusAndStoppingAsSingleDatagrams) {
  sim::ServiceNotifier notifier;
  notifier.ready();
  notifier.status("tick 42, misses 0");
  notifier.stopping();
  const std::vector<Notification> all = socket_.drain();
  ASSERT_EQ(all.size(), 3U);
  EXPECT_EQ(all[0].text, "READY=1");
  EXPECT_EQ(all[1].text, "STATUS=tick 42, misses 0");
  EXPECT_EQ(all[2].text, "STOPPING=1");
}

TEST_F(ServiceNotifierTest, PingsAtAboutHalfTheWatchdogIntervalWhileTheLoopAdvances) {
  sim::ServiceNotifier notifier;
  std::uint64_t tick = 0;
  const steady_clock::time_point start = steady_clock::now();
  const milliseconds span{20'000};
  const std::vector<milliseconds> pings = run(notifier, start, span, true, tick);
  // Half of 2 s: 20 pings in 20 s (the first at once).
  ASSERT_GE(pings.size(), 19U);
  ASSERT_LE(pings.size(), 21U);
  EXPECT_EQ(pings.front(), milliseconds{0});
  for (std::size_t i = 1; i < pings.size(); ++i) {
    const milliseconds gap = pings[i] - pings[i - 1];
    EXPECT_GE(gap, kWatchdog / 2) << "ping " << i;          // not flooding the manager
    EXPECT_LT(gap, kWatchdog / 2 + milliseconds{20}) << i;  // well inside WatchdogSec
  }
}

TEST_F(ServiceNotifierTest, StopsPingingWhileTheTickStandsAndResumesWhenItMoves) {
  sim::ServiceNotifier notifier;
  std::uint64_t tick = 0;
  const steady_clock::time_point start = steady_clock::now();
  ASSERT_FALSE(run(notifier, start, milliseconds{3000}, true, tick).empty());
  // A stuck loop. One more ping may come within half an interval: it reports ticks
  // made before the loop stuck. After that none for three full watchdog intervals, so
  // systemd (which acts after one interval without a ping) restarts the service.
  const std::vector<milliseconds> stuck =
      run(notifier, start + milliseconds{3000}, 3 * kWatchdog, false, tick);
  ASSERT_LE(stuck.size(), 1U);
  for (const milliseconds t : stuck) EXPECT_LT(t, kWatchdog / 2);
  const std::vector<milliseconds> resumed =
      run(notifier, start + milliseconds{3000} + 3 * kWatchdog, milliseconds{100}, true, tick);
  ASSERT_EQ(resumed.size(), 1U);
  EXPECT_LE(resumed.front(), milliseconds{10});
}

TEST_F(ServiceNotifierTest, NoWatchdogPingsWhenTheWatchdogBelongsToAnotherProcess) {
  setenv("WATCHDOG_PID", std::to_string(getpid() + 1).c_str(), 1);
  sim::ServiceNotifier notifier;
  std::uint64_t tick = 0;
  EXPECT_TRUE(run(notifier, steady_clock::now(), milliseconds{5000}, true, tick).empty());
}

TEST_F(ServiceNotifierTest, NoWatchdogPingsWithoutWatchdogUsecButReadyStillGoes) {
  unsetenv("WATCHDOG_USEC");
  unsetenv("WATCHDOG_PID");
  sim::ServiceNotifier notifier;
  std::uint64_t tick = 0;
  EXPECT_TRUE(run(notifier, steady_clock::now(), milliseconds{5000}, true, tick).empty());
  notifier.ready();
  const std::vector<Notification> all = socket_.drain();
  ASSERT_EQ(all.size(), 1U);
  EXPECT_EQ(all[0].text, "READY=1");
}

}  // namespace
}  // namespace hil::systemd::testing
