// Reads a scenario file (keys documented in config/scenarios/README.md).
#include <cmath>
#include <numbers>

#include "hil/model/manoeuvre.hpp"
#include "seven_dof_config_reader.hpp"

namespace hil::model {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

WheelMask read_wheels(const ConfigMap& m, const std::string& key, WheelMask fallback) {
  if (!m.has(key)) return fallback;
  const std::string w = m.choice(key, {"front", "rear", "all"});
  return w == "front" ? kFrontWheels : w == "rear" ? kRearWheels : kAllWheels;
}

double direction_sign(const ConfigMap& m) {
  if (!m.has("direction")) return 1.0;
  return m.choice("direction", {"left", "right"}) == "left" ? 1.0 : -1.0;
}

// A road-wheel angle given directly or as a steering-wheel angle over a ratio.
double read_angle_rad(const ConfigMap& m, const std::string& key) {
  const std::string wheel_key = "steering_wheel_" + key;
  if (m.has(key) == m.has(wheel_key)) {
    m.fail(key,
           "give either '" + key + "' (road wheel) or '" + wheel_key + "' with 'steering_ratio'");
  }
  if (m.has(key)) return m.number(key, -90.0, 90.0) * kRadPerDeg;
  return m.number(wheel_key, -1080.0, 1080.0) / m.positive("steering_ratio") * kRadPerDeg;
}

SteeringSpec read_steering(const ConfigMap& m) {
  SteeringSpec s;
  const std::string shape =
      m.choice("shape", {"none", "constant", "step", "sine_with_dwell", "table", "circle"});
  s.wheels = read_wheels(m, "wheels", kFrontWheels);
  if (shape == "none") {
    m.allow_only({"shape", "wheels"});
    s.shape = SteerShape::kNone;
  } else if (shape == "constant") {
    m.allow_only({"shape", "wheels", "angle_deg", "steering_wheel_angle_deg", "steering_ratio"});
    s.shape = SteerShape::kConstant;
    s.angle_rad = read_angle_rad(m, "angle_deg");
  } else if (shape == "step") {
    m.allow_only({"shape", "wheels", "start_s", "angle_deg", "steering_wheel_angle_deg",
                  "steering_ratio", "ramp_time_s"});
    s.shape = SteerShape::kStep;
    s.start_s = m.number("start_s", 0.0);
    s.angle_rad = read_angle_rad(m, "angle_deg");
    s.ramp_time_s = m.number_or("ramp_time_s", 0.0, 0.0);
  } else if (shape == "sine_with_dwell") {
    m.allow_only({"shape", "wheels", "start_s", "amplitude_deg", "steering_wheel_amplitude_deg",
                  "steering_ratio", "direction", "frequency_hz", "dwell_s"});
    s.shape = SteerShape::kSineWithDwell;
    s.start_s = m.number("start_s", 0.0);
    s.angle_rad = direction_sign(m) * std::abs(read_angle_rad(m, "amplitude_deg"));
    s.frequency_hz = m.positive_or("frequency_hz", 0.7);
    s.dwell_s = m.number_or("dwell_s", 0.5, 0.0);
  } else if (shape == "table") {
    m.allow_only({"shape", "wheels", "angle_deg"});
    s.shape = SteerShape::kTable;
    auto points = m.table("angle_deg");
    for (auto& p : points) p.second *= kRadPerDeg;
    s.table = TimeTable(points);
  } else {
    m.allow_only({"shape", "wheels", "radius_m", "direction", "control", "angle_deg",
                  "steering_wheel_angle_deg", "steering_ratio", "feedforward_wheelbase_m",
                  "kp_rad_per_radps", "ki_rad_per_rad", "max_angle_deg"});
    s.shape = SteerShape::kCircle;
    s.radius_m = m.positive("radius_m");
    s.turn_left = direction_sign(m) > 0;
    s.yaw_rate_control = m.choice("control", {"yaw_rate", "constant_angle"}) == "yaw_rate";
    if (s.yaw_rate_control) {
      s.feedforward_wheelbase_m = m.number_or("feedforward_wheelbase_m", 0.0, 0.0);
      s.yaw_rate_kp = m.number("kp_rad_per_radps", 0.0);
      s.yaw_rate_ki = m.number("ki_rad_per_rad", 0.0);
      s.max_angle_rad = m.number_or("max_angle_deg", 35.0, 0.1, 90.0) * kRadPerDeg;
    } else {
      s.angle_rad = direction_sign(m) * std::abs(read_angle_rad(m, "angle_deg"));
    }
  }
  return s;
}

LongitudinalSpec read_longitudinal(const ConfigMap& m, double initial_speed_mps) {
  LongitudinalSpec l;
  const std::string mode = m.choice("mode", {"coast", "speed_hold", "launch", "brake_to_stop"});
  if (mode == "coast") {
    m.allow_only({"mode"});
    l.mode = LongitudinalMode::kCoast;
  } else if (mode == "launch" || mode == "brake_to_stop") {
    const bool launch = mode == "launch";
    const char* torque_key = launch ? "drive_torque_Nm" : "brake_torque_Nm";
    m.allow_only({"mode", "start_s", "ramp_time_s", torque_key});
    l.mode = launch ? LongitudinalMode::kLaunch : LongitudinalMode::kBrakeToStop;
    l.start_s = m.number("start_s", 0.0);
    l.ramp_time_s = m.number_or("ramp_time_s", 0.0, 0.0);
    l.torque_Nm = m.per_wheel(torque_key, 0.0, launch ? -ConfigMap::kInf : 0.0);
  } else {
    m.allow_only({"mode", "target_speed_mps", "kp_Nm_per_mps", "ki_Nm_per_m", "until_s", "after",
                  "driven", "max_drive_torque_Nm", "max_brake_torque_Nm"});
    l.mode = LongitudinalMode::kSpeedHold;
    l.target_speed_mps = m.number_or("target_speed_mps", initial_speed_mps, 0.0);
    l.kp_Nm_per_mps = m.number("kp_Nm_per_mps", 0.0);
    l.ki_Nm_per_m = m.number("ki_Nm_per_m", 0.0);
    l.until_s = m.number_or("until_s", l.until_s, 0.0);
    if (m.has("after")) l.freeze_after = m.choice("after", {"coast", "freeze"}) == "freeze";
    l.driven = read_wheels(m, "driven", kRearWheels);
    l.max_drive_torque_Nm = m.number_or("max_drive_torque_Nm", l.max_drive_torque_Nm, 0.0);
    l.max_brake_torque_Nm = m.number_or("max_brake_torque_Nm", l.max_brake_torque_Nm, 0.0);
  }
  return l;
}

void read_wheel_tables(const ConfigMap& m, const std::string& key, double scale,
                       std::array<TimeTable, kWheelCount>& tables) {
  if (!m.has(key)) return;
  const ConfigMap per_wheel = m.map(key);
  per_wheel.allow_only({"all", "front", "rear", "fl", "fr", "rl", "rr"});
  const std::pair<const char*, WheelMask> names[] = {{"all", kAllWheels},
                                                     {"front", kFrontWheels},
                                                     {"rear", kRearWheels},
                                                     {"fl", {true, false, false, false}},
                                                     {"fr", {false, true, false, false}},
                                                     {"rl", {false, false, true, false}},
                                                     {"rr", {false, false, false, true}}};
  for (const auto& [name, mask] : names) {
    if (!per_wheel.has(name)) continue;
    auto points = per_wheel.table(name);
    for (auto& p : points) p.second *= scale;
    for (std::size_t i = 0; i < kWheelCount; ++i) {
      if (mask[i]) tables[i] = TimeTable(points);  // single wheels override broad names
    }
  }
}

}  // namespace

