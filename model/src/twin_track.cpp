#include "hil/model/twin_track.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "hil/model/mirrored_tire.hpp"
#include "twin_track_dynamics.hpp"

namespace hil::model {

using detail::Evaluation;
using detail::StateVector;
using detail::StepInputs;
using detail::WheelFriction;

namespace {

bool finite_inputs(const VehicleInputs& in) {
  for (std::size_t i = 0; i < kWheelCount; ++i) {
    if (!std::isfinite(in.steer_angle_rad[i]) || !std::isfinite(in.drive_torque_Nm[i]) ||
        !std::isfinite(in.brake_torque_Nm[i]) || in.brake_torque_Nm[i] < 0.0) {
      return false;
    }
  }
  return true;
}

void to_flat(const TwinTrackState& s, StateVector& x) {
  x.segment<3>(detail::kVelocity) = s.velocity_body_mps;
  x.segment<3>(detail::kAngularRate) = s.angular_rate_body_radps;
  x.segment<3>(detail::kEuler) = s.euler_rad;
  x.segment<3>(detail::kPosition) = s.position_earth_m;
  x.segment<4>(detail::kWheelOmega) = s.wheel_omega_radps;
  x.segment<4>(detail::kDeflectionX) = s.tire_deflection_x_m;
  x.segment<4>(detail::kDeflectionY) = s.tire_deflection_y_m;
}

void from_flat(const StateVector& x, TwinTrackState& s) {
  s.velocity_body_mps = x.segment<3>(detail::kVelocity);
  s.angular_rate_body_radps = x.segment<3>(detail::kAngularRate);
  s.euler_rad = x.segment<3>(detail::kEuler);
  s.position_earth_m = x.segment<3>(detail::kPosition);
  s.wheel_omega_radps = x.segment<4>(detail::kWheelOmega);
  s.tire_deflection_x_m = x.segment<4>(detail::kDeflectionX);
  s.tire_deflection_y_m = x.segment<4>(detail::kDeflectionY);
}

void validate(const TwinTrackParams& p) {
  // Every divisor of the equations must be positive.
  const bool ok = p.mass_kg > 0.0 && p.wheel_radius_m > 0.0 && p.wheel_inertia_kgm2 > 0.0 &&
                  p.wheelbase_m() > 0.0 && p.spring_stiffness_front_Npm > 0.0 &&
                  p.spring_stiffness_rear_Npm > 0.0 && p.tire_transient.fade_speed_mps > 0.0 &&
                  p.tire_transient.relaxation_length_x_m > 0.0 &&
                  p.tire_transient.relaxation_length_y_m > 0.0 && p.max_substep_s > 0.0 &&
                  p.max_step_s >= p.max_substep_s && std::fabs(p.inertia_kgm2.determinant()) > 0.0;
  if (!ok) throw std::invalid_argument("TwinTrackModel: inconsistent parameters");
}

}  // namespace

struct TwinTrackModel::Impl {
  Impl(const TwinTrackParams& p, std::shared_ptr<const TireModel> front,
       std::shared_ptr<const TireModel> rear)
      : params(p),
        // Each tire as its file describes it on its own side, mirrored on the other
        // (MF-Tyre's TYRESIDE), so that the car is symmetric.
        tires{mount_on_side(front, TireSide::kLeft), mount_on_side(front, TireSide::kRight),
              mount_on_side(rear, TireSide::kLeft), mount_on_side(rear, TireSide::kRight)},
        dynamics(params, {tires[kFrontLeft].get(), tires[kFrontRight].get(),
                          tires[kRearLeft].get(), tires[kRearRight].get()}),
        powertrain(params.powertrain) {}

  TwinTrackParams params;
  std::array<std::shared_ptr<const TireModel>, kWheelCount> tires;
  detail::TwinTrackDynamics dynamics;
  Powertrain powertrain;
  PerWheel steer_applied_rad{};
  StateVector x = StateVector::Zero();
  TwinTrackState state;
  VehicleOutputs outputs;
  double road_friction = 1.0;
  std::uint64_t rejected = 0;
  // Integrator scratch (no allocation per step).
  StateVector k1, k2, k3, k4, stage;
  StepInputs step_inputs;
  WheelFriction friction;
  Evaluation evaluation;
  Evaluation step_average;  // RK4-weighted mean over the last step(dt)

