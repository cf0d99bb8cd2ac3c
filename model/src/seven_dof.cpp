#include "hil/model/seven_dof.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hil::model {
namespace {

// State vector layout.
constexpr int kVx = 0;
constexpr int kVy = 1;
constexpr int kYawRate = 2;
constexpr int kYaw = 3;
constexpr int kX = 4;
constexpr int kY = 5;
constexpr int kOmega0 = 6;

constexpr double kMaxStepS = 0.1;  // longer step() calls are rejected (a stalled loop, not a tick)
constexpr int kMaxSubsteps = 4096;
// Speeds (m/s, rad/s) below this are set to zero after a step: at standstill the low-speed
// tire damping decays them exponentially into subnormal numbers, which are slow to compute.
constexpr double kRestSpeed = 1e-12;
// RK4's stability interval on the negative real axis is h*lambda < 2.785; keep a margin.
constexpr double kStableStepLambda = 2.0;
// Safety factor on the sampled largest slope of the Magic Formula.
constexpr double kSlopeMargin = 1.1;

double magic_formula(const MagicFormulaCoefficients& c, double peak_N, double slip) {
  const double bx = c.B * slip;
  return peak_N * std::sin(c.C * std::atan(bx - c.E * (bx - std::atan(bx))));
}

// Largest slope dF/dx of the Magic Formula relative to B C D (its slope at zero). It can
// exceed 1 for E < 0; sampled once, densely, over the range where the curve rises.
double largest_relative_slope(const MagicFormulaCoefficients& c) {
  const double x_end = 20.0 / std::abs(c.B);
  const int samples = 4000;
  const double dx = x_end / samples;
  const MagicFormulaCoefficients unit{c.B, c.C, 1.0, c.E};
  double largest = 1.0;
  for (int k = 0; k < samples; ++k) {
    const double x = k * dx;
    const double slope = (magic_formula(unit, 1.0, x + dx) - magic_formula(unit, 1.0, x)) / dx;
    largest = std::max(largest, slope / std::abs(c.B * c.C));
  }
  return largest;
}

bool finite(const PerWheel& values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("SevenDofParams: ") + what);
}

}  // namespace

