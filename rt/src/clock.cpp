#include "hil/rt/clock.hpp"

#include <cerrno>
#include <ctime>

namespace hil::rt {
namespace {

std::int64_t read_clock(clockid_t id) {
  timespec ts{};
  clock_gettime(id, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

}  // namespace

std::int64_t MonotonicClock::now_ns() { return read_clock(CLOCK_MONOTONIC); }

std::int64_t MonotonicClock::wall_ns() { return read_clock(CLOCK_REALTIME); }

void MonotonicClock::sleep_until(std::int64_t deadline_ns) {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(deadline_ns / 1'000'000'000);
  ts.tv_nsec = static_cast<long>(deadline_ns % 1'000'000'000);
  // A signal must not shorten the period: retry with the same absolute deadline.
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

void SimulatedClock::sleep_until(std::int64_t deadline_ns) {
  // Like the kernel: a deadline already past returns at once, without wake-up latency.
  if (deadline_ns > now_) now_ = deadline_ns + wake_latency_;
  now_ += pending_stall_;
  pending_stall_ = 0;
}

}  // namespace hil::rt
