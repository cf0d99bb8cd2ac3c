#include "powertrain_loader.hpp"

#include <string>

namespace hil::model::detail {

PowertrainParams read_powertrain_section(YamlSection s) {
  PowertrainParams pt;
  pt.driven = {};
  for (const std::string& name : s.text_list("driven_wheels")) {
    static constexpr const char* kNames[kWheelCount] = {"fl", "fr", "rl", "rr"};
    bool found = false;
    for (std::size_t i = 0; i < kWheelCount; ++i) {
      if (name == kNames[i]) pt.driven[i] = found = true;
    }
    if (!found) s.fail("driven_wheels", "expected names from fl, fr, rl, rr, found '" + name + "'");
  }
  const double torque_front = s.number("max_torque_front_Nm", Range::kNonNegative);
  const double torque_rear = s.number("max_torque_rear_Nm", Range::kNonNegative);
  pt.max_torque_Nm = {torque_front, torque_front, torque_rear, torque_rear};
  pt.torque_rate_limit_Nmps = s.number("torque_rate_limit_Nmps", Range::kPositive);
  const std::string mode = s.text("power_limit_mode");
  const double power_front = s.number("power_limit_front_W", Range::kPositive);
  const double power_rear = s.number("power_limit_rear_W", Range::kPositive);
  if (mode == "per_wheel") {
    pt.power_limit_mode = PowerLimitMode::kPerWheel;
    pt.power_limit_W = {power_front, power_front, power_rear, power_rear};
  } else if (mode == "per_axle") {
    pt.power_limit_mode = PowerLimitMode::kPerAxle;
    pt.power_limit_W = {power_front / 2, power_front / 2, power_rear / 2, power_rear / 2};
  } else {
    s.fail("power_limit_mode", "expected 'per_wheel' or 'per_axle', found '" + mode + "'");
  }
  s.reject_unknown_keys();
  return pt;
}

}  // namespace hil::model::detail