SevenDofModel::SevenDofModel(const SevenDofParams& params)
    : params_(params), powertrain_(params.powertrain) {
  const SevenDofParams& p = params_;
  require(p.mass_kg > 0 && p.yaw_inertia_kgm2 > 0, "mass and yaw inertia must be positive");
  require(p.cg_to_front_axle_m > 0 && p.cg_to_rear_axle_m > 0, "axle distances must be positive");
  require(p.track_m > 0 && p.cg_height_m >= 0, "track must be positive, CG height >= 0");
  require(p.wheel_radius_m > 0 && p.rolling_radius_m > 0 && p.wheel_inertia_kgm2 > 0,
          "wheel radii and inertia must be positive");
  require(p.rolling_resistance >= 0 && p.drag_area_m2 >= 0 && p.air_density_kgpm3 >= 0,
          "resistance coefficients must be >= 0");
  require(p.tire_nominal_load_N > 0, "tire nominal load must be positive");
  require(p.low_speed_mps > 0 && p.max_substep_s > 0, "low speed and sub-step must be positive");
  require(p.gravity_mps2 > 0, "gravity must be positive");
  for (std::size_t i = 0; i < kWheelCount; ++i) {
    require(p.powertrain.max_torque_Nm[i] >= 0 && p.powertrain.power_limit_W[i] >= 0,
            "drive limits must be >= 0");
  }
  require(p.powertrain.torque_rate_limit_Nmps > 0, "torque rate limit must be positive");
  for (const MagicFormulaCoefficients* c : {&p.longitudinal, &p.lateral}) {
    require(std::isfinite(c->B) && std::isfinite(c->C) && std::isfinite(c->D_N) &&
                std::isfinite(c->E) && c->B != 0 && c->C != 0,
            "Magic Formula coefficients must be finite, B and C non-zero");
  }

  const double lf = p.cg_to_front_axle_m;
  const double lr = p.cg_to_rear_axle_m;
  const double L = lf + lr;
  const double half_track = 0.5 * p.track_m;
  const double front_share =
      p.lateral_transfer_front_share < 0 ? lr / L : p.lateral_transfer_front_share;
  require(front_share <= 1, "lateral transfer front share must be <= 1");
  const double m = p.mass_kg;
  const double g = p.gravity_mps2;
  const double hg = p.cg_height_m;

  // Eqs. 11, 12: front wheels (fl is on the left, +y).
  for (std::size_t i : {std::size_t{kFrontLeft}, std::size_t{kFrontRight}}) {
    const double side = i == kFrontLeft ? 1.0 : -1.0;
    wheel_x_m_[i] = lf;
    wheel_y_m_[i] = side * half_track;
    static_load_N_[i] = m * g * lr / (2 * L);
    longitudinal_transfer_[i] = -hg / (2 * L);
    lateral_transfer_[i] = -side * front_share * hg / p.track_m;
  }
  if (p.wheel_set == SevenDofWheelSet::kSingleRearWheel) {
    // Eq. 13: one rear wheel on the centre line with the whole rear-axle load.
    wheel_count_ = 3;
    wheel_x_m_[kRearLeft] = -lr;
    wheel_y_m_[kRearLeft] = 0.0;
    static_load_N_[kRearLeft] = m * g * lf / L;
    longitudinal_transfer_[kRearLeft] = hg / L;
    lateral_transfer_[kRearLeft] = 0.0;
  } else {
    wheel_count_ = 4;
    for (std::size_t i : {std::size_t{kRearLeft}, std::size_t{kRearRight}}) {
      const double side = i == kRearLeft ? 1.0 : -1.0;
      wheel_x_m_[i] = -lr;
      wheel_y_m_[i] = side * half_track;
      static_load_N_[i] = m * g * lf / (2 * L);
      longitudinal_transfer_[i] = hg / (2 * L);
      lateral_transfer_[i] = -side * (1 - front_share) * hg / p.track_m;
    }
  }
  longitudinal_slope_factor_ = largest_relative_slope(p.longitudinal);
  lateral_slope_factor_ = largest_relative_slope(p.lateral);
  reset(InitialCondition{});
}

void SevenDofModel::reset(const InitialCondition& initial) {
  const bool usable = std::isfinite(initial.speed_mps) && std::isfinite(initial.yaw_rad);
  if (!usable) ++rejected_steps_;  // counted; the model starts at rest instead
  x_.setZero();
  x_[kVx] = usable ? initial.speed_mps : 0.0;
  x_[kYaw] = usable ? initial.yaw_rad : 0.0;
  for (std::size_t i = 0; i < wheel_count_; ++i) {
    x_[kOmega0 + static_cast<int>(i)] = x_[kVx] / params_.rolling_radius_m;
  }
  load_transfer_accel_.setZero();
  powertrain_.reset();
  time_s_ = 0.0;
  last_substeps_ = 0;
  update_outputs(map_inputs(VehicleInputs{}));
}

void SevenDofModel::set_road_friction(double scale) {
  if (!std::isfinite(scale) || scale < 0) {
    ++rejected_steps_;  // counted like a rejected input; the friction stays as it was
    return;
  }
  road_friction_ = scale;
  output_forces_valid_ = false;
}

PerWheel SevenDofModel::input_wheel_speeds() const {
  PerWheel omega{x_[kOmega0], x_[kOmega0 + 1], x_[kOmega0 + 2], x_[kOmega0 + 3]};
  if (wheel_count_ == 3) omega[kRearRight] = omega[kRearLeft];
  return omega;
}

