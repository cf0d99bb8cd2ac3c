#include "speed_controller.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hil::ecu {

SpeedController::SpeedController(const SpeedControllerConfig& config) : config_(config) {
  const bool finite = std::isfinite(config.kp_Nm_per_mps) && std::isfinite(config.ki_Nm_per_m) &&
                      std::isfinite(config.drive_torque_max_Nm) &&
                      std::isfinite(config.brake_torque_max_Nm);
  if (!finite || config.kp_Nm_per_mps < 0.0 || config.ki_Nm_per_m < 0.0 ||
      config.drive_torque_max_Nm <= 0.0 || config.brake_torque_max_Nm < 0.0) {
    throw std::invalid_argument(
        "speed controller: kp and ki must be >= 0, drive_torque_max_Nm > 0, "
        "brake_torque_max_Nm >= 0 (all finite)");
  }
}

double SpeedController::update(double target_speed_mps, double measured_speed_mps,
                               double dt_s) noexcept {
  const double error_mps = target_speed_mps - measured_speed_mps;
  if (!std::isfinite(error_mps) || !(dt_s > 0.0)) {
    return 0.0;  // no trustworthy measurement: command nothing rather than something wrong
  }
  const double low = -config_.brake_torque_max_Nm;
  const double high = config_.drive_torque_max_Nm;
  const double candidate = integral_Nm_ + config_.ki_Nm_per_m * error_mps * dt_s;
  const double unsaturated = config_.kp_Nm_per_mps * error_mps + candidate;
  // Integrate only while that does not push further into saturation.
  const bool pushes_high = unsaturated > high && error_mps > 0.0;
  const bool pushes_low = unsaturated < low && error_mps < 0.0;
  if (!pushes_high && !pushes_low) {
    integral_Nm_ = std::clamp(candidate, low, high);
  }
  return std::clamp(config_.kp_Nm_per_mps * error_mps + integral_Nm_, low, high);
}

}  // namespace hil::ecu
