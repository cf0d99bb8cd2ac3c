#include "twin_track_dynamics.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace hil::model::detail {
namespace {

// Weight of the low-speed damping: 1 at standstill, 0 from fade_speed up (smooth).
double low_speed_weight(double speed_mps, double fade_speed_mps) {
  if (!(speed_mps < fade_speed_mps)) return 0.0;
  return 0.5 * (1.0 + std::cos(std::numbers::pi * speed_mps / fade_speed_mps));
}

// Largest pure-slip force over slips up to +-1 (or slip angles up to +-45 deg) divided
// by the zero-slip stiffness: the slip at which the tire's linear spring would carry the
// peak force. Both signs, so that a tire and its mirror image give the same.
double peak_slip(const TireModel& tire, double Fz, bool longitudinal) {
  TireInput in;
  in.Fz_N = Fz;
  in.Vx_mps = 10.0;
  in.transient_slip = true;  // as in derivative()
  double peak = 0.0;
  for (int k = -1000; k <= 1000; ++k) {
    const double slip = 1e-3 * k;
    if (longitudinal) {
      in.kappa = slip;
    } else {
      in.alpha_rad = std::atan(slip);
    }
    const TireForces f = tire.evaluate(in);
    peak = std::max(peak, std::fabs(longitudinal ? f.Fx_N : f.Fy_N));
  }
  const double stiffness =
      longitudinal ? tire.longitudinal_stiffness_N(Fz) : tire.cornering_stiffness_N_per_rad(Fz);
  return stiffness > 0.0 ? std::min(1.0, peak / stiffness) : 1.0;
}

}  // namespace

TwinTrackDynamics::TwinTrackDynamics(const TwinTrackParams& params,
                                     const std::array<const TireModel*, kWheelCount>& tires)
    : p_(params), tires_(tires), inertia_inverse_(params.inertia_kgm2.inverse()) {
  const double h = params.cg_to_spring_anchor_m;
  anchor_[kFrontLeft] = {params.cg_to_front_axle_m, params.cg_to_left_track_m, -h};
  anchor_[kFrontRight] = {params.cg_to_front_axle_m, -params.cg_to_right_track_m, -h};
  anchor_[kRearLeft] = {-params.cg_to_rear_axle_m, params.cg_to_left_track_m, -h};
  anchor_[kRearRight] = {-params.cg_to_rear_axle_m, -params.cg_to_right_track_m, -h};
  for (std::size_t i = 0; i < kWheelCount; ++i) {
    const bool front = i < 2;
    spring_Npm_[i] = front ? params.spring_stiffness_front_Npm : params.spring_stiffness_rear_Npm;
    damper_Nspm_[i] = front ? params.damping_front_Nspm : params.damping_rear_Nspm;
    const double axle_share =
        (front ? params.cg_to_rear_axle_m : params.cg_to_front_axle_m) / params.wheelbase_m();
    const double static_load = 0.5 * params.mass_kg * params.gravity_mps2 * axle_share;
    peak_slip_x_[i] = peak_slip(*tires[i], static_load, true);
    peak_slip_y_[i] = peak_slip(*tires[i], static_load, false);
  }
}

void TwinTrackDynamics::limit_low_speed_deflection(StateVector& x, const Evaluation& ev) const {
  const auto& tt = p_.tire_transient;
  for (std::size_t i = 0; i < kWheelCount; ++i) {
    const int n = static_cast<int>(i);
    const double wx = low_speed_weight(ev.reference_speed_x_mps[i], tt.fade_speed_mps);
    if (wx > 0.0) {
      const double limit = tt.relaxation_length_x_m * peak_slip_x_[i] / wx;
      x[kDeflectionX + n] = std::clamp(x[kDeflectionX + n], -limit, limit);
    }
    const double wy = low_speed_weight(ev.reference_speed_y_mps[i], tt.fade_speed_mps);
    if (wy > 0.0) {
      const double limit = tt.relaxation_length_y_m * peak_slip_y_[i] / wy;
      x[kDeflectionY + n] = std::clamp(x[kDeflectionY + n], -limit, limit);
    }
  }
}

