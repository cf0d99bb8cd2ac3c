#pragma once
// 7-DOF vehicle model: body Vx, Vy, yaw rate; wheel spin of each wheel; constant-coefficient
// Magic Formula tires; quasi-static load transfer. After seven-dof-model.txt, eqs. 1 to 15, in
// a general per-wheel form (see docs/model-7dof.md for the equations and the deviations).
#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "hil/model/seven_dof_params.hpp"
#include "hil/model/vehicle_model.hpp"

namespace hil::model {

struct SevenDofState {
  double Vx_mps = 0.0;
  double Vy_mps = 0.0;
  double yaw_rate_radps = 0.0;
  double yaw_rad = 0.0;  // pose in earth axes: integrated for the outputs, no feedback
  double x_m = 0.0;
  double y_m = 0.0;
  PerWheel omega_radps{};
};

// Everything the model computes at one state for given inputs.
struct SevenDofEvaluation {
  SevenDofState derivative;              // d/dt of each state
  Eigen::Vector2d cg_acceleration_mps2;  // a_x, a_y: total horizontal force / m, body axes
  std::array<WheelOutputs, kWheelCount> wheel{};
};

class SevenDofModel final : public VehicleModel {
 public:
  // Throws std::invalid_argument on parameters the model cannot run with.
  explicit SevenDofModel(const SevenDofParams& params);

  StepStatus step(const VehicleInputs& inputs, double dt_s) override;
  const VehicleOutputs& outputs() const override { return outputs_; }
  void reset(const InitialCondition& initial) override;
  void set_road_friction(double scale) override;
  std::uint64_t rejected_steps() const override { return rejected_steps_; }
  std::string_view name() const override { return "seven_dof"; }

  const SevenDofParams& params() const { return params_; }
  SevenDofState state() const;
  // The a_x, a_y the load transfer (eqs. 11 to 13) uses in the next step: the mean CG
  // acceleration over the previous sub-step (see "algebraic loop" in docs/model-7dof.md).
  Eigen::Vector2d load_transfer_acceleration() const { return load_transfer_accel_; }
  void set_state(const SevenDofState& state, const Eigen::Vector2d& load_transfer_accel);
  // The model's right-hand side at an arbitrary state, the drive torques taken as applied
  // (no powertrain limits). In the single-rear-wheel case wheel index kRearLeft is the rear
  // wheel r. For tests and diagnostics.
  SevenDofEvaluation evaluate(const SevenDofState& state, const VehicleInputs& inputs,
                              const Eigen::Vector2d& load_transfer_accel) const;
  int last_substep_count() const { return last_substeps_; }

  static constexpr int kStateSize = 10;
  using StateVector = Eigen::Matrix<double, kStateSize, 1>;

 private:
  // Inputs mapped onto the model's wheels, fixed over one step() call.
  struct WheelCommand {
    PerWheel cos_steer{};
    PerWheel sin_steer{};
    PerWheel steer_rad{};
    PerWheel drive_torque_Nm{};
    PerWheel brake_torque_Nm{};
  };
  // Tire and body part of the right-hand side: depends on state, steering and load transfer,
  // not on the wheel torques.
  struct TireForces {
    std::array<double, kWheelCount> Fx_N{};
    std::array<double, kWheelCount> Fy_N{};
    std::array<double, kWheelCount> Fz_N{};
    std::array<double, kWheelCount> kappa{};
    std::array<double, kWheelCount> alpha_rad{};
    Eigen::Vector2d cg_acceleration_mps2 = Eigen::Vector2d::Zero();
    double yaw_acceleration_radps2 = 0.0;
  };

  // inputs.drive_torque_Nm are the torques after the powertrain.
  WheelCommand map_inputs(const VehicleInputs& inputs) const;
  PerWheel input_wheel_speeds() const;  // omega per input wheel (rl, rr share r)
  TireForces tire_forces(const StateVector& x, const WheelCommand& cmd,
                         const Eigen::Vector2d& load_accel) const;
  // +1 or -1: friction torque against positive or negative spin; 0: wheel at rest (sticks).
  using FrictionDirection = std::array<double, kWheelCount>;
  FrictionDirection friction_direction(const StateVector& x) const;
  StateVector derivative(const StateVector& x, const WheelCommand& cmd, const TireForces& forces,
                         const FrictionDirection& friction) const;
  // d omega / dt of one wheel (eq. 4): the wheel part of derivative().
  double spin_acceleration(std::size_t wheel, const WheelCommand& cmd, const TireForces& forces,
                           const FrictionDirection& friction) const;
  void wheel_loads(const Eigen::Vector2d& load_accel, std::array<double, kWheelCount>& Fz) const;
  double wheel_resisting_torque_Nm(std::size_t wheel, const WheelCommand& cmd,
                                   const TireForces& forces) const;
  int substeps_needed(const StateVector& x, const WheelCommand& cmd, double dt_s) const;
  void update_outputs(const WheelCommand& cmd);

  SevenDofParams params_;
  std::size_t wheel_count_ = kWheelCount;  // 3 in the text's single-rear-wheel case
  std::array<double, kWheelCount> wheel_x_m_{};
  std::array<double, kWheelCount> wheel_y_m_{};
  std::array<double, kWheelCount> static_load_N_{};
  std::array<double, kWheelCount> longitudinal_transfer_{};  // dFz / (m a_x)
  std::array<double, kWheelCount> lateral_transfer_{};       // dFz / (m a_y)

  Powertrain powertrain_;
  StateVector x_ = StateVector::Zero();
  Eigen::Vector2d load_transfer_accel_ = Eigen::Vector2d::Zero();
  double time_s_ = 0.0;
  double road_friction_ = 1.0;
  std::uint64_t rejected_steps_ = 0;
  int last_substeps_ = 0;
  VehicleOutputs outputs_;
  double longitudinal_slope_factor_ = 1.0;  // largest Magic Formula slope / (B C D)
  double lateral_slope_factor_ = 1.0;
  // The tire forces of the outputs (state after the last step), reused as the next step's
  // first RK4 stage when the steering is unchanged.
  TireForces output_forces_;
  PerWheel output_steer_rad_{};
  PerWheel output_cos_steer_{};
  PerWheel output_sin_steer_{};
  bool output_forces_valid_ = false;
};

}  // namespace hil::model
