#include "silence_tracker.hpp"

namespace hil::ecu {

std::int32_t SilenceRecord::reaction_ticks() const noexcept {
  if (timed_out_tick < 0 || last_accepted_tick < 0) return -1;
  constexpr std::int32_t kTickCounterModulus = 65536;  // SIM_Status.TickCounter: 16 bits
  return (timed_out_tick - last_accepted_tick + kTickCounterModulus) % kTickCounterModulus;
}

double SilenceRecord::detect_ms() const noexcept {
  if (last_frame_before_ns < 0 || timed_out_seen_ns < 0) return -1.0;
  return static_cast<double>(timed_out_seen_ns - last_frame_before_ns) * 1e-6;
}

SilenceTracker::SilenceTracker(std::size_t capacity) : capacity_(capacity) {
  records_.reserve(capacity);
}

void SilenceTracker::start(std::int64_t now_ns, std::int64_t last_frame_ns,
                           std::uint8_t last_counter) {
  if (records_.size() >= capacity_) return;
  SilenceRecord record;
  record.started_ns = now_ns;
  record.last_frame_before_ns = last_frame_ns;
  record.last_counter = last_counter;
  records_.push_back(record);
}

void SilenceTracker::update(const EcuLink& link) {
  const bool torque_timed_out = (link.feedback().inputs_timed_out & 1U) != 0;
  for (SilenceRecord& silence : records_) {
    if (silence.timed_out_seen_ns < 0) {
      for (const TimeoutEdge& edge : link.timeout_edges()) {
        if (edge.at_ns >= silence.started_ns && (edge.inputs_timed_out & 1U) != 0) {
          silence.timed_out_seen_ns = edge.at_ns;
          silence.timed_out_tick = edge.tick;
          silence.last_accepted_tick = link.echo_first_tick(silence.last_counter);
          break;
        }
      }
    } else if (silence.recovered_seen_ns < 0 && !torque_timed_out) {
      silence.recovered_seen_ns = link.feedback().status_ns;
    }
  }
}

}  // namespace hil::ecu
