#pragma once
// What the real-time loop hands to the non-real-time monitor each tick, by value
// through a wait-free triple buffer. Plain data, fixed size: copying it allocates nothing.
#include <array>
#include <cstdint>

#include "hil/can/bus.hpp"
#include "hil/model/vehicle_model.hpp"

namespace hil::rt {

// Wake-up latency histogram with 1 us bins, as cyclictest -h reports it; the
// last bin counts everything at or above it (overflow).
inline constexpr std::size_t kLatencyBins = 1000;

struct LoopStats {
  std::uint64_t ticks = 0;         // ticks executed
  std::uint64_t missed_ticks = 0;  // deadlines skipped because a tick woke too late
  std::uint64_t consecutive_misses = 0;
  bool fault = false;  // consecutive misses reached the configured limit
  std::int64_t latency_min_ns = 0;
  std::int64_t latency_max_ns = 0;
  std::int64_t latency_last_ns = 0;
  std::int64_t compute_last_ns = 0;
  std::int64_t compute_max_ns = 0;
  std::array<std::uint32_t, kLatencyBins> latency_histogram_us{};
};

struct RxStats {
  std::uint64_t frames_in = 0;
  std::uint64_t frames_out = 0;
  std::uint64_t unknown_id = 0;
  std::uint64_t wrong_length = 0;
  std::uint64_t checksum_errors = 0;
  std::uint64_t counter_errors = 0;
  std::uint64_t non_finite = 0;        // decoded values that were NaN/inf (float signals)
  std::uint64_t saturated_out = 0;     // transmitted values clamped to the signal range
  std::uint64_t timeouts = 0;          // transitions of any input message into timeout
  std::uint32_t inputs_timed_out = 0;  // bit i set: received message i is in timeout now
};

struct Snapshot {
  std::uint64_t tick = 0;
  double sim_time_s = 0.0;
  std::int64_t wall_time_ns = 0;     // CLOCK_REALTIME at the tick
  std::int64_t monotonic_ns = 0;     // CLOCK_MONOTONIC deadline of the tick
  model::VehicleInputs received{};   // as last decoded from the ECU's frames
  model::VehicleInputs commanded{};  // as given to the model (after timeout fallback);
                                     // outputs.wheel[i] has what it applied after limits
  model::VehicleOutputs outputs{};
  LoopStats loop{};
  RxStats rx{};
  can::BusState bus_state = can::BusState::kUp;
  can::BusCounters bus{};
  bool paused = false;
};

}  // namespace hil::rt
