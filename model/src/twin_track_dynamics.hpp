#pragma once
// Private: the twin-track equations of motion as a derivative function, evaluated
// by the integrator in twin_track.cpp. Allocation-free.
#include <Eigen/Core>
#include <array>

#include "hil/model/tire_model.hpp"
#include "hil/model/twin_track_params.hpp"
#include "hil/model/vehicle_model.hpp"

namespace hil::model::detail {

// Flat state: v(3) Omega(3) euler(3) s_E(3) omega(4) tire deflection x(4), y(4).
inline constexpr int kStateSize = 24;
using StateVector = Eigen::Matrix<double, kStateSize, 1>;
inline constexpr int kVelocity = 0;
inline constexpr int kAngularRate = 3;
inline constexpr int kEuler = 6;
inline constexpr int kPosition = 9;
inline constexpr int kWheelOmega = 12;
inline constexpr int kDeflectionX = 16;
inline constexpr int kDeflectionY = 20;

// Inputs held constant over one integrator step.
struct StepInputs {
  PerWheel cos_steer{};
  PerWheel sin_steer{};
  PerWheel drive_torque_Nm{};
  PerWheel brake_torque_Nm{};
  double road_friction = 1.0;
};

// Stick-slip state of each wheel's resisting torque (brake + rolling resistance),
// decided at the start of an integrator step and held for its stages.
struct WheelFriction {
  std::array<bool, kWheelCount> stuck{};  // held at omega = 0
  PerWheel direction{};                   // +1 / -1: sign of rotation while spinning
};

// What one evaluation computes besides the derivative (for outputs and the stick test).
struct Evaluation {
  std::array<WheelOutputs, kWheelCount> wheel{};
  PerWheel reference_speed_x_mps{};  // Vref of the relaxation equations
  PerWheel reference_speed_y_mps{};
  Eigen::Vector3d specific_force_cg_mps2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_acceleration_radps2 = Eigen::Vector3d::Zero();
};

class TwinTrackDynamics {
 public:
  TwinTrackDynamics(const TwinTrackParams& params,
                    const std::array<const TireModel*, kWheelCount>& tires);

  // dx = f(x, u). With decide_friction the wheels' stick-slip state is decided from
  // this evaluation's torques (first stage of a step); otherwise it is used as given.
  void derivative(const StateVector& x, const StepInputs& u, WheelFriction& friction,
                  bool decide_friction, StateVector& dx, Evaluation& ev) const;

  // At low speed, limits each tire deflection to what the tire's peak force can hold
  // (docs/model.md, low-speed method). Applied after each integrator step.
  void limit_low_speed_deflection(StateVector& x, const Evaluation& ev) const;

  // Anchor i relative to the CG in body axes (r_i of eq. 4).
  const Eigen::Vector3d& anchor(std::size_t wheel) const { return anchor_[wheel]; }

 private:
  const TwinTrackParams& p_;
  std::array<const TireModel*, kWheelCount> tires_;
  std::array<Eigen::Vector3d, kWheelCount> anchor_;
  PerWheel peak_slip_x_{};  // F_max / K at the static load: deflection / sigma limit
  PerWheel peak_slip_y_{};
  PerWheel spring_Npm_{};
  PerWheel damper_Nspm_{};
  Eigen::Matrix3d inertia_inverse_;
};

}  // namespace hil::model::detail
