#pragma once
// Applies faults to the ECU's command messages as they are built: silence drops
// frames, the E2E faults use the transmitter's hooks, wrong DLC shortens the
// frame, and a burst of unknown ids is handed out to be sent. Counts what it did.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "fault.hpp"
#include "hil/can/frame.hpp"
#include "hil/dbc/e2e.hpp"

namespace hil::ecu {

class FaultInjector {
 public:
  // message_names: the command messages, in the index order used below.
  explicit FaultInjector(std::vector<std::string> message_names);

  // Starts a fault at now_ms. Throws std::invalid_argument for an unknown message
  // (or "all" where one message is needed).
  void start(const Fault& fault, std::int64_t now_ms);
  // Called before message m is built: false means stay silent this time.
  // e2e may be nullptr for an unprotected message (E2E faults are then counted as not applicable).
  bool before_build(std::size_t message, std::int64_t now_ms, dbc::E2eTransmitter* e2e) noexcept;
  void after_build(std::size_t message, can::Frame& frame) noexcept;
  // Frames of an unknown-id burst still to send; fills frame and returns true per frame.
  bool next_burst_frame(can::Frame& frame) noexcept;

  bool silent(std::size_t message, std::int64_t now_ms) const noexcept;
  // Frames (or, for silence, suppressed frames) affected so far, per FaultKind.
  const std::array<std::uint64_t, kFaultKinds>& affected() const noexcept { return affected_; }
  std::uint64_t not_applicable() const noexcept { return not_applicable_; }

 private:
  struct MessageFaults {
    std::uint32_t wrong_crc_frames = 0;
    std::uint32_t stuck_frames = 0;
    std::uint32_t skip_steps = 0;
    std::uint32_t wrong_dlc_frames = 0;
    std::uint8_t dlc = 0;
    std::int64_t silent_until_ms = -1;
    bool dlc_pending = false;
  };
  std::vector<std::size_t> targets(const std::string& name) const;

  std::vector<std::string> names_;
  std::vector<MessageFaults> state_;
  std::uint32_t burst_left_ = 0;
  std::uint32_t burst_next_id_ = 0;
  std::array<std::uint64_t, kFaultKinds> affected_{};
  std::uint64_t not_applicable_ = 0;
};

}  // namespace hil::ecu