SevenDofModel::WheelCommand SevenDofModel::map_inputs(const VehicleInputs& in) const {
  WheelCommand cmd;
  PerWheel steer = in.steer_angle_rad;
  PerWheel drive = in.drive_torque_Nm;
  PerWheel brake = in.brake_torque_Nm;
  if (wheel_count_ == 3) {
    // The single rear wheel stands for the axle: mean steering, summed torques.
    steer[kRearLeft] = 0.5 * (in.steer_angle_rad[kRearLeft] + in.steer_angle_rad[kRearRight]);
    drive[kRearLeft] = in.drive_torque_Nm[kRearLeft] + in.drive_torque_Nm[kRearRight];
    brake[kRearLeft] = in.brake_torque_Nm[kRearLeft] + in.brake_torque_Nm[kRearRight];
  }
  for (std::size_t i = 0; i < wheel_count_; ++i) {
    cmd.steer_rad[i] = steer[i];
    if (output_forces_valid_ && steer[i] == output_steer_rad_[i]) {
      cmd.cos_steer[i] = output_cos_steer_[i];
      cmd.sin_steer[i] = output_sin_steer_[i];
    } else {
      cmd.cos_steer[i] = std::cos(steer[i]);
      cmd.sin_steer[i] = std::sin(steer[i]);
    }
    cmd.drive_torque_Nm[i] = drive[i];
    cmd.brake_torque_Nm[i] = brake[i];
  }
  return cmd;
}

SevenDofModel::TireForces SevenDofModel::tire_forces(const StateVector& x, const WheelCommand& cmd,
                                                     const Eigen::Vector2d& load_accel) const {
  const SevenDofParams& p = params_;
  TireForces f;
  const double Vx = x[kVx];
  const double Vy = x[kVy];
  const double r = x[kYawRate];
  const double peak_scale = road_friction_ / p.tire_nominal_load_N;
  // Slips of every wheel first, then the Magic Formula calls back to back, then the sums:
  // the independent wheels' transcendental calls can overlap, and few values stay live
  // across them. The arithmetic is that of one pass per wheel.
  PerWheel vy_over_vx{};
  PerWheel peak_x{};  // D of eqs. 14, 15 at the wheel's load
  PerWheel peak_y{};
  wheel_loads(load_accel, f.Fz_N);
  for (std::size_t i = 0; i < wheel_count_; ++i) {
    // Wheel-centre velocity, body axes, then wheel axes.
    const double vx_c = Vx - r * wheel_y_m_[i];
    const double vy_c = Vy + r * wheel_x_m_[i];
    const double c = cmd.cos_steer[i];
    const double s = cmd.sin_steer[i];
    const double vx_w = c * vx_c + s * vy_c;
    const double vy_w = -s * vx_c + c * vy_c;
    // Eqs. 6, 7 in one: the denominator is the larger of |R omega| and |Vx|, held at
    // low_speed_mps or above (the text's singularities at R omega = 0 and Vx = 0).
    const double rim_speed = p.rolling_radius_m * x[kOmega0 + static_cast<int>(i)];
    f.kappa[i] =
        (rim_speed - vx_w) / std::max({std::abs(rim_speed), std::abs(vx_w), p.low_speed_mps});
    vy_over_vx[i] = vy_w / std::max(std::abs(vx_w), p.low_speed_mps);
    peak_x[i] = p.longitudinal.D_N * f.Fz_N[i] * peak_scale;
    peak_y[i] = p.lateral.D_N * f.Fz_N[i] * peak_scale;
  }
  // Eqs. 8 to 10 with one restoring sign (ISO-W): alpha > 0 when the patch slides right.
  for (std::size_t i = 0; i < wheel_count_; ++i) f.alpha_rad[i] = -std::atan(vy_over_vx[i]);
  for (std::size_t i = 0; i < wheel_count_; ++i) {
    f.Fx_N[i] = magic_formula(p.longitudinal, peak_x[i], f.kappa[i]);  // eq. 14
    f.Fy_N[i] = magic_formula(p.lateral, peak_y[i], f.alpha_rad[i]);   // eq. 15
  }
  double Fx_body = 0.0;
  double Fy_body = 0.0;
  double Mz = 0.0;
  for (std::size_t i = 0; i < wheel_count_; ++i) {
    double& Fx = f.Fx_N[i];
    double& Fy = f.Fy_N[i];
    if (p.friction_ellipse && peak_x[i] > 0 && peak_y[i] > 0) {
      const double use = (Fx / peak_x[i]) * (Fx / peak_x[i]) + (Fy / peak_y[i]) * (Fy / peak_y[i]);
      if (use > 1.0) {
        const double shrink = 1.0 / std::sqrt(use);
        Fx *= shrink;
        Fy *= shrink;
      }
    }
    // Eqs. 1 to 3: wheel forces rotated into body axes by the steering angle (positive left).
    const double c = cmd.cos_steer[i];
    const double s = cmd.sin_steer[i];
    const double fx_b = c * Fx - s * Fy;
    const double fy_b = s * Fx + c * Fy;
    Fx_body += fx_b;
    Fy_body += fy_b;
    Mz += wheel_x_m_[i] * fy_b - wheel_y_m_[i] * fx_b;
  }
  Fx_body -= 0.5 * p.air_density_kgpm3 * p.drag_area_m2 * Vx * std::abs(Vx);
  f.cg_acceleration_mps2 = Eigen::Vector2d(Fx_body, Fy_body) / p.mass_kg;
  f.yaw_acceleration_radps2 = Mz / p.yaw_inertia_kgm2;
  return f;
}

