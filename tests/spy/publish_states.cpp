// Publishes HIL_STATE every tick and HIL_STATS once a second of loop time through
// hil-sim's own LcmPublisher, paced in real time like the simulator's monitor, so
// that the spy test can record a run with lcm-logger without a CAN interface.
// Usage: publish_states URL SECONDS PERIOD_MS
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

#include "hil/monitor/lcm_publisher.hpp"
#include "test_snapshots.hpp"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: publish_states URL SECONDS PERIOD_MS\n");
    return 2;
  }
  const double duration_s = std::atof(argv[2]);
  const int period_ms = std::atoi(argv[3]);
  if (!(duration_s > 0.0) || period_ms <= 0) {
    std::fprintf(stderr, "publish_states: SECONDS and PERIOD_MS must be positive\n");
    return 2;
  }
  hil::monitor::PublisherConfig config;
  config.url = argv[1];
  config.loop_period_s = period_ms * 1e-3;
  hil::monitor::LcmPublisher publisher(config, [](const hil::rt::Command&) { return true; });
  if (!publisher.lcm_available()) return 1;

  const auto period = std::chrono::milliseconds(period_ms);
  const auto ticks = static_cast<std::uint64_t>(duration_s * 1000.0 / period_ms);
  auto next = std::chrono::steady_clock::now();
  for (std::uint64_t tick = 0; tick < ticks; ++tick) {
    publisher.publish(hil::test::make_snapshot(tick, period_ms * 1'000'000LL));
    next += period;
    std::this_thread::sleep_until(next);
  }
  const auto& counters = publisher.counters();
  std::printf("publish_states: %llu states, %llu publish errors\n",
              static_cast<unsigned long long>(counters.states_published),
              static_cast<unsigned long long>(counters.publish_errors));
  return counters.publish_errors == 0 ? 0 : 1;
}
