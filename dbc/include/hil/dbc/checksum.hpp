#pragma once
// The CRCs of the AUTOSAR CRC library used by E2E protection, table driven.
#include <cstdint>
#include <span>

namespace hil::dbc {

// CRC-8 SAE J1850: poly 0x1D, init 0xFF, xorout 0xFF (AUTOSAR Crc_CalculateCRC8).
std::uint8_t crc8_sae_j1850(std::span<const std::uint8_t> data) noexcept;
// CRC-8H2F: poly 0x2F, init 0xFF, xorout 0xFF (AUTOSAR Crc_CalculateCRC8H2F).
std::uint8_t crc8_h2f(std::span<const std::uint8_t> data) noexcept;

// The bare register update (no init, no final xor), for CRCs over several pieces.
std::uint8_t crc8_sae_j1850_update(std::uint8_t crc, std::uint8_t byte) noexcept;
std::uint8_t crc8_h2f_update(std::uint8_t crc, std::uint8_t byte) noexcept;

}  // namespace hil::dbc