// Eqs. 11 to 13: quasi-static loads from the previous sub-step's mean acceleration. They
// add up to m g and carry the pitch and roll moments of the load transfer. A negative load
// means the wheel lifts: it carries nothing, and the other three carry the same total
// force and both moments (three wheels are statically determinate). If that is not
// possible either (a second wheel would lift: the car tips, which the model does not
// follow), the remaining wheels share the total in proportion to their loads.
void SevenDofModel::wheel_loads(const Eigen::Vector2d& load_accel,
                                std::array<double, kWheelCount>& Fz) const {
  const double m = params_.mass_kg;
  double total = 0.0, pitch = 0.0, roll = 0.0;
  std::size_t lifted = 0, lifted_wheel = 0;
  for (std::size_t i = 0; i < wheel_count_; ++i) {
    Fz[i] = static_load_N_[i] +
            m * (longitudinal_transfer_[i] * load_accel.x() + lateral_transfer_[i] * load_accel.y());
    total += Fz[i];
    pitch += Fz[i] * wheel_x_m_[i];
    roll += Fz[i] * wheel_y_m_[i];
    if (Fz[i] < 0.0) {
      ++lifted;
      lifted_wheel = i;
    }
  }
  if (lifted == 0) return;
  if (lifted == 1 && wheel_count_ == 4) {
    // [1 1 1; x_a x_b x_c; y_a y_b y_c] F = [total; pitch; roll] for the other three.
    std::array<std::size_t, 3> w{};
    std::size_t n = 0;
    for (std::size_t i = 0; i < 4; ++i) {
      if (i != lifted_wheel) w[n++] = i;
    }
    Eigen::Matrix3d statics;
    for (std::size_t k = 0; k < 3; ++k) {
      statics.col(static_cast<Eigen::Index>(k)) << 1.0, wheel_x_m_[w[k]], wheel_y_m_[w[k]];
    }
    const Eigen::Vector3d three = statics.partialPivLu().solve(Eigen::Vector3d(total, pitch, roll));
    if ((three.array() >= 0.0).all()) {
      Fz[lifted_wheel] = 0.0;
      for (std::size_t k = 0; k < 3; ++k) Fz[w[k]] = three[static_cast<Eigen::Index>(k)];
      return;
    }
  }
  double carrying = 0.0;
  for (std::size_t i = 0; i < wheel_count_; ++i) {
    Fz[i] = std::max(Fz[i], 0.0);
    carrying += Fz[i];
  }
  for (std::size_t i = 0; i < wheel_count_; ++i) Fz[i] *= total / carrying;
}

