#include "hil/can/frame_check.hpp"

namespace hil::can {

bool is_fd_length(std::size_t len) {
  if (len <= 8) return true;
  switch (len) {
    case 12:
    case 16:
    case 20:
    case 24:
    case 32:
    case 48:
    case 64:
      return true;
    default:
      return false;
  }
}

bool is_sendable(const Frame& frame, bool fd_enabled) {
  const std::uint32_t max_id = frame.extended ? kMaxExtendedId : kMaxStandardId;
  if (frame.id > max_id) return false;
  if (frame.fd) {
    return fd_enabled && !frame.rtr && is_fd_length(frame.len);
  }
  return !frame.brs && frame.len <= kMaxClassicPayload;
}

}  // namespace hil::can
