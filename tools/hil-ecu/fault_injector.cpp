#include "fault_injector.hpp"

#include <stdexcept>

namespace hil::ecu {

FaultInjector::FaultInjector(std::vector<std::string> message_names)
    : names_(std::move(message_names)), state_(names_.size()) {}

std::vector<std::size_t> FaultInjector::targets(const std::string& name) const {
  std::vector<std::size_t> result;
  for (std::size_t m = 0; m < names_.size(); ++m) {
    if (name == "all" || names_[m] == name) result.push_back(m);
  }
  if (result.empty()) {
    std::string known;
    for (const auto& n : names_) known += " " + n;
    throw std::invalid_argument("fault message '" + name + "': expected all or one of" + known);
  }
  return result;
}

void FaultInjector::start(const Fault& fault, std::int64_t now_ms) {
  if (fault.kind == FaultKind::kUnknownIdBurst) {
    burst_left_ += fault.count;
    burst_next_id_ = fault.first_id;
    return;
  }
  for (const std::size_t m : targets(fault.message)) {
    MessageFaults& s = state_[m];
    switch (fault.kind) {
      case FaultKind::kWrongCrc:
        s.wrong_crc_frames += fault.frames;
        break;
      case FaultKind::kStuckCounter:
        s.stuck_frames += fault.frames;
        break;
      case FaultKind::kSkipCounter:
        s.skip_steps = fault.steps;
        break;
      case FaultKind::kSilence:
        s.silent_until_ms = now_ms + fault.duration_ms;
        break;
      case FaultKind::kWrongDlc:
        s.wrong_dlc_frames += fault.frames;
        s.dlc = fault.dlc;
        break;
      case FaultKind::kUnknownIdBurst:
        break;
    }
  }
}

bool FaultInjector::silent(std::size_t message, std::int64_t now_ms) const noexcept {
  return now_ms < state_[message].silent_until_ms;
}

bool FaultInjector::before_build(std::size_t message, std::int64_t now_ms,
                                 dbc::E2eTransmitter* e2e) noexcept {
  MessageFaults& s = state_[message];
  if (silent(message, now_ms)) {
    ++affected_[static_cast<std::size_t>(FaultKind::kSilence)];
    return false;
  }
  const auto needs_e2e = [&](std::uint32_t& pending) {
    if (pending != 0 && e2e == nullptr) {
      not_applicable_ += pending;
      pending = 0;
    }
    return pending != 0;
  };
  if (e2e != nullptr) e2e->hold_counter(false);
  if (needs_e2e(s.stuck_frames)) {
    e2e->hold_counter(true);
    --s.stuck_frames;
    ++affected_[static_cast<std::size_t>(FaultKind::kStuckCounter)];
  } else if (needs_e2e(s.skip_steps)) {
    e2e->skip_counter(s.skip_steps);
    s.skip_steps = 0;
    ++affected_[static_cast<std::size_t>(FaultKind::kSkipCounter)];
  }
  if (needs_e2e(s.wrong_crc_frames)) {
    e2e->corrupt_next_checksum();
    --s.wrong_crc_frames;
    ++affected_[static_cast<std::size_t>(FaultKind::kWrongCrc)];
  }
  s.dlc_pending = false;
  if (s.wrong_dlc_frames != 0) {
    s.dlc_pending = true;
    --s.wrong_dlc_frames;
  }
  return true;
}

void FaultInjector::after_build(std::size_t message, can::Frame& frame) noexcept {
  MessageFaults& s = state_[message];
  if (!s.dlc_pending) return;
  s.dlc_pending = false;
  if (s.dlc == frame.len) {
    ++not_applicable_;  // the configured length is the right one: nothing to corrupt
    return;
  }
  for (std::size_t i = s.dlc; i < frame.len; ++i) frame.data[i] = 0;
  frame.len = s.dlc;
  ++affected_[static_cast<std::size_t>(FaultKind::kWrongDlc)];
}

bool FaultInjector::next_burst_frame(can::Frame& frame) noexcept {
  if (burst_left_ == 0) return false;
  frame = can::Frame{};
  frame.id = burst_next_id_++;
  frame.len = 8;
  frame.data[0] = static_cast<std::uint8_t>(burst_left_);
  --burst_left_;
  ++affected_[static_cast<std::size_t>(FaultKind::kUnknownIdBurst)];
  return true;
}

}  // namespace hil::ecu
