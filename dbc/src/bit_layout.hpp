#pragma once
// Where a signal's bits lie in the payload, as byte-wise steps: each step moves
// one contiguous run of bits of one payload byte to one contiguous run of the
// raw value. Both byte orders reduce to this form (within one byte, rising raw
// bits always sit at rising bit positions), so the codec needs no per-bit loop.
#include <array>
#include <bitset>
#include <cstdint>
#include <optional>

#include "hil/dbc/database.hpp"

namespace hil::dbc::detail {

inline constexpr std::size_t kMaxPayloadBits = 512;

struct BitStep {
  std::uint8_t byte = 0;         // payload byte index
  std::uint8_t shift = 0;        // lowest bit of the run within the byte
  std::uint8_t mask = 0;         // run width as a right-aligned mask
  std::uint8_t value_shift = 0;  // position of the run's lowest bit in the raw value
};

struct BitLayout {
  std::array<BitStep, 9> steps{};  // a 64-bit value spans at most 9 bytes
  std::uint8_t step_count = 0;
  std::uint32_t end_byte = 0;  // one past the highest byte touched
  std::bitset<kMaxPayloadBits> bits;
};

// nullopt if the signal runs outside the 64-byte payload space.
std::optional<BitLayout> bit_layout(std::uint32_t start_bit, std::uint32_t length, ByteOrder order);

}  // namespace hil::dbc::detail
