#include "hil/model/manoeuvre.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace hil::model {
namespace {

double ramp_factor(double since_start_s, double ramp_time_s) {
  if (since_start_s < 0) return 0.0;
  if (ramp_time_s <= 0) return 1.0;
  return std::min(1.0, since_start_s / ramp_time_s);
}

}  // namespace

Manoeuvre::Manoeuvre(ScenarioSpec spec) : spec_(std::move(spec)) {}

void Manoeuvre::reset() {
  last_t_s_ = 0.0;
  started_ = false;
  yaw_rate_integral_rad_ = 0.0;
  speed_integral_m_ = 0.0;
  last_speed_command_Nm_ = 0.0;
}

double Manoeuvre::step_rad(const SteeringSpec& s, double t_s) {
  return s.angle_rad * ramp_factor(t_s - s.start_s, s.ramp_time_s);
}

double Manoeuvre::sine_with_dwell_rad(const SteeringSpec& s, double t_s) {
  // FMVSS 126 S7.9: A sin(2 pi f t); at the second peak (3/4 of the period) the angle is held
  // for the dwell, then the last quarter period returns it to zero.
  const double tau = t_s - s.start_s;
  const double period = 1.0 / s.frequency_hz;
  const double w = 2.0 * std::numbers::pi * s.frequency_hz;
  if (tau < 0) return 0.0;
  if (tau < 0.75 * period) return s.angle_rad * std::sin(w * tau);
  if (tau < 0.75 * period + s.dwell_s) return -s.angle_rad;
  if (tau < period + s.dwell_s) return s.angle_rad * std::sin(w * (tau - s.dwell_s));
  return 0.0;
}

double Manoeuvre::steering_rad(double t_s, double dt_s, const DriverFeedback& fb) {
  const SteeringSpec& s = spec_.steering;
  switch (s.shape) {
    case SteerShape::kNone:
      return 0.0;
    case SteerShape::kConstant:
      return s.angle_rad;
    case SteerShape::kStep:
      return step_rad(s, t_s);
    case SteerShape::kSineWithDwell:
      return sine_with_dwell_rad(s, t_s);
    case SteerShape::kTable:
      return s.table.at(t_s);
    case SteerShape::kCircle: {
      if (!s.yaw_rate_control) return s.angle_rad;
      const double direction = s.turn_left ? 1.0 : -1.0;
      const double error = direction * fb.speed_mps / s.radius_m - fb.yaw_rate_radps;
      const double feedforward = direction * s.feedforward_wheelbase_m / s.radius_m;
      const double unclamped_integral = yaw_rate_integral_rad_ + error * dt_s;
      const double command =
          feedforward + s.yaw_rate_kp * error + s.yaw_rate_ki * unclamped_integral;
      // Anti-windup: integrate only while the command is within the steering limit.
      if (std::abs(command) < s.max_angle_rad) yaw_rate_integral_rad_ = unclamped_integral;
      return std::clamp(command, -s.max_angle_rad, s.max_angle_rad);
    }
  }
  return 0.0;
}

void Manoeuvre::longitudinal(double t_s, double dt_s, const DriverFeedback& fb,
                             VehicleInputs& out) {
  const LongitudinalSpec& l = spec_.longitudinal;
  switch (l.mode) {
    case LongitudinalMode::kCoast:
      return;
    case LongitudinalMode::kLaunch:
    case LongitudinalMode::kBrakeToStop: {
      const double k = ramp_factor(t_s - l.start_s, l.ramp_time_s);
      PerWheel& target =
          l.mode == LongitudinalMode::kLaunch ? out.drive_torque_Nm : out.brake_torque_Nm;
      for (std::size_t i = 0; i < kWheelCount; ++i) target[i] = k * l.torque_Nm[i];
      return;
    }
    case LongitudinalMode::kSpeedHold: {
      double command = 0.0;
      if (t_s < l.until_s) {
        const double error = l.target_speed_mps - fb.speed_mps;
        const double unclamped_integral = speed_integral_m_ + error * dt_s;
        const double unclamped = l.kp_Nm_per_mps * error + l.ki_Nm_per_m * unclamped_integral;
        command = std::clamp(unclamped, -l.max_brake_torque_Nm, l.max_drive_torque_Nm);
        if (command == unclamped) speed_integral_m_ = unclamped_integral;  // anti-windup
        last_speed_command_Nm_ = command;
      } else if (l.freeze_after) {
        command = last_speed_command_Nm_;
      }
      const auto driven = static_cast<double>(std::count(l.driven.begin(), l.driven.end(), true));
      for (std::size_t i = 0; i < kWheelCount; ++i) {
        if (command >= 0) {
          if (l.driven[i]) out.drive_torque_Nm[i] = command / driven;
        } else {
          out.brake_torque_Nm[i] = -command / static_cast<double>(kWheelCount);
        }
      }
      return;
    }
  }
}

VehicleInputs Manoeuvre::inputs(double t_s, const DriverFeedback& feedback) {
  const double dt_s = started_ ? std::max(0.0, t_s - last_t_s_) : 0.0;
  started_ = true;
  last_t_s_ = t_s;
  VehicleInputs out;
  const double steer = steering_rad(t_s, dt_s, feedback);
  longitudinal(t_s, dt_s, feedback, out);
  const WheelTables& tables = spec_.tables;
  for (std::size_t i = 0; i < kWheelCount; ++i) {
    out.steer_angle_rad[i] = (spec_.steering.wheels[i] ? steer : 0.0) + tables.steer_rad[i].at(t_s);
    out.drive_torque_Nm[i] += tables.drive_torque_Nm[i].at(t_s);
    out.brake_torque_Nm[i] =
        std::max(0.0, out.brake_torque_Nm[i] + tables.brake_torque_Nm[i].at(t_s));
  }
  return out;
}

}  // namespace hil::model
