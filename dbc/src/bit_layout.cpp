#include "bit_layout.hpp"

#include <algorithm>

namespace hil::dbc::detail {

std::optional<BitLayout> bit_layout(std::uint32_t start_bit, std::uint32_t length,
                                    ByteOrder order) {
  if (length == 0 || length > 64) return std::nullopt;
  // Frame bit position of every raw bit, LSB (k = 0) first.
  std::array<std::uint32_t, 64> position{};
  if (order == ByteOrder::kIntel) {
    for (std::uint32_t k = 0; k < length; ++k) position[k] = start_bit + k;
  } else {
    // Motorola: start_bit is the MSB; the next lower bit is the next lower bit
    // number in the same byte, or bit 7 of the following byte (sawtooth).
    std::uint32_t p = start_bit;
    for (std::uint32_t k = length; k-- > 0;) {
      position[k] = p;
      p = (p % 8 == 0) ? p + 15 : p - 1;
    }
  }
  BitLayout layout;
  for (std::uint32_t k = 0; k < length; ++k) {
    const std::uint32_t p = position[k];
    if (p >= kMaxPayloadBits) return std::nullopt;
    layout.bits.set(p);
    const auto byte = static_cast<std::uint8_t>(p / 8);
    const auto bit = static_cast<std::uint8_t>(p % 8);
    BitStep* last = layout.step_count > 0 ? &layout.steps[layout.step_count - 1] : nullptr;
    if (last != nullptr && last->byte == byte) {
      last->mask = static_cast<std::uint8_t>((static_cast<unsigned>(last->mask) << 1) | 1u);
    } else {
      layout.steps[layout.step_count++] = BitStep{byte, bit, 1, static_cast<std::uint8_t>(k)};
    }
    layout.end_byte = std::max<std::uint32_t>(layout.end_byte, byte + 1u);
  }
  return layout;
}

}  // namespace hil::dbc::detail
