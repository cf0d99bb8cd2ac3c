#pragma once
// hil.yaml as read: the signal map (which DBC signal drives which model input,
// which model output fills which transmitted signal), E2E per message, timeouts
// and fallbacks, the loop, the bus and the restbus. load_sim_config() checks the
// YAML itself (keys, types, names); validate_sim_config() in engine.hpp checks it
// against the DBC. Both throw ConfigError naming the file and line.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hil/dbc/e2e.hpp"
#include "hil/rt/config_error.hpp"

namespace hil::rt {

// Model inputs a received signal can drive (the `input:` key).
enum class InputTarget : std::uint8_t {
  kSteerFL,
  kSteerFR,
  kSteerRL,
  kSteerRR,  // road-wheel angle of one wheel
  kSteerFront,
  kSteerRear,  // road-wheel angle of both wheels of an axle
  kSteerMode,  // 0 front only (rear held at 0), 1 front and rear, 2 hold
  kDriveFL,
  kDriveFR,
  kDriveRL,
  kDriveRR,  // drive torque
  kBrakeFL,
  kBrakeFR,
  kBrakeRL,
  kBrakeRR,  // brake torque
};

// Values a transmitted signal can carry (the `output:` key).
enum class OutputSource : std::uint8_t {
  kWheelSpeedFL,
  kWheelSpeedFR,
  kWheelSpeedRL,
  kWheelSpeedRR,  // omega * r
  kWheelOmegaFL,
  kWheelOmegaFR,
  kWheelOmegaRL,
  kWheelOmegaRR,  // wheel spin
  kAccelX,
  kAccelY,
  kAccelZ,  // IMU specific force, body axes
  kRollRate,
  kPitchRate,
  kYawRate,       // body rates
  kVehicleSpeed,  // speed over ground
  kVelocityX,
  kVelocityY,  // body velocity
  kRoll,
  kPitch,
  kYaw,             // Euler angles; yaw wrapped to (-180, 180] deg
  kSimState,        // SimState value table: 1 Running, 2 Paused, 3 Fault, 4 EcuTimeout
  kEchoCounter,     // counter of the last accepted frame of the input message `echo`
  kTickCounter,     // loop tick (deadline index), wraps
  kDeadlineMisses,  // missed deadlines since start, wraps
  kRxRejected,      // rejected frames since start (all causes), wraps
  kLoopLatencyMax,  // largest wake-up latency since this message was last sent
  kInputsTimedOut,  // bit i: inputs[i] is in timeout
};

struct SensorRealism {  // in the transmitted signal's unit
  double bias = 0.0;
  double noise_std = 0.0;  // Gaussian
  std::uint64_t seed = 0;  // 0: derived from the signal's position in the file
  std::uint32_t delay_ticks = 0;
};

struct InputSignalConfig {
  std::string signal;
  InputTarget target = InputTarget::kDriveFL;
  std::string unit;  // empty: the DBC's unit
  int line = 0;
};

struct InputMessageConfig {
  std::string message;
  std::optional<double> timeout_ms;  // default: 3.5 cycle times from the DBC
  dbc::E2eConfig e2e;
  std::vector<InputSignalConfig> signals;
  int line = 0;
  int e2e_line = 0;
};

struct OutputSignalConfig {
  std::string signal;
  OutputSource source = OutputSource::kVehicleSpeed;
  std::string unit;          // empty: the DBC's unit
  std::string echo_message;  // for echo_counter: the input message whose counter is echoed
  std::optional<double> range_min, range_max;  // the output's expected range, signal unit
  SensorRealism realism;
  int line = 0;
};

struct OutputMessageConfig {
  std::string message;
  std::optional<double> cycle_ms;  // default: GenMsgCycleTime
  std::optional<double> phase_ms;  // default: staggered by one period per message
  dbc::E2eConfig e2e;
  std::vector<OutputSignalConfig> signals;
  int line = 0;
  int e2e_line = 0;
};

enum class BrakeFallback : std::uint8_t { kHold, kRelease, kApply };

struct FallbackConfig {
  double torque_ramp_Nm_per_s = 5000.0;
  BrakeFallback brake = BrakeFallback::kHold;
  double brake_apply_Nm = 0.0;
};

struct LoopSettings {
  std::int64_t period_ns = 1'000'000;
  int priority = 80;
  int cpu = -1;
  std::uint32_t fault_after_consecutive_misses = 10;
  std::uint32_t max_step_periods = 10;
};

struct SimConfig {
  std::filesystem::path file;          // this YAML, named in error messages
  std::filesystem::path dbc_file;      // resolved against the YAML's folder
  std::filesystem::path vehicle_file;  // resolved against the YAML's folder
  double initial_speed_mps = 0.0;
  double road_friction = 1.0;  // scales every tire's friction (0.3: wet or snow, 0.1: ice)
  LoopSettings loop;
  std::string interface = "vcan0";
  std::string simulator_node = "SIM";
  std::vector<std::string> simulated_nodes;
  FallbackConfig fallback;
  std::vector<InputMessageConfig> inputs;
  std::vector<OutputMessageConfig> outputs;
};

SimConfig load_sim_config(const std::filesystem::path& yaml_file);
// The same from text; file_name is used for messages and to resolve relative paths.
SimConfig parse_sim_config(std::string_view yaml_text, const std::filesystem::path& file_name);

std::string_view to_string(InputTarget target);
std::string_view to_string(OutputSource source);

}  // namespace hil::rt
