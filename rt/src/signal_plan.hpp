#pragma once
// Private: hil.yaml compiled against the DBC into what the engine runs every
// tick: per message its codec, E2E state, mapped signals with their unit factors,
// buffers, schedule and fault state, plus a preindexed ID table. Built (and every
// check made) at start-up; nothing here allocates afterwards.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "delay_line.hpp"
#include "gaussian_noise.hpp"
#include "hil/can/frame.hpp"
#include "hil/dbc/codec.hpp"
#include "hil/dbc/database.hpp"
#include "hil/dbc/e2e.hpp"
#include "hil/rt/sim_config.hpp"
#include "signal_catalog.hpp"

namespace hil::rt {

struct RxSignal {
  std::size_t index = 0;  // in the codec's signal list
  InputTarget target = InputTarget::kDriveFL;
  double to_si = 1.0;
  double minimum = 0.0;  // DBC range, physical; a value outside rejects the frame
  double maximum = 0.0;
  bool range_checked = false;  // false when the DBC gives no range ([0|0])
};

struct RxMessage {
  const dbc::Message* message = nullptr;
  std::unique_ptr<dbc::MessageCodec> codec;  // by pointer: E2eReceiver keeps its address
  std::unique_ptr<dbc::E2eReceiver> e2e;
  std::optional<std::size_t> counter_index;
  std::vector<RxSignal> signals;
  std::int64_t timeout_ns = 0;
  std::vector<double> phys;
  std::vector<std::uint8_t> valid;
  // Run-time state.
  bool timed_out = true;  // no valid frame yet counts as timed out (safe values)
  bool ever_valid = false;
  std::int64_t last_valid_ns = 0;  // simulated time of the last accepted frame
  std::uint64_t last_counter = 0;  // counter of the last accepted frame
};

struct TxSignal {
  std::size_t index = 0;
  OutputSource source = OutputSource::kVehicleSpeed;
  Encoding encoding = Encoding::kSaturate;
  OutputKind kind = OutputKind::kMeasurement;
  double from_si = 1.0;       // SI -> signal unit
  std::uint64_t modulus = 0;  // kWrap: 2^length
  std::size_t echo_rx = 0;    // kEchoCounter: index into rx
  SensorRealism realism;
  GaussianNoise noise;
  DelayLine delay;
  double delayed_value = 0.0;  // this tick's output of the delay line
};

// Frames held back by a delay fault, oldest first.
struct DelayedFrames {
  std::vector<can::Frame> frames;
  std::vector<std::int64_t> due_ns;
  std::size_t head = 0;
  std::size_t count = 0;
};

struct TxFaults {
  std::uint32_t drop = 0;  // frames still to drop
  bool drop_forever = false;
  std::uint32_t hold = 0;
  bool hold_forever = false;
  std::uint32_t corrupt = 0;
  bool corrupt_forever = false;
  std::int64_t delay_ns = 0;  // 0: no delay
  DelayedFrames delayed;
};

struct TxMessage {
  const dbc::Message* message = nullptr;
  std::unique_ptr<dbc::MessageCodec> codec;
  std::unique_ptr<dbc::E2eTransmitter> e2e;
  bool has_counter = false;
  bool has_checksum = false;
  std::vector<TxSignal> signals;
  std::vector<double> start_phys;  // GenSigStartValue (raw, or 0) in physical units
  std::vector<double> phys;
  std::vector<std::uint8_t> saturated;  // per codec signal: clamped in the last encode
  std::int64_t cycle_ns = 0;
  std::int64_t next_due_ns = 0;  // simulated time of the next transmission
  bool carries_latency_max = false;
  TxFaults faults;
};

inline constexpr std::int16_t kUnknownId = -1;
inline constexpr std::int16_t kNotAnInput = -2;
inline constexpr std::size_t kDelayedFrameCapacity = 64;

// Which rx message drives each model input channel (steer, drive, brake per wheel).
struct ChannelOwners {
  std::array<std::int16_t, 4> steer{-1, -1, -1, -1};
  std::array<std::int16_t, 4> drive{-1, -1, -1, -1};
  std::array<std::int16_t, 4> brake{-1, -1, -1, -1};
  std::int16_t steer_mode = -1;
};

struct SignalPlan {
  std::vector<RxMessage> rx;
  std::vector<TxMessage> tx;
  ChannelOwners owners;
  std::array<std::int16_t, can::kMaxStandardId + 1> standard_ids{};
  std::vector<std::pair<std::uint32_t, std::int16_t>> extended_ids;  // sorted by id

  std::int16_t lookup(std::uint32_t id, bool extended) const;
};

// Throws ConfigError naming the YAML file and line of the offending entry.
SignalPlan compile_signal_plan(const SimConfig& config, const dbc::Database& database);

}  // namespace hil::rt
