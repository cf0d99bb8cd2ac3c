// Reads a scenario file (keys documented in config/scenarios/README.md).
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <initializer_list>
#include <numbers>

#include "hil/model/config_error.hpp"
#include "hil/model/manoeuvre.hpp"
#include "yaml_section.hpp"

namespace hil::model {
namespace {

using detail::Range;
using detail::YamlSection;

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

std::string choice(YamlSection& s, const std::string& key,
                   std::initializer_list<const char*> words) {
  const std::string value = s.text(key);
  std::string list;
  for (const char* w : words) {
    if (value == w) return value;
    list += (list.empty() ? "'" : ", '") + std::string(w) + "'";
  }
  s.fail(key, "expected one of " + list + ", found '" + value + "'");
}

WheelMask read_wheels(YamlSection& s, const std::string& key, WheelMask fallback) {
  if (!s.has(key)) return fallback;
  const std::string w = choice(s, key, {"front", "rear", "all"});
  return w == "front" ? kFrontWheels : w == "rear" ? kRearWheels : kAllWheels;
}

double direction_sign(YamlSection& s) {
  if (!s.has("direction")) return 1.0;
  return choice(s, "direction", {"left", "right"}) == "left" ? 1.0 : -1.0;
}

// A road-wheel angle given directly or as a steering-wheel angle over a ratio.
double read_angle_rad(YamlSection& s, const std::string& key) {
  const std::string wheel_key = "steering_wheel_" + key;
  if (s.has(key) == s.has(wheel_key)) {
    s.fail(key,
           "give either '" + key + "' (road wheel) or '" + wheel_key + "' with 'steering_ratio'");
  }
  if (s.has(key)) return s.number(key) * kRadPerDeg;
  return s.number(wheel_key) / s.number("steering_ratio", Range::kPositive) * kRadPerDeg;
}

// [[t, value], ...] with t >= 0 strictly increasing.
TimeTable read_table(YamlSection& s, const std::string& key, double scale) {
  const YAML::Node rows = s.node()[key];
  s.accept(key);
  if (!rows || !rows.IsSequence() || rows.size() == 0) {
    s.fail(key, "expected a non-empty list of [time_s, value] pairs");
  }
  std::vector<std::pair<double, double>> points;
  for (const YAML::Node& row : rows) {
    double t = 0.0;
    double v = 0.0;
    try {
      if (!row.IsSequence() || row.size() != 2) throw YAML::Exception(row.Mark(), "pair");
      t = row[0].as<double>();
      v = row[1].as<double>();
    } catch (const YAML::Exception&) {
      s.fail(key, "expected [time_s, value] pairs of numbers (row at line " +
                      std::to_string(row.Mark().line + 1) + ")");
    }
    if (!std::isfinite(t) || !std::isfinite(v) || t < 0) {
      s.fail(key, "expected finite numbers and time_s >= 0 (row at line " +
                      std::to_string(row.Mark().line + 1) + ")");
    }
    if (!points.empty() && !(t > points.back().first)) {
      s.fail(key, "times must increase strictly (row at line " +
                      std::to_string(row.Mark().line + 1) + ")");
    }
    points.emplace_back(t, v * scale);
  }
  return TimeTable(points);
}

// Per-wheel values or tables: keys all, front, rear, then fl, fr, rl, rr override them.
struct WheelName {
  const char* name;
  WheelMask mask;
};
constexpr WheelName kWheelNames[] = {{"all", kAllWheels},
                                     {"front", kFrontWheels},
                                     {"rear", kRearWheels},
                                     {"fl", {true, false, false, false}},
                                     {"fr", {false, true, false, false}},
                                     {"rl", {false, false, true, false}},
                                     {"rr", {false, false, false, true}}};

PerWheel read_per_wheel(YamlSection s, Range range) {
  PerWheel out{};
  for (const WheelName& w : kWheelNames) {
    if (!s.has(w.name)) continue;
    const double v = s.number(w.name, range);
    for (std::size_t i = 0; i < kWheelCount; ++i) {
      if (w.mask[i]) out[i] = v;
    }
  }
  s.reject_unknown_keys();
  return out;
}

void read_wheel_tables(YamlSection s, double scale, std::array<TimeTable, kWheelCount>& tables) {
  for (const WheelName& w : kWheelNames) {
    if (!s.has(w.name)) continue;
    const TimeTable table = read_table(s, w.name, scale);
    for (std::size_t i = 0; i < kWheelCount; ++i) {
      if (w.mask[i]) tables[i] = table;
    }
  }
  s.reject_unknown_keys();
}

SteeringSpec read_steering(YamlSection s) {
  SteeringSpec st;
  const std::string shape =
      choice(s, "shape", {"none", "constant", "step", "sine_with_dwell", "table", "circle"});
  st.wheels = read_wheels(s, "wheels", kFrontWheels);
  if (shape == "none") {
    st.shape = SteerShape::kNone;
  } else if (shape == "constant") {
    st.shape = SteerShape::kConstant;
    st.angle_rad = read_angle_rad(s, "angle_deg");
  } else if (shape == "step") {
    st.shape = SteerShape::kStep;
    st.start_s = s.number("start_s", Range::kNonNegative);
    st.angle_rad = read_angle_rad(s, "angle_deg");
    st.ramp_time_s = s.number_or("ramp_time_s", 0.0, Range::kNonNegative);
  } else if (shape == "sine_with_dwell") {
    st.shape = SteerShape::kSineWithDwell;
    st.start_s = s.number("start_s", Range::kNonNegative);
    st.angle_rad = direction_sign(s) * std::abs(read_angle_rad(s, "amplitude_deg"));
    st.frequency_hz = s.number_or("frequency_hz", 0.7, Range::kPositive);
    st.dwell_s = s.number_or("dwell_s", 0.5, Range::kNonNegative);
  } else if (shape == "table") {
    st.shape = SteerShape::kTable;
    st.table = read_table(s, "angle_deg", kRadPerDeg);
  } else {
    st.shape = SteerShape::kCircle;
    st.radius_m = s.number("radius_m", Range::kPositive);
    st.turn_left = direction_sign(s) > 0;
    st.yaw_rate_control = choice(s, "control", {"yaw_rate", "constant_angle"}) == "yaw_rate";
    if (st.yaw_rate_control) {
      st.feedforward_wheelbase_m = s.number_or("feedforward_wheelbase_m", 0.0, Range::kNonNegative);
      st.yaw_rate_kp = s.number("kp_rad_per_radps", Range::kNonNegative);
      st.yaw_rate_ki = s.number("ki_rad_per_rad", Range::kNonNegative);
      st.max_angle_rad = s.number_or("max_angle_deg", 35.0, Range::kPositive) * kRadPerDeg;
    } else {
      st.angle_rad = (st.turn_left ? 1.0 : -1.0) * std::abs(read_angle_rad(s, "angle_deg"));
    }
  }
  s.reject_unknown_keys();
  return st;
}

LongitudinalSpec read_longitudinal(YamlSection s, double initial_speed_mps) {
  LongitudinalSpec l;
  const std::string mode = choice(s, "mode", {"coast", "speed_hold", "launch", "brake_to_stop"});
  if (mode == "coast") {
    l.mode = LongitudinalMode::kCoast;
  } else if (mode == "launch" || mode == "brake_to_stop") {
    const bool launch = mode == "launch";
    l.mode = launch ? LongitudinalMode::kLaunch : LongitudinalMode::kBrakeToStop;
    l.start_s = s.number("start_s", Range::kNonNegative);
    l.ramp_time_s = s.number_or("ramp_time_s", 0.0, Range::kNonNegative);
    l.torque_Nm = launch ? read_per_wheel(s.section("drive_torque_Nm"), Range::kAny)
                         : read_per_wheel(s.section("brake_torque_Nm"), Range::kNonNegative);
  } else {
    l.mode = LongitudinalMode::kSpeedHold;
    l.target_speed_mps = s.number_or("target_speed_mps", initial_speed_mps, Range::kNonNegative);
    l.kp_Nm_per_mps = s.number("kp_Nm_per_mps", Range::kNonNegative);
    l.ki_Nm_per_m = s.number("ki_Nm_per_m", Range::kNonNegative);
    l.until_s = s.number_or("until_s", l.until_s, Range::kNonNegative);
    if (s.has("after")) l.freeze_after = choice(s, "after", {"coast", "freeze"}) == "freeze";
    l.driven = read_wheels(s, "driven", kRearWheels);
    l.max_drive_torque_Nm =
        s.number_or("max_drive_torque_Nm", l.max_drive_torque_Nm, Range::kNonNegative);
    l.max_brake_torque_Nm =
        s.number_or("max_brake_torque_Nm", l.max_brake_torque_Nm, Range::kNonNegative);
  }
  s.reject_unknown_keys();
  return l;
}

}  // namespace

ScenarioSpec load_scenario(const std::filesystem::path& scenario_yaml) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(scenario_yaml.string());
  } catch (const YAML::BadFile&) {
    throw ConfigError(scenario_yaml.string() + ": cannot open the scenario file");
  } catch (const YAML::Exception& e) {
    throw ConfigError(scenario_yaml.string() + ":" + std::to_string(e.mark.line + 1) + ":" +
                      std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
  YamlSection top(root, scenario_yaml, "");
  ScenarioSpec spec;
  spec.name = top.has("name") ? top.text("name") : scenario_yaml.stem().string();
  if (top.has("description")) top.text("description");
  spec.duration_s = top.number("duration_s", Range::kPositive);
  spec.initial_speed_mps = top.number_or("initial_speed_mps", 0.0);
  if (top.has("steering")) spec.steering = read_steering(top.section("steering"));
  if (top.has("longitudinal")) {
    spec.longitudinal = read_longitudinal(top.section("longitudinal"), spec.initial_speed_mps);
  }
  if (top.has("wheel_tables")) {
    YamlSection tables = top.section("wheel_tables");
    if (tables.has("steer_deg")) {
      read_wheel_tables(tables.section("steer_deg"), kRadPerDeg, spec.tables.steer_rad);
    }
    if (tables.has("drive_torque_Nm")) {
      read_wheel_tables(tables.section("drive_torque_Nm"), 1.0, spec.tables.drive_torque_Nm);
    }
    if (tables.has("brake_torque_Nm")) {
      read_wheel_tables(tables.section("brake_torque_Nm"), 1.0, spec.tables.brake_torque_Nm);
    }
    tables.reject_unknown_keys();
  }
  top.reject_unknown_keys();
  return spec;
}

}  // namespace hil::model
