#include "hil/monitor/state_message.hpp"

#include <algorithm>

namespace hil::monitor {
namespace {

void copy_vector(const Eigen::Vector3d& from, double (&to)[3]) {
  for (Eigen::Index i = 0; i < 3; ++i) to[i] = from[i];
}

void copy_per_wheel(const model::PerWheel& from, double (&to)[model::kWheelCount]) {
  std::copy(from.begin(), from.end(), to);
}

template <typename Member>
void copy_wheel_member(const model::VehicleOutputs& outputs, Member member,
                       double (&to)[model::kWheelCount]) {
  for (std::size_t i = 0; i < model::kWheelCount; ++i) to[i] = outputs.wheel[i].*member;
}

}  // namespace

void fill_state_message(const rt::Snapshot& snapshot, hil::hil_state_t& message) {
  message.tick = static_cast<std::int64_t>(snapshot.tick);
  message.sim_time_s = snapshot.sim_time_s;
  message.wall_time_ns = snapshot.wall_time_ns;
  message.monotonic_ns = snapshot.monotonic_ns;
  message.paused = snapshot.paused ? 1 : 0;
  message.sim_state = static_cast<std::int8_t>(snapshot.sim_state);

  copy_per_wheel(snapshot.received.steer_angle_rad, message.received_steer_angle_rad);
  copy_per_wheel(snapshot.received.drive_torque_Nm, message.received_drive_torque_Nm);
  copy_per_wheel(snapshot.received.brake_torque_Nm, message.received_brake_torque_Nm);
  copy_per_wheel(snapshot.commanded.steer_angle_rad, message.commanded_steer_angle_rad);
  copy_per_wheel(snapshot.commanded.drive_torque_Nm, message.commanded_drive_torque_Nm);
  copy_per_wheel(snapshot.commanded.brake_torque_Nm, message.commanded_brake_torque_Nm);
  message.inputs_timed_out = static_cast<std::int32_t>(snapshot.rx.inputs_timed_out);
  message.input_count = static_cast<std::int32_t>(snapshot.input_count);
  std::copy(snapshot.input_age_ns.begin(), snapshot.input_age_ns.end(), message.input_age_ns);

  const model::VehicleOutputs& out = snapshot.outputs;
  copy_vector(out.position_earth_m, message.position_earth_m);
  copy_vector(out.velocity_body_mps, message.velocity_body_mps);
  copy_vector(out.angular_rate_body_radps, message.angular_rate_body_radps);
  copy_vector(out.euler_rad, message.euler_rad);
  message.speed_over_ground_mps = out.speed_over_ground_mps;
  copy_vector(out.imu_specific_force_mps2, message.imu_specific_force_mps2);

  using W = model::WheelOutputs;
  copy_wheel_member(out, &W::omega_radps, message.wheel_omega_radps);
  copy_wheel_member(out, &W::speed_mps, message.wheel_speed_mps);
  copy_wheel_member(out, &W::slip_ratio, message.wheel_slip_ratio);
  copy_wheel_member(out, &W::slip_angle_rad, message.wheel_slip_angle_rad);
  copy_wheel_member(out, &W::Fz_N, message.wheel_Fz_N);
  copy_wheel_member(out, &W::Fx_N, message.wheel_Fx_N);
  copy_wheel_member(out, &W::Fy_N, message.wheel_Fy_N);
  copy_wheel_member(out, &W::Mz_Nm, message.wheel_Mz_Nm);
  copy_wheel_member(out, &W::drive_torque_Nm, message.wheel_drive_torque_Nm);
  copy_wheel_member(out, &W::brake_torque_Nm, message.wheel_brake_torque_Nm);

  message.latency_ns = snapshot.loop.latency_last_ns;
  message.compute_ns = snapshot.loop.compute_last_ns;
  message.missed_ticks = static_cast<std::int64_t>(snapshot.loop.missed_ticks);
}

}  // namespace hil::monitor
