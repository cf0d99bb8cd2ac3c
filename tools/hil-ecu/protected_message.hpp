#pragma once
// One DBC message as the ECU handles it: its codec, the physical value of each
// signal, and its end-to-end protection (counter and checksum) when configured.
// Built once at start-up; encoding and checking allocate nothing.
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "hil/can/frame.hpp"
#include "hil/dbc/codec.hpp"
#include "hil/dbc/e2e.hpp"

namespace hil::ecu {

class TxMessage {
 public:
  // message must outlive this object. Throws std::invalid_argument on a bad E2E config.
  TxMessage(const dbc::Message& message, const std::optional<dbc::E2eConfig>& e2e);
  TxMessage(TxMessage&&) noexcept = default;

  const dbc::Message& message() const { return codec_.message(); }
  // Index of a signal by name; throws std::invalid_argument naming message and signal.
  std::size_t signal(std::string_view name) const;
  void set(std::size_t signal_index, double value) noexcept { phys_[signal_index] = value; }
  // Encodes the current values, then protects (counter advanced, checksum last).
  can::Frame build() noexcept;
  // The E2E transmitter, for fault injection; nullptr without protection.
  dbc::E2eTransmitter* e2e() noexcept { return e2e_ ? &*e2e_ : nullptr; }
  std::uint64_t saturated() const noexcept { return saturated_; }

 private:
  dbc::MessageCodec codec_;
  std::optional<dbc::E2eTransmitter> e2e_;
  std::vector<double> phys_;
  std::uint64_t saturated_ = 0;
};

class RxMessage {
 public:
  RxMessage(const dbc::Message& message, const std::optional<dbc::E2eConfig>& e2e);
  RxMessage(RxMessage&&) noexcept = default;

  const dbc::Message& message() const { return codec_.message(); }
  std::size_t signal(std::string_view name) const;
  // Checks length, checksum and counter, then decodes. Returns false (and keeps
  // the previous values) for a rejected frame; the reason is last_status().
  bool accept(const can::Frame& frame) noexcept;
  double value(std::size_t signal_index) const noexcept { return phys_[signal_index]; }
  std::uint64_t raw(std::size_t signal_index) const noexcept { return raw_[signal_index]; }
  dbc::E2eStatus last_status() const noexcept { return last_status_; }

 private:
  dbc::MessageCodec codec_;
  std::optional<dbc::E2eReceiver> e2e_;
  std::vector<double> phys_;
  std::vector<double> scratch_;
  std::vector<std::uint8_t> valid_;
  std::vector<std::uint64_t> raw_;
  dbc::E2eStatus last_status_ = dbc::E2eStatus::kOk;
};

}  // namespace hil::ecu
