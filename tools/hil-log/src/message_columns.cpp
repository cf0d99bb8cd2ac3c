#include "message_columns.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <functional>
#include <variant>

#include "hil/hil_can_frame_t.hpp"
#include "hil/hil_state_t.hpp"
#include "hil/hil_stats_t.hpp"

namespace hil::log {
namespace {

using Value = std::variant<std::int64_t, double, std::string>;

void write_value(std::ostream& out, const std::string& text) { out << text; }

// Shortest text that reads back to the same value, so a CSV keeps every bit.
template <typename Number>
void write_value(std::ostream& out, Number number) {
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), number);
  out.write(buffer.data(), result.ptr - buffer.data());
}

template <typename Message>
class Table final : public MessageColumns {
 public:
  using Getter = std::function<Value(const Message&)>;

  explicit Table(std::string_view type) : type_(type) {}

  template <typename Field>
  void add(std::string name, Field Message::*field) {
    add_getter(std::move(name), [field](const Message& m) { return as_value(m.*field); });
  }
  template <typename Field, std::size_t N>
  void add_array(const std::string& name, Field (Message::*field)[N],
                 const std::array<const char*, N>& suffixes) {
    for (std::size_t i = 0; i < N; ++i) {
      add_getter(name + "_" + suffixes[i],
                 [field, i](const Message& m) { return as_value((m.*field)[i]); });
    }
  }
  template <typename Field, std::size_t N>
  void add_indexed(const std::string& name, Field (Message::*field)[N]) {
    for (std::size_t i = 0; i < N; ++i) {
      add_getter(name + "_" + std::to_string(i),
                 [field, i](const Message& m) { return as_value((m.*field)[i]); });
    }
  }
  void add_getter(std::string name, Getter getter) {
    names_.push_back(std::move(name));
    getters_.push_back(std::move(getter));
  }

  std::string_view type_name() const override { return type_; }
  const std::vector<std::string>& names() const override { return names_; }

  bool decode(std::span<const std::uint8_t> data) override {
    const int size = static_cast<int>(data.size());
    return message_.decode(data.data(), 0, size) == size;
  }

  void write(std::ostream& out, std::size_t column) const override {
    std::visit([&out](const auto& v) { write_value(out, v); }, getters_[column](message_));
  }

 private:
  template <typename Field>
  static Value as_value(const Field& field) {
    if constexpr (std::is_floating_point_v<Field>) {
      return static_cast<double>(field);
    } else {
      return static_cast<std::int64_t>(field);
    }
  }

  std::string type_;
  std::vector<std::string> names_;
  std::vector<Getter> getters_;
  Message message_{};
};

constexpr std::array<const char*, 4> kWheels = {"fl", "fr", "rl", "rr"};
constexpr std::array<const char*, 3> kAxes = {"x", "y", "z"};
constexpr std::array<const char*, 3> kEuler = {"roll", "pitch", "yaw"};

std::unique_ptr<MessageColumns> state_columns() {
  using M = hil::hil_state_t;
  auto t = std::make_unique<Table<M>>("hil_state_t");
  t->add("tick", &M::tick);
  t->add("sim_time_s", &M::sim_time_s);
  t->add("wall_time_ns", &M::wall_time_ns);
  t->add("monotonic_ns", &M::monotonic_ns);
  t->add("paused", &M::paused);
  t->add("sim_state", &M::sim_state);
  t->add_array("received_steer_angle_rad", &M::received_steer_angle_rad, kWheels);
  t->add_array("received_drive_torque_Nm", &M::received_drive_torque_Nm, kWheels);
  t->add_array("received_brake_torque_Nm", &M::received_brake_torque_Nm, kWheels);
  t->add_array("commanded_steer_angle_rad", &M::commanded_steer_angle_rad, kWheels);
  t->add_array("commanded_drive_torque_Nm", &M::commanded_drive_torque_Nm, kWheels);
  t->add_array("commanded_brake_torque_Nm", &M::commanded_brake_torque_Nm, kWheels);
  t->add("inputs_timed_out", &M::inputs_timed_out);
  t->add("input_count", &M::input_count);
  t->add_indexed("input_age_ns", &M::input_age_ns);
  t->add_array("position_earth_m", &M::position_earth_m, kAxes);
  t->add_array("velocity_body_mps", &M::velocity_body_mps, kAxes);
  t->add_array("angular_rate_body_radps", &M::angular_rate_body_radps, kAxes);
  t->add_array("euler_rad", &M::euler_rad, kEuler);
  t->add("speed_over_ground_mps", &M::speed_over_ground_mps);
  t->add_array("imu_specific_force_mps2", &M::imu_specific_force_mps2, kAxes);
  t->add_array("wheel_omega_radps", &M::wheel_omega_radps, kWheels);
  t->add_array("wheel_speed_mps", &M::wheel_speed_mps, kWheels);
  t->add_array("wheel_slip_ratio", &M::wheel_slip_ratio, kWheels);
  t->add_array("wheel_slip_angle_rad", &M::wheel_slip_angle_rad, kWheels);
  t->add_array("wheel_Fz_N", &M::wheel_Fz_N, kWheels);
  t->add_array("wheel_Fx_N", &M::wheel_Fx_N, kWheels);
  t->add_array("wheel_Fy_N", &M::wheel_Fy_N, kWheels);
  t->add_array("wheel_Mz_Nm", &M::wheel_Mz_Nm, kWheels);
  t->add_array("wheel_drive_torque_Nm", &M::wheel_drive_torque_Nm, kWheels);
  t->add_array("wheel_brake_torque_Nm", &M::wheel_brake_torque_Nm, kWheels);
  t->add("latency_ns", &M::latency_ns);
  t->add("compute_ns", &M::compute_ns);
  t->add("missed_ticks", &M::missed_ticks);
  return t;
}

