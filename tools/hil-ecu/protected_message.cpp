#include "protected_message.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace hil::ecu {

namespace {

std::size_t find_signal(const dbc::MessageCodec& codec, std::string_view name) {
  if (const auto index = codec.signal_index(name)) return *index;
  throw std::invalid_argument("DBC message " + codec.message().name + " has no signal '" +
                              std::string(name) + "'");
}

std::vector<double> start_values(const dbc::Message& message) {
  std::vector<double> values;
  values.reserve(message.signals.size());
  for (const auto& signal : message.signals) {
    values.push_back(
        signal.start_value_raw ? *signal.start_value_raw * signal.factor + signal.offset : 0.0);
  }
  return values;
}

}  // namespace

TxMessage::TxMessage(const dbc::Message& message, const std::optional<dbc::E2eConfig>& e2e)
    : codec_(message), phys_(start_values(message)) {
  if (e2e) e2e_.emplace(codec_, *e2e);
}

std::size_t TxMessage::signal(std::string_view name) const { return find_signal(codec_, name); }

can::Frame TxMessage::build() noexcept {
  can::Frame frame;
  frame.id = message().id;
  frame.extended = message().extended;
  frame.fd = message().fd;
  frame.len = static_cast<std::uint8_t>(message().length);
  const std::span<std::uint8_t> data(frame.data.data(), frame.len);
  const auto result = codec_.encode(phys_, data);
  saturated_ += result.saturated + result.non_finite;
  if (e2e_) e2e_->protect(data);
  return frame;
}

RxMessage::RxMessage(const dbc::Message& message, const std::optional<dbc::E2eConfig>& e2e)
    : codec_(message),
      phys_(message.signals.size(), 0.0),
      scratch_(message.signals.size(), 0.0),
      valid_(message.signals.size(), 0),
      raw_(message.signals.size(), 0) {
  if (e2e) e2e_.emplace(codec_, *e2e);
}

std::size_t RxMessage::signal(std::string_view name) const { return find_signal(codec_, name); }

bool RxMessage::accept(const can::Frame& frame) noexcept {
  const std::span<const std::uint8_t> data(frame.data.data(), frame.len);
  if (e2e_) {
    last_status_ = e2e_->check(data);
  } else {
    last_status_ =
        frame.len == message().length ? dbc::E2eStatus::kOk : dbc::E2eStatus::kWrongLength;
  }
  if (!dbc::accepted(last_status_)) return false;
  const auto result = codec_.decode(data, scratch_, valid_);
  if (result.missing != 0) {
    last_status_ = dbc::E2eStatus::kWrongLength;
    return false;
  }
  std::copy(scratch_.begin(), scratch_.end(), phys_.begin());
  for (std::size_t i = 0; i < raw_.size(); ++i) raw_[i] = codec_.decode_raw(data, i);
  return true;
}

}  // namespace hil::ecu
