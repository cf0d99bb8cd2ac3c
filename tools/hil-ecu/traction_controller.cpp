#include "traction_controller.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hil::ecu {

TractionController::TractionController(const TractionControllerConfig& config) : config_(config) {
  const bool finite = std::isfinite(config.slip_target) && std::isfinite(config.kp_Nm_per_mps) &&
                      std::isfinite(config.ki_Nm_per_m) &&
                      std::isfinite(config.min_reference_speed_mps);
  if (!finite || config.slip_target <= 0.0 || config.slip_target >= 1.0 ||
      config.kp_Nm_per_mps < 0.0 || config.ki_Nm_per_m < 0.0 ||
      config.min_reference_speed_mps <= 0.0) {
    throw std::invalid_argument(
        "traction controller: slip_target must be in (0, 1), kp and ki >= 0, "
        "min_reference_speed_mps > 0 (all finite)");
  }
}

void TractionController::reset() noexcept {
  integral_Nm_.fill(0.0);
  slip_.fill(0.0);
  active_ = false;
}

PerWheelTorque TractionController::update(const PerWheelTorque& requested_Nm,
                                          const WheelSpeeds& speeds_mps, double dt_s) noexcept {
  PerWheelTorque limited = requested_Nm;
  active_ = false;
  const double reference = reference_speed_mps(config_.layout, speeds_mps);
  if (!std::isfinite(reference) || !(dt_s > 0.0)) {
    return limited;
  }
  const double denominator = std::max(reference, config_.min_reference_speed_mps);
  for (std::size_t w = 0; w < kWheels; ++w) {
    slip_[w] = 0.0;
    if (!is_driven(config_.layout, w) || !std::isfinite(speeds_mps[w])) {
      continue;
    }
    slip_[w] = (speeds_mps[w] - reference) / denominator;
    const double request = requested_Nm[w];
    if (!(request > 0.0)) {
      integral_Nm_[w] = 0.0;  // braking or no drive: nothing to limit
      continue;
    }
    const double error_mps = (slip_[w] - config_.slip_target) * denominator;
    integral_Nm_[w] =
        std::clamp(integral_Nm_[w] + config_.ki_Nm_per_m * error_mps * dt_s, 0.0, request);
    const double reduction =
        std::clamp(config_.kp_Nm_per_mps * error_mps + integral_Nm_[w], 0.0, request);
    limited[w] = request - reduction;
    active_ = active_ || reduction > 0.0;
  }
  return limited;
}

}  // namespace hil::ecu
