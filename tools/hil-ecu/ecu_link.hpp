#pragma once
// The emulated ECU's side of the default interface (config/hil.dbc): sends
// ECU_TorqueCmd, ECU_BrakeCmd and ECU_SteerCmd on their DBC cycle times with
// counters and checksums (and the faults asked for), and reads the simulator's
// wheel-speed, IMU, vehicle-state and status frames, checking theirs.
// Allocation happens in the constructor only.
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "e2e_settings.hpp"
#include "fault_injector.hpp"
#include "hil/can/bus.hpp"
#include "hil/dbc/database.hpp"
#include "protected_message.hpp"
#include "wheels.hpp"

namespace hil::ecu {

enum class SteerMode : std::uint8_t { kFrontOnly = 0, kFrontAndRear = 1, kHold = 2 };

struct EcuCommand {
  PerWheelTorque drive_torque_Nm{};
  PerWheelTorque brake_torque_Nm{};  // >= 0
  double steer_front_rad = 0.0;      // road-wheel angle, positive to the left
  double steer_rear_rad = 0.0;
  SteerMode steer_mode = SteerMode::kFrontOnly;
};

// Latest accepted values from the simulator; *_ns: receive time (-1: never).
struct SimFeedback {
  WheelSpeeds wheel_speed_mps{};
  std::int64_t wheel_speeds_ns = -1;
  double accel_x_mps2 = 0.0, accel_y_mps2 = 0.0, accel_z_mps2 = 0.0;
  double yaw_rate_radps = 0.0, roll_rate_radps = 0.0, pitch_rate_radps = 0.0;
  std::int64_t imu_ns = -1;
  double vehicle_speed_mps = 0.0;
  std::int64_t vehicle_state_ns = -1;
  // SIM_Status
  std::uint8_t echo_counter = 0;
  std::uint8_t sim_state = 0;
  std::uint16_t tick_counter = 0;
  std::uint16_t deadline_misses = 0;
  std::uint8_t rx_rejected = 0;
  std::uint8_t inputs_timed_out = 0;
  double loop_latency_max_us = 0.0;
  std::int64_t status_ns = -1;
};

struct LinkCounters {
  std::uint64_t tx_frames = 0;
  std::uint64_t tx_not_sent = 0;  // bus refused (dropped, invalid, queued)
  std::uint64_t rx_frames = 0;
  std::uint64_t rx_rejected = 0;  // simulator frames failing length/checksum/counter
  std::uint64_t rx_sync_held = 0;  // valid frames held back while the counter check synchronised
  std::uint64_t rx_ignored = 0;   // ids the ECU does not read
  std::uint64_t status_frames = 0;
};

// A change of SIM_Status.InputsTimedOut, with when the ECU saw it.
struct TimeoutEdge {
  std::int64_t at_ns = 0;
  std::uint16_t tick = 0;  // SIM_Status.TickCounter of the frame that showed the change
  std::uint8_t inputs_timed_out = 0;
};

class EcuLink {
 public:
  enum CommandMessage : std::size_t { kTorque = 0, kBrake = 1, kSteer = 2, kCommandMessages = 3 };

  // database must outlive the link. Throws std::invalid_argument (missing message
  // or signal, bad E2E settings).
  EcuLink(const dbc::Database& database, const E2eSettings& e2e);

  void set_command(const EcuCommand& command) noexcept;
  // Sends the command messages due at elapsed_ms (ms since the start, one call per ms;
  // after a late call each overdue message is sent once), plus any unknown-id burst frames. now_ns:
  // the time recorded for the frames.
  void transmit_due(can::Bus& bus, std::int64_t elapsed_ms, std::int64_t now_ns) noexcept;
  // Drains the bus; now_ns is recorded as the receive time (one clock for sends and receives).
  void receive(can::Bus& bus, std::int64_t now_ns) noexcept;

  FaultInjector& faults() noexcept { return faults_; }
  // Ids an unknown-id burst must not use; throws std::invalid_argument.
  void check_fault(const Fault& fault) const;

  const SimFeedback& feedback() const noexcept { return feedback_; }
  const LinkCounters& counters() const noexcept { return counters_; }
  std::uint32_t cycle_ms(CommandMessage message) const noexcept { return cycle_ms_[message]; }
  // Last TorqueCmd counter sent and when (-1: none yet).
  std::uint8_t last_torque_counter() const noexcept { return last_torque_counter_; }
  std::int64_t last_sent_ns(CommandMessage message) const noexcept {
    return last_sent_ns_[message];
  }
  const std::vector<TimeoutEdge>& timeout_edges() const noexcept { return timeout_edges_; }
  // SIM_Status.TickCounter when EchoCounter last changed to `counter` (-1: not seen):
  // the simulator's tick that accepted that TorqueCmd, on the simulator's own clock.
  std::int32_t echo_first_tick(std::uint8_t counter) const noexcept {
    return echo_first_tick_[counter & 0x0F];
  }

 private:
  const dbc::Database* database_;
  std::array<std::optional<TxMessage>, kCommandMessages> tx_;
  std::array<std::uint32_t, kCommandMessages> cycle_ms_{};
  std::array<std::int64_t, kCommandMessages> last_sent_ns_{-1, -1, -1};
  std::array<std::int64_t, kCommandMessages> next_due_ms_{};
  std::uint8_t last_torque_counter_ = 0;
  std::size_t torque_counter_signal_ = 0;
  std::array<std::size_t, kWheels> torque_signal_{}, brake_signal_{};
  std::size_t steer_front_signal_ = 0, steer_rear_signal_ = 0, steer_mode_signal_ = 0;

  enum SimMessage : std::size_t {
    kWheelSpeeds = 0,
    kImu1,
    kImu2,
    kVehicleState,
    kStatus,
    kSimMessages
  };
  std::array<std::optional<RxMessage>, kSimMessages> rx_;
  std::array<std::size_t, kWheels> wheel_speed_signal_{};
  std::size_t accel_x_ = 0, accel_y_ = 0, yaw_rate_ = 0, accel_z_ = 0, roll_rate_ = 0,
              pitch_rate_ = 0, vehicle_speed_ = 0;
  std::size_t echo_ = 0, sim_state_ = 0, tick_ = 0, misses_ = 0, rejected_ = 0, latency_ = 0,
              timed_out_ = 0;

  void decode(SimMessage message, std::int64_t at_ns) noexcept;

  FaultInjector faults_;
  SimFeedback feedback_;
  LinkCounters counters_;
  std::vector<TimeoutEdge> timeout_edges_;
  std::array<std::int32_t, 16> echo_first_tick_{-1, -1, -1, -1, -1, -1, -1, -1,
                                                -1, -1, -1, -1, -1, -1, -1, -1};
  std::array<can::Frame, 64> rx_buffer_{};
};

}  // namespace hil::ecu
