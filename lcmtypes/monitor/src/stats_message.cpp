#include "hil/monitor/stats_message.hpp"

#include <algorithm>
#include <limits>

#include "hil/monitor/latency_percentile.hpp"

namespace hil::monitor {
namespace {

std::int64_t as_i64(std::uint64_t value) {
  return static_cast<std::int64_t>(
      std::min<std::uint64_t>(value, std::numeric_limits<std::int64_t>::max()));
}

// LCM has no unsigned types; a bin cannot reach 2^31 before 24 days at 1 kHz,
// and saturates rather than wrapping if it does.
std::int32_t as_i32(std::uint32_t value) {
  return static_cast<std::int32_t>(
      std::min<std::uint32_t>(value, std::numeric_limits<std::int32_t>::max()));
}

}  // namespace

std::int8_t to_lcm_bus_state(can::BusState state) {
  switch (state) {
    case can::BusState::kUp:
      return hil::hil_stats_t::BUS_UP;
    case can::BusState::kDown:
      return hil::hil_stats_t::BUS_DOWN;
    case can::BusState::kGone:
      return hil::hil_stats_t::BUS_GONE;
    case can::BusState::kErrorPassive:
      return hil::hil_stats_t::BUS_ERROR_PASSIVE;
    case can::BusState::kBusOff:
      return hil::hil_stats_t::BUS_BUS_OFF;
  }
  return hil::hil_stats_t::BUS_GONE;  // not reached: every state is listed
}

void fill_stats_message(const rt::Snapshot& snapshot, const MonitorCounters& monitor,
                        hil::hil_stats_t& message) {
  const rt::LoopStats& loop = snapshot.loop;
  message.tick = as_i64(snapshot.tick);
  message.sim_time_s = snapshot.sim_time_s;
  message.wall_time_ns = snapshot.wall_time_ns;
  message.paused = snapshot.paused ? 1 : 0;
  message.sim_state = static_cast<std::int8_t>(snapshot.sim_state);

  message.ticks = as_i64(loop.ticks);
  message.missed_ticks = as_i64(loop.missed_ticks);
  message.consecutive_misses = as_i64(loop.consecutive_misses);
  message.fault = loop.fault ? 1 : 0;
  message.latency_min_ns = loop.latency_min_ns;
  message.latency_max_ns = loop.latency_max_ns;
  const std::span<const std::uint32_t> histogram(loop.latency_histogram_us);
  message.latency_p50_ns = latency_percentile_ns(histogram, 0.50, loop.latency_max_ns);
  message.latency_p90_ns = latency_percentile_ns(histogram, 0.90, loop.latency_max_ns);
  message.latency_p99_ns = latency_percentile_ns(histogram, 0.99, loop.latency_max_ns);
  message.latency_p999_ns = latency_percentile_ns(histogram, 0.999, loop.latency_max_ns);
  message.compute_last_ns = loop.compute_last_ns;
  message.compute_max_ns = loop.compute_max_ns;
  message.compute_over_half_period = static_cast<std::int64_t>(loop.compute_over_half_period);
  message.latency_bin_count = static_cast<std::int32_t>(histogram.size());
  message.latency_histogram_us.resize(histogram.size());
  std::transform(histogram.begin(), histogram.end(), message.latency_histogram_us.begin(), as_i32);

  const rt::RxStats& rx = snapshot.rx;
  message.frames_in = as_i64(rx.frames_in);
  message.frames_out = as_i64(rx.frames_out);
  message.rejected_unknown_id = as_i64(rx.unknown_id);
  message.rejected_wrong_length = as_i64(rx.wrong_length);
  message.rejected_checksum = as_i64(rx.checksum_errors);
  message.rejected_counter = as_i64(rx.counter_errors);
  message.rejected_non_finite = as_i64(rx.non_finite);
  message.rejected_out_of_range = as_i64(rx.out_of_range);
  message.ignored = as_i64(rx.ignored);
  message.send_failed = as_i64(rx.send_failed);
  message.fault_dropped = as_i64(rx.fault_dropped);
  message.saturated_out = as_i64(rx.saturated_out);
  message.saturated_diagnostics = as_i64(rx.saturated_diagnostics);
  message.sync_held = as_i64(rx.sync_held);
  message.timeouts = as_i64(rx.timeouts);
  message.inputs_timed_out = static_cast<std::int32_t>(rx.inputs_timed_out);

  const can::BusCounters& bus = snapshot.bus;
  message.bus_state = to_lcm_bus_state(snapshot.bus_state);
  message.bus_rx_frames = as_i64(bus.rx_frames);
  message.bus_tx_frames = as_i64(bus.tx_frames);
  message.bus_rx_dropped_by_kernel = as_i64(bus.rx_dropped_by_kernel);
  message.bus_tx_dropped = as_i64(bus.tx_dropped);
  message.bus_tx_retried = as_i64(bus.tx_retried);
  message.bus_tx_invalid = as_i64(bus.tx_invalid);
  message.bus_rx_invalid = as_i64(bus.rx_invalid);
  message.bus_reconnects = as_i64(bus.reconnects);
  message.bus_err_bus_off = as_i64(bus.err_bus_off);
  message.bus_err_passive = as_i64(bus.err_passive);
  message.bus_err_warning = as_i64(bus.err_warning);
  message.bus_err_controller = as_i64(bus.err_controller);
  message.bus_err_protocol = as_i64(bus.err_protocol);
  message.bus_err_lost_arbitration = as_i64(bus.err_lost_arbitration);
  message.bus_err_restarted = as_i64(bus.err_restarted);
  message.bus_err_other = as_i64(bus.err_other);

  message.commands_applied = as_i64(snapshot.commands_applied);
  message.commands_rejected = as_i64(snapshot.commands_rejected);
  message.model_rejected_steps = as_i64(snapshot.model_rejected_steps);
  message.frames_mirror_dropped = as_i64(snapshot.frames_mirror_dropped);

  message.monitor_states_published = as_i64(monitor.states_published);
  message.monitor_states_not_seen = as_i64(monitor.states_not_seen);
  message.monitor_publish_errors = as_i64(monitor.publish_errors);
  message.monitor_commands_received = as_i64(monitor.commands_received);
  message.monitor_commands_rejected = as_i64(monitor.commands_rejected);
}

}  // namespace hil::monitor
