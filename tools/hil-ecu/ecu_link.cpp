#include "ecu_link.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace hil::ecu {

namespace {

constexpr std::array<const char*, kWheels> kWheelSuffix = {"FL", "FR", "RL", "RR"};
constexpr double kKphToMps = 1.0 / 3.6;
constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr std::size_t kMaxTimeoutEdges = 4096;

const dbc::Message& find_message(const dbc::Database& database, const char* name) {
  if (const auto* message = database.find(name)) return *message;
  throw std::invalid_argument(std::string("DBC has no message ") + name +
                              " (hil-ecu speaks the default interface, config/hil.dbc)");
}

std::optional<dbc::E2eConfig> e2e_for(const E2eSettings& settings, const std::string& name) {
  const auto it = settings.find(name);
  if (it == settings.end()) return std::nullopt;
  return it->second;
}

}  // namespace

EcuLink::EcuLink(const dbc::Database& database, const E2eSettings& e2e)
    : database_(&database), faults_({"ECU_TorqueCmd", "ECU_BrakeCmd", "ECU_SteerCmd"}) {
  constexpr std::array<const char*, kCommandMessages> kTxNames = {"ECU_TorqueCmd", "ECU_BrakeCmd",
                                                                  "ECU_SteerCmd"};
  for (std::size_t m = 0; m < kCommandMessages; ++m) {
    const auto& message = find_message(database, kTxNames[m]);
    tx_[m].emplace(message, e2e_for(e2e, message.name));
    cycle_ms_[m] = message.cycle_time_ms.value_or(10);
    if (cycle_ms_[m] == 0) cycle_ms_[m] = 10;
    next_due_ms_[m] = static_cast<std::int64_t>(m);
  }
  for (std::size_t w = 0; w < kWheels; ++w) {
    torque_signal_[w] = tx_[kTorque]->signal(std::string("TorqueCmd_") + kWheelSuffix[w]);
    brake_signal_[w] = tx_[kBrake]->signal(std::string("BrakeCmd_") + kWheelSuffix[w]);
  }
  torque_counter_signal_ = tx_[kTorque]->signal("TorqueCmd_Counter");
  steer_front_signal_ = tx_[kSteer]->signal("SteerCmd_FrontAngle");
  steer_rear_signal_ = tx_[kSteer]->signal("SteerCmd_RearAngle");
  steer_mode_signal_ = tx_[kSteer]->signal("SteerCmd_Mode");

  constexpr std::array<const char*, kSimMessages> kRxNames = {
      "SIM_WheelSpeeds", "SIM_Imu1", "SIM_Imu2", "SIM_VehicleState", "SIM_Status"};
  for (std::size_t m = 0; m < kSimMessages; ++m) {
    const auto& message = find_message(database, kRxNames[m]);
    rx_[m].emplace(message, e2e_for(e2e, message.name));
  }
  for (std::size_t w = 0; w < kWheels; ++w) {
    wheel_speed_signal_[w] =
        rx_[kWheelSpeeds]->signal(std::string("WheelSpeed_") + kWheelSuffix[w]);
  }
  accel_x_ = rx_[kImu1]->signal("Imu_AccelX");
  accel_y_ = rx_[kImu1]->signal("Imu_AccelY");
  yaw_rate_ = rx_[kImu1]->signal("Imu_YawRate");
  accel_z_ = rx_[kImu2]->signal("Imu_AccelZ");
  roll_rate_ = rx_[kImu2]->signal("Imu_RollRate");
  pitch_rate_ = rx_[kImu2]->signal("Imu_PitchRate");
  vehicle_speed_ = rx_[kVehicleState]->signal("VehicleSpeed");
  echo_ = rx_[kStatus]->signal("EchoCounter");
  sim_state_ = rx_[kStatus]->signal("SimState");
  tick_ = rx_[kStatus]->signal("TickCounter");
  misses_ = rx_[kStatus]->signal("DeadlineMisses");
  rejected_ = rx_[kStatus]->signal("RxRejected");
  latency_ = rx_[kStatus]->signal("LoopLatencyMax");
  timed_out_ = rx_[kStatus]->signal("InputsTimedOut");
  timeout_edges_.reserve(kMaxTimeoutEdges);
}

void EcuLink::check_fault(const Fault& fault) const {
  if (fault.kind != FaultKind::kUnknownIdBurst) return;
  for (std::uint32_t id = fault.first_id; id < fault.first_id + fault.count; ++id) {
    if (const auto* message = database_->find(id, false)) {
      throw std::invalid_argument("unknown-ids: id " + std::to_string(id) + " is " + message->name +
                                  " in the DBC; choose another id= range");
    }
  }
}

void EcuLink::set_command(const EcuCommand& command) noexcept {
  for (std::size_t w = 0; w < kWheels; ++w) {
    tx_[kTorque]->set(torque_signal_[w], command.drive_torque_Nm[w]);
    tx_[kBrake]->set(brake_signal_[w], std::max(0.0, command.brake_torque_Nm[w]));
  }
  tx_[kSteer]->set(steer_front_signal_, command.steer_front_rad / kDegToRad);
  tx_[kSteer]->set(steer_rear_signal_, command.steer_rear_rad / kDegToRad);
  tx_[kSteer]->set(steer_mode_signal_, static_cast<double>(command.steer_mode));
}