double SevenDofModel::wheel_resisting_torque_Nm(std::size_t i, const WheelCommand& cmd,
                                                const TireForces& f) const {
  // Magnitude of brake plus rolling resistance (eq. 4).
  return cmd.brake_torque_Nm[i] + params_.rolling_resistance * f.Fz_N[i] * params_.wheel_radius_m;
}

SevenDofModel::FrictionDirection SevenDofModel::friction_direction(const StateVector& x) const {
  FrictionDirection d{};
  for (std::size_t i = 0; i < wheel_count_; ++i) {
    const double omega = x[kOmega0 + static_cast<int>(i)];
    d[i] = omega > 0 ? 1.0 : omega < 0 ? -1.0 : 0.0;
  }
  return d;
}

SevenDofModel::StateVector SevenDofModel::derivative(const StateVector& x, const WheelCommand& cmd,
                                                     const TireForces& f,
                                                     const FrictionDirection& friction) const {
  StateVector dx = StateVector::Zero();
  const double Vx = x[kVx];
  const double Vy = x[kVy];
  const double r = x[kYawRate];
  dx[kVx] = f.cg_acceleration_mps2.x() + Vy * r;
  dx[kVy] = f.cg_acceleration_mps2.y() - Vx * r;
  dx[kYawRate] = f.yaw_acceleration_radps2;
  const double cos_yaw = std::cos(x[kYaw]);
  const double sin_yaw = std::sin(x[kYaw]);
  dx[kYaw] = r;
  dx[kX] = Vx * cos_yaw - Vy * sin_yaw;
  dx[kY] = Vx * sin_yaw + Vy * cos_yaw;
  for (std::size_t i = 0; i < wheel_count_; ++i) {
    dx[kOmega0 + static_cast<int>(i)] = spin_acceleration(i, cmd, f, friction);
  }
  return dx;
}

double SevenDofModel::spin_acceleration(std::size_t i, const WheelCommand& cmd, const TireForces& f,
                                        const FrictionDirection& friction) const {
  // Eq. 4, with brake and rolling resistance as friction torques: against the direction of
  // spin, or at standstill cancelling up to their full magnitude of the other torques.
  const double driving = cmd.drive_torque_Nm[i] - f.Fx_N[i] * params_.wheel_radius_m;
  const double resisting = wheel_resisting_torque_Nm(i, cmd, f);
  const double applied =
      friction[i] != 0 ? -friction[i] * resisting : -std::clamp(driving, -resisting, resisting);
  return (driving + applied) / params_.wheel_inertia_kgm2;
}

