#pragma once
// Per-wheel electric powertrain (twin-track text Figure 4): commanded torque ->
// power limit |tau| <= P / |omega| (per wheel or per axle) -> rate limiter -> torque
// saturation. Wheels that are not driven get no torque. Allocation-free.
#include <array>

#include "hil/model/vehicle_model.hpp"

namespace hil::model {

enum class PowerLimitMode : std::uint8_t { kPerWheel, kPerAxle };

struct PowertrainParams {
  std::array<bool, kWheelCount> driven{false, false, true, true};
  PerWheel max_torque_Nm{1200.0, 1200.0, 2000.0, 2000.0};
  double torque_rate_limit_Nmps = 60000.0;
  PowerLimitMode power_limit_mode = PowerLimitMode::kPerWheel;
  // kPerWheel: each wheel's own limit. kPerAxle: the front limit is the sum of the
  // front entries, the rear limit the sum of the rear entries, shared by the axle.
  PerWheel power_limit_W{150e3, 150e3, 200e3, 200e3};
};

class Powertrain {
 public:
  explicit Powertrain(const PowertrainParams& params);

  // Advances the limiter chain by dt_s with the current wheel speeds; returns the
  // torque applied to each wheel during the next dt_s.
  const PerWheel& update(const PerWheel& commanded_Nm, const PerWheel& omega_radps, double dt_s);
  const PerWheel& applied_Nm() const { return applied_Nm_; }
  void reset() { applied_Nm_ = {}; }

 private:
  PowertrainParams params_;
  PerWheel applied_Nm_{};
};

}  // namespace hil::model
