#include "test_snapshots.hpp"

#include <array>

namespace hil::test {
namespace {

// Not exactly representable in decimal, so a CSV that rounds would be caught.
double value_for(std::uint64_t tick, int field) {
  return static_cast<double>(tick + 1) * 1e-3 * (field + 1) + 1.0 / (field + 3);
}

}  // namespace

rt::Snapshot make_snapshot(std::uint64_t tick, std::int64_t period_ns) {
  rt::Snapshot s;
  int f = 0;
  s.tick = tick;
  s.sim_time_s = static_cast<double>(tick) * static_cast<double>(period_ns) * 1e-9;
  s.monotonic_ns = 5'000'000'000 + static_cast<std::int64_t>(tick) * period_ns;
  s.wall_time_ns = 1'700'000'000'000'000'000 + static_cast<std::int64_t>(tick) * period_ns + 17;
  s.paused = tick % 7 == 3;
  for (std::size_t w = 0; w < model::kWheelCount; ++w) {
    s.received.steer_angle_rad[w] = value_for(tick, f++);
    s.received.drive_torque_Nm[w] = value_for(tick, f++);
    s.received.brake_torque_Nm[w] = value_for(tick, f++);
    s.commanded.steer_angle_rad[w] = value_for(tick, f++);
    s.commanded.drive_torque_Nm[w] = value_for(tick, f++);
    s.commanded.brake_torque_Nm[w] = value_for(tick, f++);
    model::WheelOutputs& wheel = s.outputs.wheel[w];
    wheel.omega_radps = value_for(tick, f++);
    wheel.speed_mps = value_for(tick, f++);
    wheel.slip_ratio = value_for(tick, f++);
    wheel.slip_angle_rad = value_for(tick, f++);
    wheel.Fz_N = value_for(tick, f++);
    wheel.Fx_N = value_for(tick, f++);
    wheel.Fy_N = value_for(tick, f++);
    wheel.Mz_Nm = value_for(tick, f++);
    wheel.drive_torque_Nm = value_for(tick, f++);
    wheel.brake_torque_Nm = -value_for(tick, f++);
  }
  for (Eigen::Index i = 0; i < 3; ++i) {
    s.outputs.position_earth_m[i] = value_for(tick, f++);
    s.outputs.velocity_body_mps[i] = value_for(tick, f++);
    s.outputs.angular_rate_body_radps[i] = value_for(tick, f++);
    s.outputs.euler_rad[i] = value_for(tick, f++);
    s.outputs.imu_specific_force_mps2[i] = value_for(tick, f++);
  }
  s.outputs.speed_over_ground_mps = value_for(tick, f++);
  s.outputs.time_s = s.sim_time_s;
  s.rx.inputs_timed_out = static_cast<std::uint32_t>(tick % 5);
  s.sim_state = static_cast<rt::SimState>(tick % 5);
  s.input_count = 3;
  for (std::size_t i = 0; i < rt::kMaxInputMessages; ++i) {
    s.input_age_ns[i] = i < s.input_count ? static_cast<std::int64_t>(tick * 10 + i) : -1;
  }
  s.loop.ticks = tick + 1;
  s.loop.latency_last_ns = 10'000 + static_cast<std::int64_t>(tick % 97) * 100;
  s.loop.compute_last_ns = 3'000 + static_cast<std::int64_t>(tick % 13);
  s.loop.missed_ticks = tick / 100;
  return s;
}

std::vector<std::pair<std::string, SnapshotField>> expected_state_columns() {
  std::vector<std::pair<std::string, SnapshotField>> c;
  c.emplace_back("tick", [](const rt::Snapshot& s) { return static_cast<long double>(s.tick); });
  c.emplace_back("sim_time_s", [](const rt::Snapshot& s) { return s.sim_time_s; });
  c.emplace_back("wall_time_ns",
                 [](const rt::Snapshot& s) { return static_cast<long double>(s.wall_time_ns); });
  c.emplace_back("monotonic_ns",
                 [](const rt::Snapshot& s) { return static_cast<long double>(s.monotonic_ns); });
  c.emplace_back("paused", [](const rt::Snapshot& s) { return s.paused ? 1.0L : 0.0L; });
  c.emplace_back("sim_state",
                 [](const rt::Snapshot& s) { return static_cast<long double>(s.sim_state); });
  c.emplace_back("input_count",
                 [](const rt::Snapshot& s) { return static_cast<long double>(s.input_count); });
  for (std::size_t i = 0; i < rt::kMaxInputMessages; ++i) {
    c.emplace_back("input_age_ns_" + std::to_string(i), [i](const rt::Snapshot& s) {
      return static_cast<long double>(s.input_age_ns[i]);
    });
  }
  const std::array<const char*, 4> wheels = {"fl", "fr", "rl", "rr"};
  for (std::size_t w = 0; w < 4; ++w) {
    const std::string x = std::string("_") + wheels[w];
    c.emplace_back("received_steer_angle_rad" + x,
                   [w](const rt::Snapshot& s) { return s.received.steer_angle_rad[w]; });
    c.emplace_back("received_drive_torque_Nm" + x,
                   [w](const rt::Snapshot& s) { return s.received.drive_torque_Nm[w]; });
    c.emplace_back("received_brake_torque_Nm" + x,
                   [w](const rt::Snapshot& s) { return s.received.brake_torque_Nm[w]; });
    c.emplace_back("commanded_steer_angle_rad" + x,
                   [w](const rt::Snapshot& s) { return s.commanded.steer_angle_rad[w]; });
    c.emplace_back("commanded_drive_torque_Nm" + x,
                   [w](const rt::Snapshot& s) { return s.commanded.drive_torque_Nm[w]; });
    c.emplace_back("commanded_brake_torque_Nm" + x,
                   [w](const rt::Snapshot& s) { return s.commanded.brake_torque_Nm[w]; });
    c.emplace_back("wheel_omega_radps" + x,
                   [w](const rt::Snapshot& s) { return s.outputs.wheel[w].omega_radps; });
    c.emplace_back("wheel_speed_mps" + x,
                   [w](const rt::Snapshot& s) { return s.outputs.wheel[w].speed_mps; });
    c.emplace_back("wheel_slip_ratio" + x,
                   [w](const rt::Snapshot& s) { return s.outputs.wheel[w].slip_ratio; });
    c.emplace_back("wheel_slip_angle_rad" + x,
                   [w](const rt::Snapshot& s) { return s.outputs.wheel[w].slip_angle_rad; });
    c.emplace_back("wheel_Fz_N" + x,
                   [w](const rt::Snapshot& s) { return s.outputs.wheel[w].Fz_N; });
    c.emplace_back("wheel_Fx_N" + x,
                   [w](const rt::Snapshot& s) { return s.outputs.wheel[w].Fx_N; });
    c.emplace_back("wheel_Fy_N" + x,
                   [w](const rt::Snapshot& s) { return s.outputs.wheel[w].Fy_N; });
    c.emplace_back("wheel_Mz_Nm" + x,
                   [w](const rt::Snapshot& s) { return s.outputs.wheel[w].Mz_Nm; });
    c.emplace_back("wheel_drive_torque_Nm" + x,
                   [w](const rt::Snapshot& s) { return s.outputs.wheel[w].drive_torque_Nm; });
    c.emplace_back("wheel_brake_torque_Nm" + x,
                   [w](const rt::Snapshot& s) { return s.outputs.wheel[w].brake_torque_Nm; });
  }
  c.emplace_back("inputs_timed_out", [](const rt::Snapshot& s) {
    return static_cast<long double>(s.rx.inputs_timed_out);
  });
  const std::array<const char*, 3> axes = {"x", "y", "z"};
  const std::array<const char*, 3> euler = {"roll", "pitch", "yaw"};
  for (Eigen::Index i = 0; i < 3; ++i) {
    const std::string x = std::string("_") + axes[static_cast<std::size_t>(i)];
    c.emplace_back("position_earth_m" + x,
                   [i](const rt::Snapshot& s) { return s.outputs.position_earth_m[i]; });
    c.emplace_back("velocity_body_mps" + x,
                   [i](const rt::Snapshot& s) { return s.outputs.velocity_body_mps[i]; });
    c.emplace_back("angular_rate_body_radps" + x,
                   [i](const rt::Snapshot& s) { return s.outputs.angular_rate_body_radps[i]; });
    c.emplace_back(std::string("euler_rad_") + euler[static_cast<std::size_t>(i)],
                   [i](const rt::Snapshot& s) { return s.outputs.euler_rad[i]; });
    c.emplace_back("imu_specific_force_mps2" + x,
                   [i](const rt::Snapshot& s) { return s.outputs.imu_specific_force_mps2[i]; });
  }
  c.emplace_back("speed_over_ground_mps",
                 [](const rt::Snapshot& s) { return s.outputs.speed_over_ground_mps; });
  c.emplace_back("latency_ns", [](const rt::Snapshot& s) {
    return static_cast<long double>(s.loop.latency_last_ns);
  });
  c.emplace_back("compute_ns", [](const rt::Snapshot& s) {
    return static_cast<long double>(s.loop.compute_last_ns);
  });
  c.emplace_back("missed_ticks", [](const rt::Snapshot& s) {
    return static_cast<long double>(s.loop.missed_ticks);
  });
  return c;
}

}  // namespace hil::test