  // One integrator step of h; its stage evaluations are added to step_average with
  // the share `weight` (h / dt).
  void substep(const VehicleInputs& in, double h, double weight);
  // Outputs from the state and step_average; at_state: evaluate the state instead
  // (reset, set_state: no step has been taken).
  void update_outputs(bool at_state);
  void solve_static_equilibrium();
};

// sum += weight * e for the force-like outputs (the state-like ones are set at the end).
void accumulate(Evaluation& sum, const Evaluation& e, double weight) {
  for (std::size_t i = 0; i < kWheelCount; ++i) {
    WheelOutputs& s = sum.wheel[i];
    const WheelOutputs& w = e.wheel[i];
    s.slip_ratio += weight * w.slip_ratio;
    s.slip_angle_rad += weight * w.slip_angle_rad;
    s.Fz_N += weight * w.Fz_N;
    s.Fx_N += weight * w.Fx_N;
    s.Fy_N += weight * w.Fy_N;
    s.Mz_Nm += weight * w.Mz_Nm;
    s.brake_torque_Nm += weight * w.brake_torque_Nm;
  }
  sum.specific_force_cg_mps2 += weight * e.specific_force_cg_mps2;
  sum.angular_acceleration_radps2 += weight * e.angular_acceleration_radps2;
}

void TwinTrackModel::Impl::substep(const VehicleInputs& in, double h, double weight) {
  // Steering actuator: road-wheel angle limit and rate limit (hand-wheel limits / ratio).
  const auto& st = params.steering;
  for (std::size_t i = 0; i < kWheelCount; ++i) {
    const double target = std::clamp(in.steer_angle_rad[i], -st.max_road_wheel_angle_rad,
                                     st.max_road_wheel_angle_rad);
    const double max_change = st.max_road_wheel_rate_radps * h;
    const double change = std::clamp(target - steer_applied_rad[i], -max_change, max_change);
    if (change != 0.0) {
      steer_applied_rad[i] += change;
      const double angle = steer_applied_rad[i];
      // cos_steer, sin_steer always belong to steer_applied_rad: the other front wheel's
      // are reused at the same angle. The local angle lets the compiler make one sincos.
      if (i % 2 == 1 && angle == steer_applied_rad[i - 1]) {
        step_inputs.cos_steer[i] = step_inputs.cos_steer[i - 1];
        step_inputs.sin_steer[i] = step_inputs.sin_steer[i - 1];
      } else {
        step_inputs.cos_steer[i] = std::cos(angle);
        step_inputs.sin_steer[i] = std::sin(angle);
      }
    }
  }
  step_inputs.brake_torque_Nm = in.brake_torque_Nm;
  step_inputs.road_friction = road_friction;

  // Classic RK4; the stick-slip state is decided in the first stage and held.
  // The force-like outputs are the same RK4-weighted means: the average over the step,
  // as a sampled accelerometer integrates over its sample period.
  dynamics.derivative(x, step_inputs, friction, true, k1, evaluation);
  accumulate(step_average, evaluation, weight / 6.0);
  stage = x + 0.5 * h * k1;
  dynamics.derivative(stage, step_inputs, friction, false, k2, evaluation);
  accumulate(step_average, evaluation, weight / 3.0);
  stage = x + 0.5 * h * k2;
  dynamics.derivative(stage, step_inputs, friction, false, k3, evaluation);
  accumulate(step_average, evaluation, weight / 3.0);
  stage = x + h * k3;
  dynamics.derivative(stage, step_inputs, friction, false, k4, evaluation);
  accumulate(step_average, evaluation, weight / 6.0);
  x += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  dynamics.limit_low_speed_deflection(x, evaluation);

  // A spinning wheel whose resisting torque would reverse it stops exactly at zero;
  // the next step decides whether it sticks.
  for (std::size_t i = 0; i < kWheelCount; ++i) {
    double& w = x[detail::kWheelOmega + int(i)];
    if (friction.stuck[i] || w * friction.direction[i] < 0.0) w = 0.0;
  }
}

void TwinTrackModel::Impl::update_outputs(bool at_state) {
  if (at_state) {
    WheelFriction probe = friction;
    dynamics.derivative(x, step_inputs, probe, true, k1, evaluation);
    step_average = evaluation;
  }
  from_flat(x, state);
  VehicleOutputs& o = outputs;
  o.position_earth_m = state.position_earth_m;
  o.velocity_body_mps = state.velocity_body_mps;
  o.angular_rate_body_radps = state.angular_rate_body_radps;
  o.euler_rad = state.euler_rad;
  const Eigen::Vector3d& w = state.angular_rate_body_radps;
  const Eigen::Vector3d& p = params.imu_position_m;
  o.imu_specific_force_mps2 = step_average.specific_force_cg_mps2 +
                              step_average.angular_acceleration_radps2.cross(p) +
                              w.cross(w.cross(p));
  // Horizontal speed: |E_T_V v| in the earth x-y plane (yaw does not change it).
  const double phi = state.euler_rad.x(), theta = state.euler_rad.y();
  const Eigen::Vector3d& v = state.velocity_body_mps;
  const double v_forward =
      std::cos(theta) * v.x() + std::sin(theta) * (std::sin(phi) * v.y() + std::cos(phi) * v.z());
  const double v_left = std::cos(phi) * v.y() - std::sin(phi) * v.z();
  o.speed_over_ground_mps = std::sqrt(v_forward * v_forward + v_left * v_left);
  const PerWheel& drive = powertrain.applied_Nm();
  for (std::size_t i = 0; i < kWheelCount; ++i) {
    o.wheel[i] = step_average.wheel[i];
    o.wheel[i].lifted = o.wheel[i].Fz_N <= 0.0;
    o.wheel[i].omega_radps = state.wheel_omega_radps[static_cast<Eigen::Index>(i)];
    o.wheel[i].speed_mps = o.wheel[i].omega_radps * params.wheel_radius_m;
    o.wheel[i].drive_torque_Nm = drive[i];
  }
}

// Body height, roll and pitch at which the springs carry the vehicle at rest
// (Newton's method, finite-difference Jacobian; start-up only).
void TwinTrackModel::Impl::solve_static_equilibrium() {
  const double speed = x[detail::kVelocity];
  auto set_attitude = [speed](StateVector& target, const Eigen::Vector3d& q) {
    target[detail::kPosition + 2] = q[0];
    target[detail::kEuler] = q[1];
    target[detail::kEuler + 1] = q[2];
    // The velocity is horizontal in earth axes: v = L^T (speed, 0, 0).
    const double sp = std::sin(q[1]), cp = std::cos(q[1]);
    const double s_t = std::sin(q[2]), c_t = std::cos(q[2]);
    target.segment<3>(detail::kVelocity) = speed * Eigen::Vector3d(c_t, sp * s_t, cp * s_t);
    return Eigen::Vector3d(-s_t, sp * c_t, cp * c_t);  // earth z in body axes
  };
  auto residual = [this, &set_attitude](const Eigen::Vector3d& q) {
    StateVector probe_x = x;
    const Eigen::Vector3d up = set_attitude(probe_x, q);
    WheelFriction probe_friction;
    dynamics.derivative(probe_x, step_inputs, probe_friction, true, k1, evaluation);
    // Earth-vertical specific force must carry g; roll and pitch accelerations vanish.
    return Eigen::Vector3d(up.dot(evaluation.specific_force_cg_mps2) - params.gravity_mps2,
                           evaluation.angular_acceleration_radps2.x(),
                           evaluation.angular_acceleration_radps2.y());
  };
  const double total_stiffness =
      2.0 * (params.spring_stiffness_front_Npm + params.spring_stiffness_rear_Npm);
  Eigen::Vector3d q(params.wheel_radius_m + params.spring_free_length_m +
                        params.cg_to_spring_anchor_m -
                        params.mass_kg * params.gravity_mps2 / total_stiffness,
                    0.0, 0.0);
  for (int iteration = 0; iteration < 30; ++iteration) {
    const Eigen::Vector3d f = residual(q);
    Eigen::Matrix3d jacobian;
    for (int j = 0; j < 3; ++j) {
      Eigen::Vector3d dq = q;
      dq[j] += 1e-7;
      jacobian.col(j) = (residual(dq) - f) / 1e-7;
    }
    const Eigen::Vector3d delta = jacobian.partialPivLu().solve(f);
    q -= delta;
    if (delta.cwiseAbs().maxCoeff() < 1e-13) break;
  }
  set_attitude(x, q);
}

TwinTrackModel::TwinTrackModel(const TwinTrackParams& params,
                               std::shared_ptr<const TireModel> front_tire,
                               std::shared_ptr<const TireModel> rear_tire) {
  validate(params);
  if (!front_tire || !rear_tire) throw std::invalid_argument("TwinTrackModel: tire missing");
  impl_ = std::make_unique<Impl>(params, std::move(front_tire), std::move(rear_tire));
  reset(InitialCondition{});
}

TwinTrackModel::~TwinTrackModel() = default;

StepStatus TwinTrackModel::step(const VehicleInputs& inputs, double dt_s) {
  Impl& m = *impl_;
  if (!finite_inputs(inputs) || !std::isfinite(dt_s) || !(dt_s > 0.0) ||
      dt_s > m.params.max_step_s) {
    ++m.rejected;
    return StepStatus::kRejectedInput;
  }
  const StateVector saved_x = m.x;
  const PerWheel saved_steer = m.steer_applied_rad;
  const StepInputs saved_step_inputs = m.step_inputs;
  const Powertrain saved_powertrain = m.powertrain;
  const double substeps = std::ceil(dt_s / m.params.max_substep_s * (1.0 - 1e-12));
  const double h = dt_s / substeps;
  m.step_average = Evaluation{};
  // The powertrain's limits act once per loop period, as an inverter taking one torque
  // command per frame: the torque ramp must not depend on the integrator's sub-steps.
  PerWheel omega{};
  for (std::size_t i = 0; i < kWheelCount; ++i) omega[i] = m.x[detail::kWheelOmega + int(i)];
  m.step_inputs.drive_torque_Nm = m.powertrain.update(inputs.drive_torque_Nm, omega, dt_s);
  for (int k = 0; k < static_cast<int>(substeps); ++k) m.substep(inputs, h, 1.0 / substeps);
  if (!m.x.allFinite() || std::cos(m.x[detail::kEuler + 1]) < 1e-2) {
    m.x = saved_x;
    m.steer_applied_rad = saved_steer;
    m.step_inputs = saved_step_inputs;
    m.powertrain = saved_powertrain;
    ++m.rejected;
    return StepStatus::kRejectedState;
  }
  m.outputs.time_s += dt_s;
  m.update_outputs(false);
  return StepStatus::kOk;
}

const VehicleOutputs& TwinTrackModel::outputs() const { return impl_->outputs; }

void TwinTrackModel::reset(const InitialCondition& initial) {
  Impl& m = *impl_;
  m.x.setZero();
  m.x[detail::kVelocity] = initial.speed_mps;
  m.x[detail::kEuler + 2] = initial.yaw_rad;
  for (int i = 0; i < 4; ++i) {
    m.x[detail::kWheelOmega + i] = initial.speed_mps / m.params.wheel_radius_m;
  }
  m.steer_applied_rad = {};
  m.powertrain.reset();
  m.step_inputs = StepInputs{};
  m.step_inputs.cos_steer = {1.0, 1.0, 1.0, 1.0};
  m.step_inputs.road_friction = m.road_friction;
  m.friction = WheelFriction{};
  m.solve_static_equilibrium();
  m.outputs = VehicleOutputs{};
  m.update_outputs(true);
}

void TwinTrackModel::set_road_friction(double scale) {
  if (!std::isfinite(scale) || scale < 0.0) {
    ++impl_->rejected;
    return;
  }
  impl_->road_friction = scale;
}

std::uint64_t TwinTrackModel::rejected_steps() const { return impl_->rejected; }

const TwinTrackParams& TwinTrackModel::params() const { return impl_->params; }

const TireModel& TwinTrackModel::tire(std::size_t wheel) const {
  return *impl_->tires.at(wheel);
}

const TwinTrackState& TwinTrackModel::state() const { return impl_->state; }

void TwinTrackModel::set_state(const TwinTrackState& state) {
  to_flat(state, impl_->x);
  impl_->update_outputs(true);
}

}  // namespace hil::model