void EcuLink::transmit_due(can::Bus& bus, std::int64_t elapsed_ms, std::int64_t now_ns) noexcept {
  for (std::size_t m = 0; m < kCommandMessages; ++m) {
    // Phase-staggered by one ms per message so that they do not leave in one burst.
    // A late tick sends a due message once and moves on to its next future due time:
    // never a burst of catch-up frames.
    if (elapsed_ms < next_due_ms_[m]) continue;
    const auto cycle = static_cast<std::int64_t>(cycle_ms_[m]);
    next_due_ms_[m] += cycle * ((elapsed_ms - next_due_ms_[m]) / cycle + 1);
    if (!faults_.before_build(m, elapsed_ms, tx_[m]->e2e())) continue;
    can::Frame frame = tx_[m]->build();
    faults_.after_build(m, frame);
    if (bus.send(frame) == can::SendResult::kSent) {
      ++counters_.tx_frames;
      last_sent_ns_[m] = now_ns;
      if (m == kTorque) {
        last_torque_counter_ =
            static_cast<std::uint8_t>(tx_[kTorque]->e2e() ? tx_[kTorque]->e2e()->counter() : 0);
      }
    } else {
      ++counters_.tx_not_sent;
    }
  }
  can::Frame burst;
  while (faults_.next_burst_frame(burst)) {
    if (bus.send(burst) == can::SendResult::kSent) {
      ++counters_.tx_frames;
    } else {
      ++counters_.tx_not_sent;
    }
  }
}

void EcuLink::receive(can::Bus& bus, std::int64_t now_ns) noexcept {
  for (;;) {
    const std::size_t n = bus.receive(rx_buffer_);
    for (std::size_t i = 0; i < n; ++i) {
      const can::Frame& frame = rx_buffer_[i];
      ++counters_.rx_frames;
      bool known = false;
      for (std::size_t m = 0; m < kSimMessages; ++m) {
        const auto& message = rx_[m]->message();
        if (message.id != frame.id || message.extended != frame.extended) continue;
        known = true;
        if (rx_[m]->accept(frame)) {
          decode(static_cast<SimMessage>(m), now_ns);
        } else if (rx_[m]->last_status() == dbc::E2eStatus::kSyncing) {
          ++counters_.rx_sync_held;
        } else {
          ++counters_.rx_rejected;
        }
      }
      if (!known) ++counters_.rx_ignored;
    }
    if (n < rx_buffer_.size()) break;
  }
}

void EcuLink::decode(SimMessage message, std::int64_t at_ns) noexcept {
  const RxMessage& rx = *rx_[message];
  switch (message) {
    case kWheelSpeeds:
      for (std::size_t w = 0; w < kWheels; ++w) {
        feedback_.wheel_speed_mps[w] = rx.value(wheel_speed_signal_[w]) * kKphToMps;
      }
      feedback_.wheel_speeds_ns = at_ns;
      break;
    case kImu1:
      feedback_.accel_x_mps2 = rx.value(accel_x_);
      feedback_.accel_y_mps2 = rx.value(accel_y_);
      feedback_.yaw_rate_radps = rx.value(yaw_rate_) * kDegToRad;
      feedback_.imu_ns = at_ns;
      break;
    case kImu2:
      feedback_.accel_z_mps2 = rx.value(accel_z_);
      feedback_.roll_rate_radps = rx.value(roll_rate_) * kDegToRad;
      feedback_.pitch_rate_radps = rx.value(pitch_rate_) * kDegToRad;
      break;
    case kVehicleState:
      feedback_.vehicle_speed_mps = rx.value(vehicle_speed_) * kKphToMps;
      feedback_.vehicle_state_ns = at_ns;
      break;
    case kStatus: {
      ++counters_.status_frames;
      const auto timed_out = static_cast<std::uint8_t>(rx.raw(timed_out_));
      if (feedback_.status_ns >= 0 && timed_out != feedback_.inputs_timed_out &&
          timeout_edges_.size() < kMaxTimeoutEdges) {
        timeout_edges_.push_back({at_ns, static_cast<std::uint16_t>(rx.raw(tick_)), timed_out});
      }
      const auto echo = static_cast<std::uint8_t>(rx.raw(echo_));
      if (feedback_.status_ns < 0 || echo != feedback_.echo_counter) {
        echo_first_tick_[echo & 0x0F] = static_cast<std::int32_t>(rx.raw(tick_));
      }
      feedback_.echo_counter = static_cast<std::uint8_t>(rx.raw(echo_));
      feedback_.sim_state = static_cast<std::uint8_t>(rx.raw(sim_state_));
      feedback_.tick_counter = static_cast<std::uint16_t>(rx.raw(tick_));
      feedback_.deadline_misses = static_cast<std::uint16_t>(rx.raw(misses_));
      feedback_.rx_rejected = static_cast<std::uint8_t>(rx.raw(rejected_));
      feedback_.inputs_timed_out = timed_out;
      feedback_.loop_latency_max_us = rx.value(latency_);
      feedback_.status_ns = at_ns;
      break;
    }
    case kSimMessages:
      break;
  }
}

}  // namespace hil::ecu
