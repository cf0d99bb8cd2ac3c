#pragma once
// Which frames a bus may carry: identifier range, payload length, flag combinations.
#include <cstddef>

#include "hil/can/frame.hpp"

namespace hil::can {

// True for the payload lengths CAN FD can encode: 0..8, 12, 16, 20, 24, 32, 48, 64.
bool is_fd_length(std::size_t len);

// True if `frame` is well formed and may be sent on a bus with CAN FD enabled or not:
// identifier within 11/29 bits, length 0..8 (classic) or an FD length, no RTR on FD,
// no BRS without FD, no FD frame on a classic bus.
bool is_sendable(const Frame& frame, bool fd_enabled);

}  // namespace hil::can
