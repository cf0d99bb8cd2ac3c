#pragma once
// What the emulated ECU does each period: turns the simulator's feedback into a
// command. Modes: idle (zero torque), speed (PI speed hold), launch (full torque
// on the driven wheels), each optionally through the traction controller.
// A stale or missing wheel-speed feedback commands zero torque, as a real ECU would.
#include <cstdint>
#include <optional>

#include "ecu_link.hpp"
#include "speed_controller.hpp"
#include "traction_controller.hpp"

namespace hil::ecu {

enum class BehaviourMode { kIdle, kSpeed, kLaunch };

struct BehaviourConfig {
  BehaviourMode mode = BehaviourMode::kIdle;
  DriveLayout layout = DriveLayout::kRear;
  double target_speed_mps = 20.0;
  double launch_torque_Nm = 800.0;  // per driven wheel
  bool traction_control = false;
  SpeedControllerConfig speed{};
  TractionControllerConfig traction{};
  double feedback_timeout_s = 0.1;  // wheel speeds older than this: zero torque
  double brake_front_share = 0.6;   // of a negative (braking) total torque
};

class Behaviour {
 public:
  explicit Behaviour(const BehaviourConfig& config);  // throws std::invalid_argument
  // now_ns on the clock of SimFeedback's receive times.
  EcuCommand update(const SimFeedback& feedback, std::int64_t now_ns, double dt_s) noexcept;
  // Speed the controllers use: reference speed from the wheel speeds.
  double measured_speed_mps() const noexcept { return measured_speed_mps_; }
  std::uint64_t stale_feedback_ticks() const noexcept { return stale_ticks_; }
  const TractionController& traction() const noexcept { return traction_; }
  std::uint64_t traction_active_ticks() const noexcept { return traction_active_ticks_; }

 private:
  EcuCommand distribute(double total_torque_Nm) const noexcept;

  BehaviourConfig config_;
  SpeedController speed_;
  TractionController traction_;
  double measured_speed_mps_ = 0.0;
  std::uint64_t stale_ticks_ = 0;
  std::uint64_t traction_active_ticks_ = 0;
};

}  // namespace hil::ecu
