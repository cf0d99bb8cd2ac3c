#include "hil/monitor/can_frame_message.hpp"

#include <algorithm>

namespace hil::monitor {

void fill_can_frame_message(const rt::FrameRecord& record, std::uint64_t tick,
                            hil::hil_can_frame_t& message) {
  const can::Frame& frame = record.frame;
  message.timestamp_ns = record.timestamp_ns;
  message.tick = static_cast<std::int64_t>(tick);
  message.direction = record.direction == rt::FrameDirection::kReceived ? hil::hil_can_frame_t::RX
                                                                        : hil::hil_can_frame_t::TX;
  message.id = static_cast<std::int32_t>(frame.id & can::kMaxExtendedId);
  message.extended = frame.extended ? 1 : 0;
  message.fd = frame.fd ? 1 : 0;
  message.brs = frame.brs ? 1 : 0;
  message.rtr = frame.rtr ? 1 : 0;
  // A length beyond the FD maximum cannot come from a valid Frame; clamp so the
  // message never claims bytes it does not carry.
  const auto len = std::min<std::size_t>(frame.len, can::kMaxFdPayload);
  message.len = static_cast<std::int8_t>(len);
  std::fill(std::begin(message.data), std::end(message.data), std::uint8_t{0});
  std::copy_n(frame.data.begin(), len, message.data);
}

}  // namespace hil::monitor
