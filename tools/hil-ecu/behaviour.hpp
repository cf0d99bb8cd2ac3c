#pragma once
// What the emulated ECU does each period: turns the simulator's feedback into a
// command. Modes: idle (zero torque), speed (PI speed hold), launch (full torque
// on the driven wheels), scenario (a driver manoeuvre of hil::model's manoeuvre
// library: first the speed PI brings the car to the scenario's initial speed and
// holds it for approach_hold_s, then the manoeuvre runs from its t = 0, then the
// ECU coasts), each optionally through the traction controller.
// A stale or missing wheel-speed feedback commands zero torque, as a real ECU would.
#include <cstdint>
#include <optional>

#include "ecu_link.hpp"
#include "hil/model/manoeuvre.hpp"
#include "speed_controller.hpp"
#include "traction_controller.hpp"

namespace hil::ecu {

enum class BehaviourMode { kIdle, kSpeed, kLaunch, kScenario };

struct BehaviourConfig {
  BehaviourMode mode = BehaviourMode::kIdle;
  DriveLayout layout = DriveLayout::kRear;
  double target_speed_mps = 20.0;
  double launch_torque_Nm = 800.0;  // per driven wheel
  bool traction_control = false;
  SpeedControllerConfig speed{};
  TractionControllerConfig traction{};
  double feedback_timeout_s = 0.1;              // wheel speeds older than this: zero torque
  double brake_front_share = 0.6;               // of a negative (braking) total torque
  std::optional<model::ScenarioSpec> scenario;  // kScenario
  double approach_tolerance = 0.02;  // scenario: initial speed reached within this fraction
  double approach_hold_s = 1.0;      // ... for this long before the manoeuvre starts
};

enum class ScenarioPhase { kApproach, kManoeuvre, kDone };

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
  ScenarioPhase scenario_phase() const noexcept { return phase_; }
  // When the manoeuvre started, on now_ns's clock (-1: not yet).
  std::int64_t manoeuvre_start_ns() const noexcept { return manoeuvre_start_ns_; }

 private:
  EcuCommand distribute(double total_torque_Nm) const noexcept;
  EcuCommand scenario(const SimFeedback& feedback, std::int64_t now_ns, double dt_s) noexcept;

  BehaviourConfig config_;
  SpeedController speed_;
  TractionController traction_;
  double measured_speed_mps_ = 0.0;
  std::uint64_t stale_ticks_ = 0;
  std::uint64_t traction_active_ticks_ = 0;
  std::optional<model::Manoeuvre> manoeuvre_;
  ScenarioPhase phase_ = ScenarioPhase::kApproach;
  std::int64_t in_band_since_ns_ = -1;
  std::int64_t manoeuvre_start_ns_ = -1;
};

}  // namespace hil::ecu
