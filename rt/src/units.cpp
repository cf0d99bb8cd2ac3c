#include "hil/rt/units.hpp"

#include <array>
#include <numbers>

namespace hil::rt {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kStandardGravity = 9.80665;

constexpr std::array kUnits{
    Unit{"", Dimension::kNone, 1.0},
    Unit{"-", Dimension::kNone, 1.0},
    Unit{"m/s", Dimension::kSpeed, 1.0},
    Unit{"km/h", Dimension::kSpeed, 1.0 / 3.6},
    Unit{"kph", Dimension::kSpeed, 1.0 / 3.6},
    Unit{"mph", Dimension::kSpeed, 0.44704},
    Unit{"rad", Dimension::kAngle, 1.0},
    Unit{"deg", Dimension::kAngle, kDeg},
    Unit{"\xC2\xB0", Dimension::kAngle, kDeg},  // the degree sign in UTF-8
    Unit{"rad/s", Dimension::kAngularRate, 1.0},
    Unit{"deg/s", Dimension::kAngularRate, kDeg},
    Unit{"rpm", Dimension::kAngularRate, 2.0 * std::numbers::pi / 60.0},
    Unit{"1/min", Dimension::kAngularRate, 2.0 * std::numbers::pi / 60.0},
    Unit{"m/s^2", Dimension::kAcceleration, 1.0},
    Unit{"m/s2", Dimension::kAcceleration, 1.0},
    Unit{"m/s\xC2\xB2", Dimension::kAcceleration, 1.0},
    Unit{"g", Dimension::kAcceleration, kStandardGravity},
    Unit{"Nm", Dimension::kTorque, 1.0},
    Unit{"N.m", Dimension::kTorque, 1.0},
    Unit{"N*m", Dimension::kTorque, 1.0},
    Unit{"kNm", Dimension::kTorque, 1000.0},
    Unit{"s", Dimension::kTime, 1.0},
    Unit{"ms", Dimension::kTime, 1e-3},
    Unit{"us", Dimension::kTime, 1e-6},
    Unit{"\xC2\xB5s", Dimension::kTime, 1e-6},
};

}  // namespace

std::optional<Unit> find_unit(std::string_view name) {
  for (const Unit& unit : kUnits) {
    if (unit.name == name) return unit;
  }
  return std::nullopt;
}

const char* to_string(Dimension dimension) {
  switch (dimension) {
    case Dimension::kNone:
      return "dimensionless";
    case Dimension::kSpeed:
      return "speed";
    case Dimension::kAngle:
      return "angle";
    case Dimension::kAngularRate:
      return "angular rate";
    case Dimension::kAcceleration:
      return "acceleration";
    case Dimension::kTorque:
      return "torque";
    case Dimension::kTime:
      return "time";
  }
  return "unknown";
}

}  // namespace hil::rt
