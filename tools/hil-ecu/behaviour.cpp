#include "behaviour.hpp"

#include <stdexcept>

namespace hil::ecu {

namespace {
TractionControllerConfig with_layout(TractionControllerConfig config, DriveLayout layout) {
  config.layout = layout;
  return config;
}
}  // namespace

Behaviour::Behaviour(const BehaviourConfig& config)
    : config_(config),
      speed_(config.speed),
      traction_(with_layout(config.traction, config.layout)) {
  if (!(config.feedback_timeout_s > 0.0) || !(config.brake_front_share >= 0.0) ||
      !(config.brake_front_share <= 1.0) || !(config.launch_torque_Nm >= 0.0)) {
    throw std::invalid_argument(
        "behaviour: feedback_timeout_s > 0, brake_front_share in [0, 1], launch_torque_Nm >= 0");
  }
}

EcuCommand Behaviour::distribute(double total_torque_Nm) const noexcept {
  EcuCommand command;
  if (total_torque_Nm >= 0.0) {
    std::size_t driven = 0;
    for (std::size_t w = 0; w < kWheels; ++w) driven += is_driven(config_.layout, w) ? 1 : 0;
    for (std::size_t w = 0; w < kWheels; ++w) {
      if (is_driven(config_.layout, w)) {
        command.drive_torque_Nm[w] = total_torque_Nm / static_cast<double>(driven);
      }
    }
  } else {
    const double brake = -total_torque_Nm;
    const double front = 0.5 * config_.brake_front_share * brake;
    const double rear = 0.5 * (1.0 - config_.brake_front_share) * brake;
    command.brake_torque_Nm = {front, front, rear, rear};
  }
  return command;
}

EcuCommand Behaviour::update(const SimFeedback& feedback, std::int64_t now_ns,
                             double dt_s) noexcept {
  const bool fresh =
      feedback.wheel_speeds_ns >= 0 &&
      static_cast<double>(now_ns - feedback.wheel_speeds_ns) * 1e-9 <= config_.feedback_timeout_s;
  if (!fresh) {
    ++stale_ticks_;
    speed_.reset();
    traction_.reset();
    return EcuCommand{};
  }
  measured_speed_mps_ = reference_speed_mps(config_.layout, feedback.wheel_speed_mps);
  EcuCommand command;
  switch (config_.mode) {
    case BehaviourMode::kIdle:
      break;
    case BehaviourMode::kSpeed:
      command = distribute(speed_.update(config_.target_speed_mps, measured_speed_mps_, dt_s));
      break;
    case BehaviourMode::kLaunch:
      for (std::size_t w = 0; w < kWheels; ++w) {
        if (is_driven(config_.layout, w)) command.drive_torque_Nm[w] = config_.launch_torque_Nm;
      }
      break;
  }
  if (config_.traction_control) {
    command.drive_torque_Nm =
        traction_.update(command.drive_torque_Nm, feedback.wheel_speed_mps, dt_s);
    if (traction_.active()) ++traction_active_ticks_;
  }
  return command;
}

}  // namespace hil::ecu
