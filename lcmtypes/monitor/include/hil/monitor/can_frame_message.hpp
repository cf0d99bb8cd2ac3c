#pragma once
// can::Frame -> HIL_CAN message.
#include <cstdint>

#include "hil/can/frame.hpp"
#include "hil/hil_can_frame_t.hpp"

namespace hil::monitor {

enum class FrameDirection : std::uint8_t { kReceived, kSent };

void fill_can_frame_message(const can::Frame& frame, FrameDirection direction, std::uint64_t tick,
                            hil::hil_can_frame_t& message);

}  // namespace hil::monitor