ScenarioSpec load_scenario(const std::filesystem::path& scenario_yaml) {
  const ConfigMap root(load_yaml_file(scenario_yaml), scenario_yaml, "");
  root.allow_only({"name", "description", "duration_s", "initial_speed_mps", "steering",
                   "longitudinal", "wheel_tables"});
  ScenarioSpec spec;
  spec.name = root.text_or("name", scenario_yaml.stem().string());
  spec.duration_s = root.positive("duration_s");
  spec.initial_speed_mps = root.number_or("initial_speed_mps", 0.0, -100.0, 100.0);
  if (const auto steering = root.map_if_present("steering"))
    spec.steering = read_steering(*steering);
  if (const auto longitudinal = root.map_if_present("longitudinal")) {
    spec.longitudinal = read_longitudinal(*longitudinal, spec.initial_speed_mps);
  }
  if (const auto tables = root.map_if_present("wheel_tables")) {
    tables->allow_only({"steer_deg", "drive_torque_Nm", "brake_torque_Nm"});
    read_wheel_tables(*tables, "steer_deg", kRadPerDeg, spec.tables.steer_rad);
    read_wheel_tables(*tables, "drive_torque_Nm", 1.0, spec.tables.drive_torque_Nm);
    read_wheel_tables(*tables, "brake_torque_Nm", 1.0, spec.tables.brake_torque_Nm);
  }
  return spec;
}

}  // namespace hil::model
