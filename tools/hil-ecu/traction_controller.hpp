#pragma once
// Traction control of the emulated ECU: limits the longitudinal slip of each
// driven wheel by reducing its torque. The reference (vehicle) speed comes from
// the non-driven wheels; slip = (v_wheel - v_ref) / max(v_ref, v_min). Per
// driven wheel a PI on (slip - target) computes a torque reduction in
// [0, requested torque], so the controller can only take torque away.
#include <array>
#include <cstddef>

#include "wheels.hpp"

namespace hil::ecu {

struct TractionControllerConfig {
  DriveLayout layout = DriveLayout::kRear;
  double slip_target = 0.10;             // slip above which torque is reduced
  double kp_Nm = 4000.0;                 // torque reduction per unit slip above target
  double ki_Nm_per_s = 20000.0;          // per unit slip-second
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
