#pragma once
// One frame the engine received or sent, for the optional HIL_CAN mirror.
#include <cstdint>

#include "hil/can/frame.hpp"

namespace hil::rt {

enum class FrameDirection : std::uint8_t { kReceived, kSent };

struct FrameRecord {
  FrameDirection direction = FrameDirection::kReceived;
  std::int64_t timestamp_ns = 0;  // received: the bus's time stamp; sent: CLOCK_REALTIME at send
  can::Frame frame{};
};

}  // namespace hil::rt
