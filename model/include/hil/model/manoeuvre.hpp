#pragma once
// Driver manoeuvres as functions of time and of what the driver measures, producing the
// per-wheel VehicleInputs. The same code drives the offline runner (hil-offline) and the ECU
// emulator (hil-ecu, which measures speed and yaw rate from CAN). A scenario file
// (config/scenarios/*.yaml, load_scenario()) describes one; evaluation allocates nothing.
#include <array>
#include <filesystem>
#include <string>

#include "hil/model/manoeuvre_time_table.hpp"
#include "hil/model/vehicle_model.hpp"

namespace hil::model {

// What the driver measures at each tick.
struct DriverFeedback {
  double speed_mps = 0.0;       // speed over ground (speed controller, circle yaw-rate target)
  double yaw_rate_radps = 0.0;  // yaw rate (circle steering controller)
};

using WheelMask = std::array<bool, kWheelCount>;
inline constexpr WheelMask kFrontWheels{true, true, false, false};
inline constexpr WheelMask kRearWheels{false, false, true, true};
inline constexpr WheelMask kAllWheels{true, true, true, true};

enum class SteerShape {
  kNone,           // straight ahead
  kConstant,       // angle_rad from t = 0
  kStep,           // 0, then a ramp of ramp_time_s from start_s up to angle_rad
  kSineWithDwell,  // FMVSS 126: sine, dwell at the second peak, last quarter, then 0
  kTable,          // the time-table
  kCircle,         // steady-state circle: PI on yaw rate = v / R, or constant angle_rad
};

struct SteeringSpec {
  SteerShape shape = SteerShape::kNone;
  WheelMask wheels = kFrontWheels;  // road wheels that take the angle
  double start_s = 0.0;
  double angle_rad = 0.0;  // step/constant angle, sine amplitude (sign = first direction)
  double ramp_time_s = 0.0;
  double frequency_hz = 0.7;
  double dwell_s = 0.5;
  TimeTable table;  // road-wheel angle in rad
  // Steady-state circle.
  double radius_m = 0.0;
  bool turn_left = true;
  bool yaw_rate_control = true;          // false: hold angle_rad (signed)
  double feedforward_wheelbase_m = 0.0;  // kinematic angle L / R added to the PI (0: none)
  double yaw_rate_kp = 0.0;              // rad of steering per rad/s of yaw-rate error
  double yaw_rate_ki = 0.0;              // rad of steering per rad of integrated error
  double max_angle_rad = 0.6;
};

enum class LongitudinalMode {
  kCoast,        // no torque, no brake
  kSpeedHold,    // PI on speed until until_s, then coast or freeze the last command
  kLaunch,       // drive_torque_Nm stepped (ramped) on at start_s
  kBrakeToStop,  // brake_torque_Nm stepped (ramped) on at start_s and held
};

struct LongitudinalSpec {
  LongitudinalMode mode = LongitudinalMode::kCoast;
  double start_s = 0.0;
  double ramp_time_s = 0.0;
  PerWheel torque_Nm{};  // launch drive torque or brake torque, per wheel
  // Speed hold: a positive command drives the driven wheels equally, a negative one brakes
  // all four equally.
  double target_speed_mps = 0.0;
  double kp_Nm_per_mps = 0.0;
  double ki_Nm_per_m = 0.0;
  double until_s = 1e300;
  bool freeze_after = false;  // after until_s: true holds the last torque, false coasts
  WheelMask driven = kRearWheels;
  double max_drive_torque_Nm = 4000.0;  // total over the driven wheels
  double max_brake_torque_Nm = 8000.0;  // total over all wheels
};

// Extra per-wheel time-tables added on top of the drivers above.
struct WheelTables {
  std::array<TimeTable, kWheelCount> steer_rad;
  std::array<TimeTable, kWheelCount> drive_torque_Nm;
  std::array<TimeTable, kWheelCount> brake_torque_Nm;
};

struct ScenarioSpec {
  std::string name;
  double duration_s = 10.0;
  double initial_speed_mps = 0.0;
  SteeringSpec steering;
  LongitudinalSpec longitudinal;
  WheelTables tables;
};

class Manoeuvre {
 public:
  explicit Manoeuvre(ScenarioSpec spec);

  // Inputs at t_s (since the start of the manoeuvre). Call once per tick with non-decreasing
  // t_s: the controllers integrate over the time since the previous call. No allocation.
  VehicleInputs inputs(double t_s, const DriverFeedback& feedback);
  void reset();  // controllers back to their initial state

  const ScenarioSpec& spec() const { return spec_; }
  double duration_s() const { return spec_.duration_s; }
  double initial_speed_mps() const { return spec_.initial_speed_mps; }

  // The open-loop steering shapes alone (for tests and plots).
  static double sine_with_dwell_rad(const SteeringSpec& s, double t_s);
  static double step_rad(const SteeringSpec& s, double t_s);

 private:
  double steering_rad(double t_s, double dt_s, const DriverFeedback& feedback);
  void longitudinal(double t_s, double dt_s, const DriverFeedback& feedback, VehicleInputs& out);

  ScenarioSpec spec_;
  double last_t_s_ = 0.0;
  bool started_ = false;
  double yaw_rate_integral_rad_ = 0.0;
  double speed_integral_m_ = 0.0;
  double last_speed_command_Nm_ = 0.0;
};

// Reads a scenario file; throws ConfigError naming file, line and key.
ScenarioSpec load_scenario(const std::filesystem::path& scenario_yaml);

}  // namespace hil::model