int SevenDofModel::substeps_needed(const StateVector& x, const WheelCommand& cmd,
                                   double dt_s) const {
  // Largest eigenvalue of the tire/wheel modes, bounded from the zero-slip stiffnesses: the wheel
  // spin mode K_x R_eff R_wheel / (J v), and the body modes sum(K)/(m v) and C_alpha l^2/(Iz v),
  // with v the slip denominators. They grow as the speed falls to low_speed_mps.
  const SevenDofParams& p = params_;
  const double Vx = x[kVx];
  const double Vy = x[kVy];
  const double r = x[kYawRate];
  double wheel_lambda = 0.0;
  double body_lambda = 0.0;
  const double stiffness_per_load = kSlopeMargin * road_friction_ / p.tire_nominal_load_N;
  const double longitudinal_slope = stiffness_per_load * longitudinal_slope_factor_;
  const double lateral_slope = stiffness_per_load * lateral_slope_factor_;
  for (std::size_t i = 0; i < wheel_count_; ++i) {
    const double Fz = std::max(
        0.0, static_load_N_[i] + p.mass_kg * (longitudinal_transfer_[i] * load_transfer_accel_.x() +
                                              lateral_transfer_[i] * load_transfer_accel_.y()));
    const double vx_w =
        cmd.cos_steer[i] * (Vx - r * wheel_y_m_[i]) + cmd.sin_steer[i] * (Vy + r * wheel_x_m_[i]);
    const double rim_speed = p.rolling_radius_m * x[kOmega0 + static_cast<int>(i)];
    const double v_kappa = std::max({std::abs(rim_speed), std::abs(vx_w), p.low_speed_mps});
    const double v_alpha = std::max(std::abs(vx_w), p.low_speed_mps);
    const double Kx = std::abs(p.longitudinal.B * p.longitudinal.C * p.longitudinal.D_N) * Fz *
                      longitudinal_slope;
    const double Ky = std::abs(p.lateral.B * p.lateral.C * p.lateral.D_N) * Fz * lateral_slope;
    // A wheel held at rest by its brake has no spin mode (its omega stays exactly 0); if it
    // breaks away during this step, the next step sees it spinning.
    const int k = kOmega0 + static_cast<int>(i);
    const bool held = x[k] == 0 && output_forces_valid_ &&
                      std::abs(cmd.drive_torque_Nm[i] - output_forces_.Fx_N[i] * p.wheel_radius_m) <
                          cmd.brake_torque_Nm[i] + p.rolling_resistance * Fz * p.wheel_radius_m;
    if (!held) {
      wheel_lambda = std::max(wheel_lambda, Kx * p.rolling_radius_m * p.wheel_radius_m /
                                                (p.wheel_inertia_kgm2 * v_kappa));
    }
    body_lambda += Kx / (p.mass_kg * v_kappa) + Ky / (p.mass_kg * v_alpha) +
                   Ky * (wheel_x_m_[i] * wheel_x_m_[i] + wheel_y_m_[i] * wheel_y_m_[i]) /
                       (p.yaw_inertia_kgm2 * v_alpha);
  }
  const double by_stiffness = std::ceil(dt_s * (wheel_lambda + body_lambda) / kStableStepLambda);
  const double by_length = std::ceil(dt_s / p.max_substep_s);
  return static_cast<int>(
      std::clamp(std::max(by_stiffness, by_length), 1.0, static_cast<double>(kMaxSubsteps)));
}

