#pragma once
// One CAN or CAN FD frame as the rest of the simulator sees it: the identifier
// without flag bits, the flags as fields, and up to 64 payload bytes.
#include <array>
#include <cstdint>

namespace hil::can {

inline constexpr std::uint32_t kMaxStandardId = 0x7FF;
inline constexpr std::uint32_t kMaxExtendedId = 0x1FFFFFFF;
inline constexpr std::size_t kMaxClassicPayload = 8;
inline constexpr std::size_t kMaxFdPayload = 64;

struct Frame {
  std::uint32_t id = 0;   // 11-bit or 29-bit identifier, no flag bits
  bool extended = false;  // 29-bit identifier (CAN_EFF_FLAG)
  bool fd = false;        // CAN FD frame
  bool brs = false;       // CAN FD bit-rate switch
  bool rtr = false;       // remote request (classic CAN only)
  std::uint8_t len = 0;   // payload length in bytes: 0..8, or an FD length up to 64
  std::array<std::uint8_t, kMaxFdPayload> data{};
  std::int64_t timestamp_ns = 0;  // receive time: kernel timestamp (CLOCK_REALTIME) or bus time
};

}  // namespace hil::can
