#pragma once
// A frame the engine received or sent (rt's HIL_CAN mirror) -> HIL_CAN message.
#include <cstdint>

#include "hil/hil_can_frame_t.hpp"
#include "hil/rt/frame_record.hpp"

namespace hil::monitor {

void fill_can_frame_message(const rt::FrameRecord& record, std::uint64_t tick,
                            hil::hil_can_frame_t& message);

}  // namespace hil::monitor