StepStatus SevenDofModel::step(const VehicleInputs& inputs, double dt_s) {
  const bool inputs_ok = finite(inputs.steer_angle_rad) && finite(inputs.drive_torque_Nm) &&
                         finite(inputs.brake_torque_Nm) &&
                         std::all_of(inputs.brake_torque_Nm.begin(), inputs.brake_torque_Nm.end(),
                                     [](double b) { return b >= 0; });
  if (!inputs_ok || !std::isfinite(dt_s) || dt_s <= 0 || dt_s > kMaxStepS) {
    ++rejected_steps_;
    return StepStatus::kRejectedInput;
  }
  // The powertrain samples the wheel speeds at the start of the step (as a motor controller
  // would) and its torque is held over the step.
  const Powertrain powertrain_before = powertrain_;
  VehicleInputs applied = inputs;
  applied.drive_torque_Nm = powertrain_.update(inputs.drive_torque_Nm, input_wheel_speeds(), dt_s);
  const WheelCommand cmd = map_inputs(applied);
  const int n = substeps_needed(x_, cmd, dt_s);
  const double h = dt_s / n;
  StateVector x = x_;
  Eigen::Vector2d load_accel = load_transfer_accel_;
  for (int sub = 0; sub < n; ++sub) {
    // Classic RK4. Held over the sub-step: the load-transfer acceleration and the direction of
    // each wheel's friction torque (a sign flip inside the stages would let RK4 balance the
    // brake against itself and freeze a spinning wheel).
    const FrictionDirection friction = friction_direction(x);
    // The outputs' evaluation at the end of the previous step is this first stage when the
    // steering (the only input the tire forces depend on) is unchanged.
    const bool reuse = sub == 0 && output_forces_valid_ && cmd.steer_rad == output_steer_rad_;
    const TireForces f1 = reuse ? output_forces_ : tire_forces(x, cmd, load_accel);
    const StateVector k1 = derivative(x, cmd, f1, friction);
    const StateVector x2 = x + 0.5 * h * k1;
    const TireForces f2 = tire_forces(x2, cmd, load_accel);
    const StateVector k2 = derivative(x2, cmd, f2, friction);
    const StateVector x3 = x + 0.5 * h * k2;
    const TireForces f3 = tire_forces(x3, cmd, load_accel);
    const StateVector k3 = derivative(x3, cmd, f3, friction);
    const StateVector x4 = x + h * k3;
    const TireForces f4 = tire_forces(x4, cmd, load_accel);
    const StateVector k4 = derivative(x4, cmd, f4, friction);
    StateVector next = x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    load_accel = (f1.cg_acceleration_mps2 + 2.0 * f2.cg_acceleration_mps2 +
                  2.0 * f3.cg_acceleration_mps2 + f4.cg_acceleration_mps2) /
                 6.0;
    for (std::size_t i = 0; i < wheel_count_; ++i) {
      // A friction torque stops a wheel; it cannot drive it through zero. A spinning wheel
      // whose spin changed sign stopped within the sub-step.
      const int k = kOmega0 + static_cast<int>(i);
      if (friction[i] != 0 && next[k] * friction[i] < 0) next[k] = 0.0;
    }
    x = next;
  }
  for (int k : {kVx, kVy, kYawRate, kOmega0, kOmega0 + 1, kOmega0 + 2, kOmega0 + 3}) {
    if (std::abs(x[k]) < kRestSpeed) x[k] = 0.0;
  }
  if (!x.allFinite() || !load_accel.allFinite()) {
    powertrain_ = powertrain_before;
    ++rejected_steps_;
    return StepStatus::kRejectedState;
  }
  x_ = x;
  load_transfer_accel_ = load_accel;
  time_s_ += dt_s;
  last_substeps_ = n;
  update_outputs(cmd);
  return StepStatus::kOk;
}

void SevenDofModel::update_outputs(const WheelCommand& cmd) {
  output_forces_ = tire_forces(x_, cmd, load_transfer_accel_);
  output_steer_rad_ = cmd.steer_rad;
  output_cos_steer_ = cmd.cos_steer;
  output_sin_steer_ = cmd.sin_steer;
  output_forces_valid_ = true;
  const TireForces& f = output_forces_;
  // Only the accelerations are needed here, not the pose rates (which need sin/cos of yaw).
  const FrictionDirection friction = friction_direction(x_);
  VehicleOutputs& o = outputs_;
  const double r = x_[kYawRate];
  o.time_s = time_s_;
  o.position_earth_m = Eigen::Vector3d(x_[kX], x_[kY], 0.0);
  o.velocity_body_mps = Eigen::Vector3d(x_[kVx], x_[kVy], 0.0);
  o.angular_rate_body_radps = Eigen::Vector3d(0.0, 0.0, r);
  o.euler_rad = Eigen::Vector3d(0.0, 0.0, x_[kYaw]);
  // Accelerometer at the IMU point: a_cg + r_dot x p + r x (r x p); no roll or pitch, so the
  // z axis reads gravity alone.
  const Eigen::Vector3d& pos = params_.imu_position_m;
  const double yaw_acc = f.yaw_acceleration_radps2;
  o.imu_specific_force_mps2 = Eigen::Vector3d(
      f.cg_acceleration_mps2.x() - yaw_acc * pos.y() - r * r * pos.x(),
      f.cg_acceleration_mps2.y() + yaw_acc * pos.x() - r * r * pos.y(), params_.gravity_mps2);
  o.speed_over_ground_mps = std::hypot(x_[kVx], x_[kVy]);
  for (std::size_t i = 0; i < wheel_count_; ++i) {
    WheelOutputs& w = o.wheel[i];
    const double omega = x_[kOmega0 + static_cast<int>(i)];
    w.omega_radps = omega;
    w.speed_mps = omega * params_.rolling_radius_m;
    w.slip_ratio = f.kappa[i];
    w.slip_angle_rad = f.alpha_rad[i];
    w.Fz_N = f.Fz_N[i];
    w.lifted = f.Fz_N[i] <= 0.0;
    w.Fx_N = f.Fx_N[i];
    w.Fy_N = f.Fy_N[i];
    w.Mz_Nm = 0.0;  // the text's tire has no aligning moment
    w.drive_torque_Nm = cmd.drive_torque_Nm[i];
    // The brake's part of the friction torque actually acting (signed, opposing rotation).
    const double resisting = wheel_resisting_torque_Nm(i, cmd, f);
    const double acting = spin_acceleration(i, cmd, f, friction) * params_.wheel_inertia_kgm2 -
                          (cmd.drive_torque_Nm[i] - f.Fx_N[i] * params_.wheel_radius_m);
    w.brake_torque_Nm = resisting > 0 ? acting * cmd.brake_torque_Nm[i] / resisting : 0.0;
  }
  if (wheel_count_ == 3) {
    // The single rear wheel is reported as two identical halves so that sums stay right.
    WheelOutputs half = o.wheel[kRearLeft];
    half.Fz_N *= 0.5;
    half.Fx_N *= 0.5;
    half.Fy_N *= 0.5;
    half.drive_torque_Nm *= 0.5;
    half.brake_torque_Nm *= 0.5;
    o.wheel[kRearLeft] = half;
    o.wheel[kRearRight] = half;
  }
}