void TwinTrackDynamics::derivative(const StateVector& x, const StepInputs& u,
                                   WheelFriction& friction, bool decide_friction, StateVector& dx,
                                   Evaluation& ev) const {
  const Eigen::Vector3d v = x.segment<3>(kVelocity);
  const Eigen::Vector3d w = x.segment<3>(kAngularRate);
  const double phi = x[kEuler];
  const double theta = x[kEuler + 1];
  const double psi = x[kEuler + 2];
  const double s_phi = std::sin(phi), c_phi = std::cos(phi);
  const double s_theta = std::sin(theta), c_theta = std::cos(theta);
  const double s_psi = std::sin(psi), c_psi = std::cos(psi);

  // E_T_V = Rz(psi) * L with the level (yaw-free) rotation L = Ry(theta) Rx(phi);
  // its third row is the corrected row of eq. (2): [-sin T, sin p cos T, cos p cos T].
  Eigen::Matrix3d level;
  level << c_theta, s_phi * s_theta, c_phi * s_theta,  //
      0.0, c_phi, -s_phi,                              //
      -s_theta, s_phi * c_theta, c_phi * c_theta;
  const Eigen::Vector3d up_body = level.row(2).transpose();  // earth z in body axes

  const double r = p_.wheel_radius_m;
  const auto& tt = p_.tire_transient;

  // Three passes over the wheels: kinematics and slips, then the transcendental calls
  // (slip angles and tires) back to back, then forces and wheel spin. Grouping the calls
  // keeps few values live across them (no register spills per call) and lets the CPU
  // overlap the independent wheels; the arithmetic is that of one pass.
  std::array<TireInput, kWheelCount> tire_in;
  PerWheel tan_alpha{};
  for (std::size_t i = 0; i < kWheelCount; ++i) {
    const Eigen::Vector3d& r_anchor = anchor_[i];
    // Suspension (eq. 5): spring length from the anchor height above the wheel
    // centre, which rides at z = r on a flat road; acting along earth z.
    // The small vectors component by component, as in the force sums below.
    const double spring_length = x[kPosition + 2] + up_body.dot(r_anchor) - r;
    const double anchor_velocity[3] = {v.x() + (w.y() * r_anchor.z() - w.z() * r_anchor.y()),
                                       v.y() + (w.z() * r_anchor.x() - w.x() * r_anchor.z()),
                                       v.z() + (w.x() * r_anchor.y() - w.y() * r_anchor.x())};
    const double spring_length_rate = up_body.x() * anchor_velocity[0] +
                                      up_body.y() * anchor_velocity[1] +
                                      up_body.z() * anchor_velocity[2];
    const double compression = p_.spring_free_length_m - spring_length;
    double Fz = 0.0;
    if (compression > 0.0) {
      Fz = std::max(0.0, spring_Npm_[i] * compression - damper_Nspm_[i] * spring_length_rate);
    }
    // Wheel centre (eqs. 9, 10) and its velocity in wheel axes (eq. 8): wheel axes are
    // level, heading psi + delta (eq. 1).
    double r_wheel[3];
    for (int k = 0; k < 3; ++k) r_wheel[k] = r_anchor[k] - spring_length * up_body[k];
    const double v_wheel[3] = {
        v.x() + (w.y() * r_wheel[2] - w.z() * r_wheel[1]) - spring_length_rate * up_body.x(),
        v.y() + (w.z() * r_wheel[0] - w.x() * r_wheel[2]) - spring_length_rate * up_body.y(),
        v.z() + (w.x() * r_wheel[1] - w.y() * r_wheel[0]) - spring_length_rate * up_body.z()};
    double v_level[2];  // the top two rows of level times v_wheel
    for (int k = 0; k < 2; ++k) {
      v_level[k] = level(k, 0) * v_wheel[0] + level(k, 1) * v_wheel[1] + level(k, 2) * v_wheel[2];
    }
    const double cd = u.cos_steer[i], sd = u.sin_steer[i];
    const double Vx = cd * v_level[0] + sd * v_level[1];
    const double Vy = -sd * v_level[0] + cd * v_level[1];

    // Slips (eqs. 6, 7, ISO-W signs) through first-order relaxation: the deflection
    // u follows du/dt = slip velocity - Vref u / sigma, so that at steady state
    // u / sigma is the text's slip with the text's denominators; at standstill the
    // tire is a spring and nothing is divided by zero.
    const double omega = x[kWheelOmega + static_cast<int>(i)];
    const double ux = x[kDeflectionX + static_cast<int>(i)];
    const double uy = x[kDeflectionY + static_cast<int>(i)];
    const double Vsx = r * omega - Vx;
    const double Vref_x = std::max(std::fabs(Vx), std::fabs(r * omega));
    const double Vref_y = std::max(std::fabs(Vx), std::fabs(Vy));
    const double dux = Vsx - Vref_x * ux / tt.relaxation_length_x_m;
    const double duy = -Vy - Vref_y * uy / tt.relaxation_length_y_m;
    ev.reference_speed_x_mps[i] = Vref_x;
    ev.reference_speed_y_mps[i] = Vref_y;
    dx[kDeflectionX + static_cast<int>(i)] = dux;
    dx[kDeflectionY + static_cast<int>(i)] = duy;
    TireInput& in = tire_in[i];
    in.Fz_N = Fz;
    in.kappa = ux / tt.relaxation_length_x_m +
               tt.low_speed_damping_x_s_per_m * low_speed_weight(Vref_x, tt.fade_speed_mps) * dux;
    tan_alpha[i] = uy / tt.relaxation_length_y_m + tt.low_speed_damping_y_s_per_m *
                                                       low_speed_weight(Vref_y, tt.fade_speed_mps) *
                                                       duy;
    in.Vx_mps = Vx;
    in.road_friction = u.road_friction;
    in.transient_slip = true;  // the relaxation states: defined at standstill
  }

  std::array<TireForces, kWheelCount> tire_forces;
  for (std::size_t i = 0; i < kWheelCount; ++i) tire_in[i].alpha_rad = std::atan(tan_alpha[i]);
  for (std::size_t i = 0; i < kWheelCount; ++i) tire_forces[i] = tires_[i]->evaluate(tire_in[i]);

  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < kWheelCount; ++i) {
    const Eigen::Vector3d& r_anchor = anchor_[i];
    const TireForces& tf = tire_forces[i];
    const double Fz = tire_in[i].Fz_N;
    const double cd = u.cos_steer[i], sd = u.sin_steer[i];
    const double omega = x[kWheelOmega + static_cast<int>(i)];
    // Tire and spring forces act at the anchor (eq. 4); the aligning moment about
    // the earth vertical through the wheel.
    // Component by component: Eigen's packet operations on these freshly computed small
    // vectors stall on store-to-load forwarding (same arithmetic, same order).
    const double f_level_x = cd * tf.Fx_N - sd * tf.Fy_N;
    const double f_level_y = sd * tf.Fx_N + cd * tf.Fy_N;
    double f_body[3];  // level^T f_level
    for (int k = 0; k < 3; ++k) {
      f_body[k] = level(0, k) * f_level_x + level(1, k) * f_level_y + level(2, k) * Fz;
      force[k] += f_body[k];
    }
    moment.x() += (r_anchor.y() * f_body[2] - r_anchor.z() * f_body[1]) + tf.Mz_Nm * up_body.x();
    moment.y() += (r_anchor.z() * f_body[0] - r_anchor.x() * f_body[2]) + tf.Mz_Nm * up_body.y();
    moment.z() += (r_anchor.x() * f_body[1] - r_anchor.y() * f_body[0]) + tf.Mz_Nm * up_body.z();

    // Wheel spin (eq. 20) with the resisting torque (brake + rolling resistance) as
    // Coulomb friction with stiction.
    const double drive = u.drive_torque_Nm[i];
    const double resist_capacity =
        u.brake_torque_Nm[i] + p_.rolling_resistance_coefficient * Fz * r;
    const double unresisted = drive - r * tf.Fx_N;
    if (decide_friction) {
      if (omega != 0.0) {
        friction.stuck[i] = false;
        friction.direction[i] = omega > 0.0 ? 1.0 : -1.0;
      } else {
        friction.stuck[i] = std::fabs(unresisted) <= resist_capacity;
        friction.direction[i] = unresisted >= 0.0 ? 1.0 : -1.0;
      }
    }
    double resisting = 0.0;
    double omega_dot = 0.0;
    if (friction.stuck[i]) {
      resisting = -unresisted;
    } else {
      resisting = -friction.direction[i] * resist_capacity;
      omega_dot = (unresisted + resisting) / p_.wheel_inertia_kgm2;
    }
    dx[kWheelOmega + static_cast<int>(i)] = omega_dot;

    WheelOutputs& wo = ev.wheel[i];
    wo.omega_radps = omega;
    wo.speed_mps = omega * r;
    wo.slip_ratio = tire_in[i].kappa;
    wo.slip_angle_rad = tire_in[i].alpha_rad;
    wo.Fz_N = Fz;
    wo.Fx_N = tf.Fx_N;
    wo.Fy_N = tf.Fy_N;
    wo.Mz_Nm = tf.Mz_Nm;
    wo.drive_torque_Nm = drive;
    wo.brake_torque_Nm =
        resist_capacity > 0.0 ? resisting * u.brake_torque_Nm[i] / resist_capacity : 0.0;
  }

  // Aerodynamic drag at the centre of pressure (eqs. 3, 4).
  const double drag_gain = 0.5 * p_.drag_coefficient * p_.air_density_kgpm3 * p_.frontal_area_m2 *
                           std::sqrt(v.x() * v.x() + v.y() * v.y());
  const Eigen::Vector3d f_aero(-drag_gain * v.x(), -drag_gain * v.y(), 0.0);
  force += f_aero;
  moment += p_.aero_centre_of_pressure_m.cross(f_aero);

  // Newton-Euler (eqs. 3, 4).
  ev.specific_force_cg_mps2 = force / p_.mass_kg;
  dx.segment<3>(kVelocity) = ev.specific_force_cg_mps2 - p_.gravity_mps2 * up_body - w.cross(v);
  ev.angular_acceleration_radps2 = inertia_inverse_ * (moment - w.cross(p_.inertia_kgm2 * w));
  dx.segment<3>(kAngularRate) = ev.angular_acceleration_radps2;

  // ZYX Euler angle kinematics and position (E_T_V v).
  const double yaw_term = w.y() * s_phi + w.z() * c_phi;
  dx[kEuler] = w.x() + yaw_term * s_theta / c_theta;
  dx[kEuler + 1] = w.y() * c_phi - w.z() * s_phi;
  dx[kEuler + 2] = yaw_term / c_theta;
  const Eigen::Vector3d v_level = level * v;
  dx[kPosition] = c_psi * v_level.x() - s_psi * v_level.y();
  dx[kPosition + 1] = s_psi * v_level.x() + c_psi * v_level.y();
  dx[kPosition + 2] = v_level.z();
}

}  // namespace hil::model::detail
