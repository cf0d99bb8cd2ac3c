#pragma once
// How hil-sim reacted to each silence of ECU_TorqueCmd that hil-ecu injected, in the
// simulator's own ticks (SIM_Status.TickCounter), so that scheduling delays on the
// ECU's side do not count: from the tick that accepted the last TorqueCmd before the
// silence (SIM_Status.EchoCounter) to the first tick reporting the input in timeout.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "ecu_link.hpp"

namespace hil::ecu {

struct SilenceRecord {
  std::int64_t started_ns = -1;
  std::int64_t last_frame_before_ns = -1;  // this side's send time of the last TorqueCmd
  std::uint8_t last_counter = 0;
  std::int32_t last_accepted_tick = -1;  // tick that accepted the last TorqueCmd before silence
  std::int32_t timed_out_tick = -1;      // first tick reporting the torque input in timeout
  std::int64_t timed_out_seen_ns = -1;
  std::int64_t recovered_seen_ns = -1;

  // Ticks from acceptance to the timeout report, across TickCounter's 16-bit wrap;
  // -1 while either tick is unknown.
  std::int32_t reaction_ticks() const noexcept;
  // Milliseconds on this side from the last frame sent to the report; -1: not seen.
  double detect_ms() const noexcept;
  bool recovered() const noexcept { return recovered_seen_ns >= 0; }
};

class SilenceTracker {
 public:
  explicit SilenceTracker(std::size_t capacity = 256);
  // A silence of the torque command starts now; beyond the capacity it is not recorded.
  void start(std::int64_t now_ns, std::int64_t last_frame_ns, std::uint8_t last_counter);
  // Reads the link's timeout edges, echo ticks and status once per ECU tick.
  void update(const EcuLink& link);
  const std::vector<SilenceRecord>& records() const noexcept { return records_; }

 private:
  std::size_t capacity_;
  std::vector<SilenceRecord> records_;
};

}  // namespace hil::ecu
