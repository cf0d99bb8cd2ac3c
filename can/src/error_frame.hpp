#pragma once
// Classification of SocketCAN error frames (linux/can/error.h) into BusCounters and
// the controller state they imply.
#include <cstdint>
#include <optional>
#include <span>

#include "hil/can/bus.hpp"

namespace hil::can {

// Counts one error frame (can_id with CAN_ERR_FLAG, 8 data bytes) by class. Returns the
// controller state it reports, if it reports one (bus-off, error passive, back to active,
// restarted).
std::optional<BusState> count_error_frame(std::uint32_t can_id,
                                          std::span<const std::uint8_t, 8> data,
                                          BusCounters& counters);

}  // namespace hil::can
