#include "behaviour.hpp"

#include <algorithm>
#include <cmath>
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
  if (config.mode == BehaviourMode::kScenario) {
    if (!config.scenario) throw std::invalid_argument("behaviour: scenario mode needs a scenario");
    manoeuvre_.emplace(*config.scenario);
  }
}

EcuCommand Behaviour::scenario(const SimFeedback& feedback, std::int64_t now_ns,
                               double dt_s) noexcept {
  const double initial = manoeuvre_->initial_speed_mps();
  if (phase_ == ScenarioPhase::kApproach) {
    const bool in_band = std::abs(measured_speed_mps_ - initial) <=
                         config_.approach_tolerance * std::max(std::abs(initial), 1.0);
    if (!in_band) {
      in_band_since_ns_ = -1;
    } else if (in_band_since_ns_ < 0) {
      in_band_since_ns_ = now_ns;
    }
    if (in_band_since_ns_ >= 0 &&
        static_cast<double>(now_ns - in_band_since_ns_) * 1e-9 >= config_.approach_hold_s) {
      phase_ = ScenarioPhase::kManoeuvre;
      manoeuvre_start_ns_ = now_ns;
    } else {
      return distribute(speed_.update(initial, measured_speed_mps_, dt_s));
    }
  }
  const double t_s = static_cast<double>(now_ns - manoeuvre_start_ns_) * 1e-9;
  if (phase_ == ScenarioPhase::kDone || t_s > manoeuvre_->duration_s()) {
    phase_ = ScenarioPhase::kDone;
    return EcuCommand{};
  }
  const model::VehicleInputs inputs =
      manoeuvre_->inputs(t_s, {measured_speed_mps_, feedback.yaw_rate_radps});
  EcuCommand command;
  for (std::size_t w = 0; w < kWheels; ++w) {
    command.drive_torque_Nm[w] = inputs.drive_torque_Nm[w];
    command.brake_torque_Nm[w] = inputs.brake_torque_Nm[w];
  }
  command.steer_front_rad = 0.5 * (inputs.steer_angle_rad[kFL] + inputs.steer_angle_rad[kFR]);
  command.steer_rear_rad = 0.5 * (inputs.steer_angle_rad[kRL] + inputs.steer_angle_rad[kRR]);
  command.steer_mode =
      command.steer_rear_rad != 0.0 ? SteerMode::kFrontAndRear : SteerMode::kFrontOnly;
  return command;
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
    case BehaviourMode::kScenario:
      command = scenario(feedback, now_ns, dt_s);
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
