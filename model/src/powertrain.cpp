#include "hil/model/powertrain.hpp"

#include <algorithm>
#include <cmath>

namespace hil::model {

Powertrain::Powertrain(const PowertrainParams& params) : params_(params) {}

const PerWheel& Powertrain::update(const PerWheel& commanded_Nm, const PerWheel& omega_radps,
                                   double dt_s) {
  // Power limit ("dynamic saturation" of Figure 4). At omega = 0 no power flows,
  // so only the torque saturation limits.
  PerWheel limited{};
  for (std::size_t i = 0; i < kWheelCount; ++i) {
    limited[i] = params_.driven[i] ? commanded_Nm[i] : 0.0;
  }
  if (params_.power_limit_mode == PowerLimitMode::kPerWheel) {
    for (std::size_t i = 0; i < kWheelCount; ++i) {
      const double power = std::fabs(limited[i] * omega_radps[i]);
      if (power > params_.power_limit_W[i]) limited[i] *= params_.power_limit_W[i] / power;
    }
  } else {
    for (std::size_t axle = 0; axle < 2; ++axle) {
      const std::size_t left = 2 * axle;
      const std::size_t right = left + 1;
      const double limit = params_.power_limit_W[left] + params_.power_limit_W[right];
      const double power = std::fabs(limited[left] * omega_radps[left]) +
                           std::fabs(limited[right] * omega_radps[right]);
      if (power > limit) {
        limited[left] *= limit / power;
        limited[right] *= limit / power;
      }
    }
  }
  // Rate limiter, then saturation.
  const double max_change = params_.torque_rate_limit_Nmps * dt_s;
  for (std::size_t i = 0; i < kWheelCount; ++i) {
    const double change = std::clamp(limited[i] - applied_Nm_[i], -max_change, max_change);
    applied_Nm_[i] =
        std::clamp(applied_Nm_[i] + change, -params_.max_torque_Nm[i], params_.max_torque_Nm[i]);
  }
  return applied_Nm_;
}

}  // namespace hil::model