namespace {

SevenDofModel::StateVector to_vector(const SevenDofState& s) {
  SevenDofModel::StateVector x;
  x << s.Vx_mps, s.Vy_mps, s.yaw_rate_radps, s.yaw_rad, s.x_m, s.y_m, s.omega_radps[0],
      s.omega_radps[1], s.omega_radps[2], s.omega_radps[3];
  return x;
}

SevenDofState to_state(const SevenDofModel::StateVector& x) {
  return SevenDofState{x[kVx],
                       x[kVy],
                       x[kYawRate],
                       x[kYaw],
                       x[kX],
                       x[kY],
                       PerWheel{x[kOmega0], x[kOmega0 + 1], x[kOmega0 + 2], x[kOmega0 + 3]}};
}

}  // namespace

SevenDofState SevenDofModel::state() const { return to_state(x_); }

void SevenDofModel::set_state(const SevenDofState& state,
                              const Eigen::Vector2d& load_transfer_accel) {
  x_ = to_vector(state);
  for (std::size_t i = wheel_count_; i < kWheelCount; ++i) x_[kOmega0 + static_cast<int>(i)] = 0;
  load_transfer_accel_ = load_transfer_accel;
  update_outputs(map_inputs(VehicleInputs{}));
}

SevenDofEvaluation SevenDofModel::evaluate(const SevenDofState& state, const VehicleInputs& inputs,
                                           const Eigen::Vector2d& load_transfer_accel) const {
  const StateVector x = to_vector(state);
  const WheelCommand cmd = map_inputs(inputs);
  const TireForces f = tire_forces(x, cmd, load_transfer_accel);
  SevenDofEvaluation e;
  e.derivative = to_state(derivative(x, cmd, f, friction_direction(x)));
  e.cg_acceleration_mps2 = f.cg_acceleration_mps2;
  for (std::size_t i = 0; i < wheel_count_; ++i) {
    WheelOutputs& w = e.wheel[i];
    w.omega_radps = state.omega_radps[i];
    w.speed_mps = state.omega_radps[i] * params_.rolling_radius_m;
    w.slip_ratio = f.kappa[i];
    w.slip_angle_rad = f.alpha_rad[i];
    w.Fz_N = f.Fz_N[i];
    w.Fx_N = f.Fx_N[i];
    w.Fy_N = f.Fy_N[i];
    w.drive_torque_Nm = cmd.drive_torque_Nm[i];
  }
  return e;
}

}  // namespace hil::model
