#pragma once
// Traction control of the emulated ECU: limits the longitudinal slip of each
// driven wheel by reducing its torque. The reference (vehicle) speed comes from
// the non-driven wheels; slip = (v_wheel - v_ref) / max(v_ref, v_min). Per
// driven wheel a PI computes a torque reduction in [0, requested torque], so the
// controller can only take torque away. Its error is the wheel's speed above the
// target slip, (slip - target) * max(v_ref, v_min) in m/s, not the slip itself:
// torque acts on wheel speed with a gain r^2 / J that does not depend on the
// vehicle speed, so one set of gains is stable from a standing start to speed
// (gains on slip are 1/v times stronger at low speed and cycle there).
#include <array>
#include <cstddef>

#include "wheels.hpp"

namespace hil::ecu {

struct TractionControllerConfig {
  DriveLayout layout = DriveLayout::kRear;
  double slip_target = 0.10;  // slip above which torque is reduced
  // Tuned for the 10 ms wheel-speed and torque frames, whose phases make 5 to 15 ms
  // from a wheel-speed sample to the torque it causes (plus both holds), and a road
  // wheel of r^2 / J ~ 0.1 m^2/(kg m^2): crossover ~10 rad/s, integral zero at ~5 rad/s.
  // Three times these gains cycle between zero and full torque at the worst phase
  // (measured with the twin-track model on a 0.3 road).
  double kp_Nm_per_mps = 100.0;          // torque reduction per m/s of wheel speed above target
  double ki_Nm_per_m = 500.0;            // per m/s-second above target
  double min_reference_speed_mps = 1.0;  // below this, slip is referred to this speed
};

class TractionController {
 public:
  explicit TractionController(
      const TractionControllerConfig& config);  // throws std::invalid_argument
  // requested: torque per wheel [Nm] as the driver/speed controller asks; returns
  // the limited torque. Non-driven wheels and braking torques pass unchanged.
  PerWheelTorque update(const PerWheelTorque& requested_Nm, const WheelSpeeds& speeds_mps,
                        double dt_s) noexcept;
  // Slip of each wheel in the last update (0 for the reference wheels).
  const std::array<double, kWheels>& slip() const noexcept { return slip_; }
  bool active() const noexcept { return active_; }  // reduced some torque in the last update
  void reset() noexcept;

 private:
  TractionControllerConfig config_;
  std::array<double, kWheels> integral_Nm_{};
  std::array<double, kWheels> slip_{};
  bool active_ = false;
};

}  // namespace hil::ecu
