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
  // Ticks whose compute took half a period or more: hil-sim too slow for its period,
  // or, where rare, the host taking the CPU away mid-tick.
  std::uint64_t compute_over_half_period = 0;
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
  std::uint64_t saturated_out = 0;     // transmitted measurements (and constants) clamped to
                                       // their signal's range; diagnostics are counted apart
  std::uint64_t timeouts = 0;          // transitions of any input message into timeout
  std::uint32_t inputs_timed_out = 0;  // bit i set: received message i is in timeout now
  // Added by the rt work (after the fields above, which keep their meaning):
  std::uint64_t out_of_range = 0;   // frames with a mapped value outside the DBC's [min, max]
  std::uint64_t ignored = 0;        // known DBC messages that are no input (or remote frames)
  std::uint64_t send_failed = 0;    // Bus::send() results kDropped / kInvalid
  std::uint64_t fault_dropped = 0;  // frames withheld by fault injection (drop, delay overflow)
  // Frames that passed every check but were held back while their E2E counter
  // check resynchronised (first frames, after a timeout or a jump): not faults.
  std::uint64_t sync_held = 0;
  // Diagnostic outputs (SIM_Status: loop latency, state, ...) clamped to their
  // signal's range; a latency above the signal's ceiling is normal on a busy host.
  std::uint64_t saturated_diagnostics = 0;
  // Rejected frames, all causes (what SIM_Status.RxRejected counts).
  std::uint64_t rejected() const {
    return unknown_id + wrong_length + checksum_errors + counter_errors + non_finite + out_of_range;
  }
};

// SIM_Status.SimState, as the DBC's value table has it.
enum class SimState : std::uint8_t {
  kInit = 0,
  kRunning = 1,
  kPaused = 2,
  kFault = 3,
  kEcuTimeout = 4,
};

inline constexpr std::size_t kMaxInputMessages = 32;  // one bit each in inputs_timed_out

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
  // Added by the rt work:
  SimState sim_state = SimState::kInit;
  std::uint32_t input_count = 0;  // entries of hil.yaml's inputs
  // Age of each input's last valid frame in simulated time; -1: none yet.
  std::array<std::int64_t, kMaxInputMessages> input_age_ns{};
  std::uint64_t commands_applied = 0;
  std::uint64_t commands_rejected = 0;  // unknown message, or a fault the message cannot carry
  std::uint64_t model_rejected_steps = 0;
  std::uint64_t frames_mirror_dropped = 0;  // HIL_CAN frame ring full
};

}  // namespace hil::rt
