#pragma once
// The unit table: DBC unit strings with their physical dimension and the factor
// that takes a value in that unit to SI (value_si = value * to_si).
#include <cstdint>
#include <optional>
#include <string_view>

namespace hil::rt {

enum class Dimension : std::uint8_t {
  kNone,  // counters, states, bit masks
  kSpeed,
  kAngle,
  kAngularRate,
  kAcceleration,
  kTorque,
  kTime,
};

struct Unit {
  std::string_view name;
  Dimension dimension = Dimension::kNone;
  double to_si = 1.0;
};

std::optional<Unit> find_unit(std::string_view name);
const char* to_string(Dimension dimension);

}  // namespace hil::rt
