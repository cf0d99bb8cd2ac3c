#pragma once
// The interface both vehicle models (twin-track 16-state, 7-DOF) implement, so
// the real-time engine and the offline runner drive either one.
// SI units throughout; body axes x forward, y left, z up (ISO 8855).
#include <array>
#include <cstdint>
#include <string_view>

#include <Eigen/Core>

namespace hil::model {

enum WheelIndex : std::size_t { kFrontLeft = 0, kFrontRight = 1, kRearLeft = 2, kRearRight = 3 };
inline constexpr std::size_t kWheelCount = 4;
using PerWheel = std::array<double, kWheelCount>;

// What the ECU commands, per wheel (index by WheelIndex).
struct VehicleInputs {
  PerWheel steer_angle_rad{};   // road-wheel steering angle, positive to the left
  PerWheel drive_torque_Nm{};   // commanded motor torque, before powertrain limits
  PerWheel brake_torque_Nm{};   // friction brake torque magnitude (>= 0); always opposes rotation
};

struct WheelOutputs {
  double omega_radps = 0.0;        // wheel spin
  double speed_mps = 0.0;          // omega * r
  double slip_ratio = 0.0;         // kappa, ISO-W
  double slip_angle_rad = 0.0;     // alpha, ISO-W
  double Fz_N = 0.0;               // tire load
  bool lifted = false;             // no load: the wheel is off the ground
  double Fx_N = 0.0;               // tire forces in wheel axes
  double Fy_N = 0.0;
  double Mz_Nm = 0.0;
  double drive_torque_Nm = 0.0;    // applied after power, rate and torque limits
  double brake_torque_Nm = 0.0;    // applied brake torque (signed, opposing rotation)
};

struct VehicleOutputs {
  double time_s = 0.0;
  Eigen::Vector3d position_earth_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_body_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_rate_body_radps = Eigen::Vector3d::Zero();  // roll, pitch, yaw rate
  Eigen::Vector3d euler_rad = Eigen::Vector3d::Zero();                // roll phi, pitch theta, yaw psi
  // Accelerometer reading (specific force, includes gravity: +9.81 on z at rest)
  // in body axes at the configured IMU mounting point.
  Eigen::Vector3d imu_specific_force_mps2 = Eigen::Vector3d::Zero();
  double speed_over_ground_mps = 0.0;
  std::array<WheelOutputs, kWheelCount> wheel{};
};

struct InitialCondition {
  double speed_mps = 0.0;  // straight-ahead speed, wheels free rolling
  double yaw_rad = 0.0;
};

enum class StepStatus : std::uint8_t { kOk, kRejectedInput, kRejectedState };

class VehicleModel {
 public:
  virtual ~VehicleModel() = default;
  // Advances the model by dt_s (the loop period, possibly a multiple of it after
  // a deadline miss: the model sub-steps internally as needed). Allocates nothing.
  // A non-finite input is rejected (counted, last valid state kept); a state that
  // would become non-finite is rejected likewise.
  virtual StepStatus step(const VehicleInputs& inputs, double dt_s) = 0;
  virtual const VehicleOutputs& outputs() const = 0;
  virtual void reset(const InitialCondition& initial) = 0;
  // Road friction scale applied to every tire (1 = nominal); for low-mu tests.
  virtual void set_road_friction(double scale) = 0;
  virtual std::uint64_t rejected_steps() const = 0;
  virtual std::string_view name() const = 0;
};

}  // namespace hil::model
