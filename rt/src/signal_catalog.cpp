#include "signal_catalog.hpp"

#include <array>
#include <numbers>

namespace hil::rt {
namespace {

using D = Dimension;
using E = Encoding;
using I = InputTarget;
using K = OutputKind;
using O = OutputSource;

constexpr std::array kInputs{
    InputInfo{I::kSteerFL, "steer_fl", D::kAngle},
    InputInfo{I::kSteerFR, "steer_fr", D::kAngle},
    InputInfo{I::kSteerRL, "steer_rl", D::kAngle},
    InputInfo{I::kSteerRR, "steer_rr", D::kAngle},
    InputInfo{I::kSteerFront, "steer_front", D::kAngle},
    InputInfo{I::kSteerRear, "steer_rear", D::kAngle},
    InputInfo{I::kSteerMode, "steer_mode", D::kNone},
    InputInfo{I::kDriveFL, "drive_torque_fl", D::kTorque},
    InputInfo{I::kDriveFR, "drive_torque_fr", D::kTorque},
    InputInfo{I::kDriveRL, "drive_torque_rl", D::kTorque},
    InputInfo{I::kDriveRR, "drive_torque_rr", D::kTorque},
    InputInfo{I::kBrakeFL, "brake_torque_fl", D::kTorque},
    InputInfo{I::kBrakeFR, "brake_torque_fr", D::kTorque},
    InputInfo{I::kBrakeRL, "brake_torque_rl", D::kTorque},
    InputInfo{I::kBrakeRR, "brake_torque_rr", D::kTorque},
};

// Expected ranges: what a passenger car does on a test track, with margin.
// 70 m/s = 252 km/h; 2 rad/s = 115 deg/s; 20 m/s^2 = 2 g.
constexpr double kPi = std::numbers::pi;
constexpr std::array kOutputs{
    OutputInfo{O::kWheelSpeedFL, "wheel_speed_fl", D::kSpeed, 0.0, 70.0, E::kSaturate, K::kMeasurement},
    OutputInfo{O::kWheelSpeedFR, "wheel_speed_fr", D::kSpeed, 0.0, 70.0, E::kSaturate, K::kMeasurement},
    OutputInfo{O::kWheelSpeedRL, "wheel_speed_rl", D::kSpeed, 0.0, 70.0, E::kSaturate, K::kMeasurement},
    OutputInfo{O::kWheelSpeedRR, "wheel_speed_rr", D::kSpeed, 0.0, 70.0, E::kSaturate, K::kMeasurement},
    OutputInfo{O::kWheelOmegaFL, "wheel_omega_fl", D::kAngularRate, 0.0, 250.0, E::kSaturate, K::kMeasurement},
    OutputInfo{O::kWheelOmegaFR, "wheel_omega_fr", D::kAngularRate, 0.0, 250.0, E::kSaturate, K::kMeasurement},
    OutputInfo{O::kWheelOmegaRL, "wheel_omega_rl", D::kAngularRate, 0.0, 250.0, E::kSaturate, K::kMeasurement},
    OutputInfo{O::kWheelOmegaRR, "wheel_omega_rr", D::kAngularRate, 0.0, 250.0, E::kSaturate, K::kMeasurement},
    OutputInfo{O::kAccelX, "accel_x", D::kAcceleration, -20.0, 20.0, E::kSaturate, K::kMeasurement},
    OutputInfo{O::kAccelY, "accel_y", D::kAcceleration, -20.0, 20.0, E::kSaturate, K::kMeasurement},
    OutputInfo{O::kAccelZ, "accel_z", D::kAcceleration, 0.0, 20.0, E::kSaturate, K::kMeasurement},
    OutputInfo{O::kRollRate, "roll_rate", D::kAngularRate, -2.0, 2.0, E::kSaturate, K::kMeasurement},
    OutputInfo{O::kPitchRate, "pitch_rate", D::kAngularRate, -2.0, 2.0, E::kSaturate, K::kMeasurement},
    OutputInfo{O::kYawRate, "yaw_rate", D::kAngularRate, -2.0, 2.0, E::kSaturate, K::kMeasurement},
    OutputInfo{O::kVehicleSpeed, "vehicle_speed", D::kSpeed, 0.0, 70.0, E::kSaturate, K::kMeasurement},
    OutputInfo{O::kVelocityX, "velocity_x", D::kSpeed, -20.0, 70.0, E::kSaturate, K::kMeasurement},
    OutputInfo{O::kVelocityY, "velocity_y", D::kSpeed, -20.0, 20.0, E::kSaturate, K::kMeasurement},
    OutputInfo{O::kRoll, "roll", D::kAngle, -0.5, 0.5, E::kSaturate, K::kMeasurement},
    OutputInfo{O::kPitch, "pitch", D::kAngle, -0.5, 0.5, E::kSaturate, K::kMeasurement},
    OutputInfo{O::kYaw, "yaw", D::kAngle, -kPi, kPi, E::kSaturate, K::kMeasurement},
    OutputInfo{O::kSimState, "sim_state", D::kNone, 0.0, 4.0, E::kSaturate, K::kDiagnostic},
    OutputInfo{O::kEchoCounter, "echo_counter", D::kNone, 0.0, 0.0, E::kWrap, K::kDiagnostic},
    OutputInfo{O::kTickCounter, "tick_counter", D::kNone, 0.0, 0.0, E::kWrap, K::kDiagnostic},
    OutputInfo{O::kDeadlineMisses, "deadline_misses", D::kNone, 0.0, 0.0, E::kWrap, K::kDiagnostic},
    OutputInfo{O::kRxRejected, "rx_rejected", D::kNone, 0.0, 0.0, E::kWrap, K::kDiagnostic},
    OutputInfo{O::kLoopLatencyMax, "loop_latency_max", D::kTime, 0.0, 1e-3, E::kSaturate, K::kDiagnostic},
    OutputInfo{O::kInputsTimedOut, "inputs_timed_out", D::kNone, 0.0, 0.0, E::kSaturate, K::kDiagnostic},
};

}  // namespace

std::span<const InputInfo> input_catalog() { return kInputs; }
std::span<const OutputInfo> output_catalog() { return kOutputs; }

const InputInfo* find_input(std::string_view name) {
  for (const InputInfo& i : kInputs) {
    if (i.name == name) return &i;
  }
  return nullptr;
}

const OutputInfo* find_output(std::string_view name) {
  for (const OutputInfo& o : kOutputs) {
    if (o.name == name) return &o;
  }
  return nullptr;
}

const InputInfo& info(InputTarget target) { return kInputs[static_cast<std::size_t>(target)]; }
const OutputInfo& info(OutputSource source) { return kOutputs[static_cast<std::size_t>(source)]; }

std::string_view to_string(InputTarget target) { return info(target).name; }
std::string_view to_string(OutputSource source) { return info(source).name; }

// info() indexes the tables by enum value: keep them in enum order.
static_assert([] {
  for (std::size_t i = 0; i < kInputs.size(); ++i) {
    if (static_cast<std::size_t>(kInputs[i].target) != i) return false;
  }
  for (std::size_t i = 0; i < kOutputs.size(); ++i) {
    if (static_cast<std::size_t>(kOutputs[i].source) != i) return false;
  }
  return kInputs.size() == static_cast<std::size_t>(InputTarget::kBrakeRR) + 1 &&
         kOutputs.size() == static_cast<std::size_t>(OutputSource::kInputsTimedOut) + 1;
}());

}  // namespace hil::rt
