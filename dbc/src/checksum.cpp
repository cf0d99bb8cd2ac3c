#include "hil/dbc/checksum.hpp"

#include <array>

namespace hil::dbc {
namespace {

constexpr std::array<std::uint8_t, 256> crc8_table(std::uint8_t poly) {
  std::array<std::uint8_t, 256> table{};
  for (unsigned i = 0; i < 256; ++i) {
    unsigned crc = i;
    for (int bit = 0; bit < 8; ++bit) crc = (crc & 0x80u) != 0 ? (crc << 1) ^ poly : crc << 1;
    table[i] = static_cast<std::uint8_t>(crc);
  }
  return table;
}

constexpr auto kTable1D = crc8_table(0x1D);
constexpr auto kTable2F = crc8_table(0x2F);

}  // namespace

std::uint8_t crc8_sae_j1850_update(std::uint8_t crc, std::uint8_t byte) noexcept {
  return kTable1D[crc ^ byte];
}

std::uint8_t crc8_h2f_update(std::uint8_t crc, std::uint8_t byte) noexcept {
  return kTable2F[crc ^ byte];
}

std::uint8_t crc8_sae_j1850(std::span<const std::uint8_t> data) noexcept {
  std::uint8_t crc = 0xFF;
  for (const std::uint8_t b : data) crc = crc8_sae_j1850_update(crc, b);
  return static_cast<std::uint8_t>(crc ^ 0xFF);
}

std::uint8_t crc8_h2f(std::span<const std::uint8_t> data) noexcept {
  std::uint8_t crc = 0xFF;
  for (const std::uint8_t b : data) crc = crc8_h2f_update(crc, b);
  return static_cast<std::uint8_t>(crc ^ 0xFF);
}

}  // namespace hil::dbc
