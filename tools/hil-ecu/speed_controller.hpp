#pragma once
// Vehicle speed controller of the emulated ECU: PI on the speed error, its
// output a total wheel torque (positive drives, negative brakes). Conditional
// integration keeps the integrator from winding up while the output saturates.
#include <optional>

namespace hil::ecu {

struct SpeedControllerConfig {
  double kp_Nm_per_mps = 400.0;         // total wheel torque per m/s of speed error
  double ki_Nm_per_m = 80.0;            // per m of integrated speed error
  double drive_torque_max_Nm = 1200.0;  // sum over the driven wheels
  double brake_torque_max_Nm = 3000.0;  // sum over all wheels
};

class SpeedController {
 public:
  explicit SpeedController(const SpeedControllerConfig& config);  // throws std::invalid_argument
  // Returns the total wheel torque request [Nm]: > 0 drive, < 0 brake.
  double update(double target_speed_mps, double measured_speed_mps, double dt_s) noexcept;
  void reset() noexcept { integral_Nm_ = 0.0; }
  double integral_Nm() const noexcept { return integral_Nm_; }

 private:
  SpeedControllerConfig config_;
  double integral_Nm_ = 0.0;
};

}  // namespace hil::ecu