std::unique_ptr<MessageColumns> stats_columns() {
  using M = hil::hil_stats_t;
  auto t = std::make_unique<Table<M>>("hil_stats_t");
  t->add("tick", &M::tick);
  t->add("sim_time_s", &M::sim_time_s);
  t->add("wall_time_ns", &M::wall_time_ns);
  t->add("paused", &M::paused);
  t->add("sim_state", &M::sim_state);
  t->add("ticks", &M::ticks);
  t->add("missed_ticks", &M::missed_ticks);
  t->add("consecutive_misses", &M::consecutive_misses);
  t->add("fault", &M::fault);
  t->add("latency_min_ns", &M::latency_min_ns);
  t->add("latency_max_ns", &M::latency_max_ns);
  t->add("latency_p50_ns", &M::latency_p50_ns);
  t->add("latency_p90_ns", &M::latency_p90_ns);
  t->add("latency_p99_ns", &M::latency_p99_ns);
  t->add("latency_p999_ns", &M::latency_p999_ns);
  t->add("compute_last_ns", &M::compute_last_ns);
  t->add("compute_max_ns", &M::compute_max_ns);
  t->add("compute_over_half_period", &M::compute_over_half_period);
  t->add("frames_in", &M::frames_in);
  t->add("frames_out", &M::frames_out);
  t->add("rejected_unknown_id", &M::rejected_unknown_id);
  t->add("rejected_wrong_length", &M::rejected_wrong_length);
  t->add("rejected_checksum", &M::rejected_checksum);
  t->add("rejected_counter", &M::rejected_counter);
  t->add("rejected_non_finite", &M::rejected_non_finite);
  t->add("rejected_out_of_range", &M::rejected_out_of_range);
  t->add("ignored", &M::ignored);
  t->add("send_failed", &M::send_failed);
  t->add("fault_dropped", &M::fault_dropped);
  t->add("saturated_out", &M::saturated_out);
  t->add("saturated_diagnostics", &M::saturated_diagnostics);
  t->add("sync_held", &M::sync_held);
  t->add("timeouts", &M::timeouts);
  t->add("inputs_timed_out", &M::inputs_timed_out);
  t->add("bus_state", &M::bus_state);
  t->add("bus_rx_frames", &M::bus_rx_frames);
  t->add("bus_tx_frames", &M::bus_tx_frames);
  t->add("bus_rx_dropped_by_kernel", &M::bus_rx_dropped_by_kernel);
  t->add("bus_tx_dropped", &M::bus_tx_dropped);
  t->add("bus_tx_retried", &M::bus_tx_retried);
  t->add("bus_tx_invalid", &M::bus_tx_invalid);
  t->add("bus_rx_invalid", &M::bus_rx_invalid);
  t->add("bus_reconnects", &M::bus_reconnects);
  t->add("bus_err_bus_off", &M::bus_err_bus_off);
  t->add("bus_err_passive", &M::bus_err_passive);
  t->add("bus_err_warning", &M::bus_err_warning);
  t->add("bus_err_controller", &M::bus_err_controller);
  t->add("bus_err_protocol", &M::bus_err_protocol);
  t->add("bus_err_lost_arbitration", &M::bus_err_lost_arbitration);
  t->add("bus_err_restarted", &M::bus_err_restarted);
  t->add("bus_err_other", &M::bus_err_other);
  t->add("commands_applied", &M::commands_applied);
  t->add("commands_rejected", &M::commands_rejected);
  t->add("model_rejected_steps", &M::model_rejected_steps);
  t->add("frames_mirror_dropped", &M::frames_mirror_dropped);
  t->add("monitor_states_published", &M::monitor_states_published);
  t->add("monitor_states_not_seen", &M::monitor_states_not_seen);
  t->add("monitor_publish_errors", &M::monitor_publish_errors);
  t->add("monitor_commands_received", &M::monitor_commands_received);
  t->add("monitor_commands_rejected", &M::monitor_commands_rejected);
  return t;
}

std::string hex_payload(const hil::hil_can_frame_t& frame) {
  static constexpr char kDigits[] = "0123456789ABCDEF";
  std::string text;
  const int len = std::clamp<int>(frame.len, 0, 64);
  for (int i = 0; i < len; ++i) {
    text += kDigits[frame.data[i] >> 4];
    text += kDigits[frame.data[i] & 0xF];
  }
  return text;
}

std::unique_ptr<MessageColumns> can_frame_columns() {
  using M = hil::hil_can_frame_t;
  auto t = std::make_unique<Table<M>>("hil_can_frame_t");
  t->add("timestamp_ns", &M::timestamp_ns);
  t->add("tick", &M::tick);
  t->add("direction", &M::direction);
  t->add("id", &M::id);
  t->add("extended", &M::extended);
  t->add("fd", &M::fd);
  t->add("brs", &M::brs);
  t->add("rtr", &M::rtr);
  t->add("len", &M::len);
  t->add_getter("data", [](const M& m) -> Value { return hex_payload(m); });
  return t;
}

std::int64_t fingerprint(std::span<const std::uint8_t> data) {
  std::uint64_t value = 0;
  for (std::size_t i = 0; i < 8; ++i) value = (value << 8) | data[i];
  return static_cast<std::int64_t>(value);
}

}  // namespace

std::unique_ptr<MessageColumns> columns_for_message(std::span<const std::uint8_t> data) {
  if (data.size() < 8) return nullptr;
  const std::int64_t hash = fingerprint(data);
  if (hash == hil::hil_state_t::getHash()) return state_columns();
  if (hash == hil::hil_stats_t::getHash()) return stats_columns();
  if (hash == hil::hil_can_frame_t::getHash()) return can_frame_columns();
  return nullptr;
}

}  // namespace hil::log
