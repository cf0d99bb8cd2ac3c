#include "run_summary.hpp"

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <ctime>

#include "hil/hil_state_t.hpp"
#include "message_columns.hpp"

namespace hil::log {
namespace {

constexpr double kGapFactor = 3.0;  // an interval this many medians long is a gap
constexpr std::size_t kListedItems = 10;

std::int64_t median(std::vector<std::int64_t> values) {
  if (values.empty()) return 0;
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

std::int64_t most_frequent_step(const std::vector<std::int64_t>& steps) {
  std::map<std::int64_t, std::uint64_t> counts;
  for (const std::int64_t step : steps) {
    if (step > 0) ++counts[step];
  }
  std::int64_t best = 1;
  std::uint64_t best_count = 0;
  for (const auto& [step, count] : counts) {
    if (count > best_count) {
      best = step;
      best_count = count;
    }
  }
  return best;
}

void count_state_ticks(const std::vector<std::int64_t>& ticks, StateTicks& state) {
  state.states = ticks.size();
  if (ticks.empty()) return;
  state.first_tick = ticks.front();
  state.last_tick = ticks.back();
  std::vector<std::int64_t> steps;
  steps.reserve(ticks.size());
  for (std::size_t i = 1; i < ticks.size(); ++i) steps.push_back(ticks[i] - ticks[i - 1]);
  state.step = most_frequent_step(steps);
  for (const std::int64_t step : steps) {
    if (step <= 0) {
      ++state.out_of_order;
    } else if (step > state.step) {
      state.missing += static_cast<std::uint64_t>(step / state.step - 1);
    }
  }
}

std::string utc_text(std::int64_t time_us) {
  const std::time_t seconds = static_cast<std::time_t>(time_us / 1000000);
  std::tm tm{};
  gmtime_r(&seconds, &tm);
  char text[64];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S", &tm);
  char full[80];
  std::snprintf(full, sizeof full, "%s.%06lld UTC", text,
                static_cast<long long>(time_us % 1000000));
  return full;
}

std::vector<Gap> gaps_of(const ChannelSummary& channel, std::int64_t origin_us) {
  std::vector<Gap> gaps;
  const std::int64_t typical = median(channel.intervals_us);
  if (typical <= 0) return gaps;
  std::int64_t at = channel.first_us;
  for (const std::int64_t interval : channel.intervals_us) {
    at += interval;
    if (static_cast<double>(interval) > kGapFactor * static_cast<double>(typical)) {
      gaps.push_back({at - origin_us, interval});
    }
  }
  return gaps;
}

double us_of(std::int64_t ns) { return static_cast<double>(ns) / 1000.0; }

void print_latency_from_stats(const hil::hil_stats_t& s, std::ostream& out) {
  char line[256];
  std::snprintf(line, sizeof line,
                "  wake-up latency (HIL_STATS histogram, %" PRId64
                " ticks): min %.1f us, p50 %.1f, p90 %.1f, p99 %.1f, p99.9 %.1f, max %.1f us\n",
                s.ticks, us_of(s.latency_min_ns), us_of(s.latency_p50_ns), us_of(s.latency_p90_ns),
                us_of(s.latency_p99_ns), us_of(s.latency_p999_ns), us_of(s.latency_max_ns));
  out << line;
  std::snprintf(line, sizeof line,
                "  ticks %" PRId64 ", missed %" PRId64 ", consecutive misses now %" PRId64
                ", fault %s; compute last %.1f us, max %.1f us\n",
                s.ticks, s.missed_ticks, s.consecutive_misses, s.fault ? "YES" : "no",
                us_of(s.compute_last_ns), us_of(s.compute_max_ns));
  out << line;
  std::snprintf(line, sizeof line,
                "  frames in %" PRId64 ", out %" PRId64 "; rejected: unknown id %" PRId64
                ", wrong length %" PRId64 ", checksum %" PRId64 ", counter %" PRId64
                ", non-finite %" PRId64 ", out of range %" PRId64 "; ignored %" PRId64 "\n",
                s.frames_in, s.frames_out, s.rejected_unknown_id, s.rejected_wrong_length,
                s.rejected_checksum, s.rejected_counter, s.rejected_non_finite,
                s.rejected_out_of_range, s.ignored);
  out << line;
  std::snprintf(line, sizeof line,
                "  input timeouts %" PRId64
                " (in timeout now: mask 0x%x), saturated outputs %" PRId64 ", send failed %" PRId64
                ", withheld by fault injection %" PRId64 "\n",
                s.timeouts, static_cast<unsigned>(s.inputs_timed_out), s.saturated_out,
                s.send_failed, s.fault_dropped);
  out << line;
  static constexpr const char* kBusStates[] = {"up", "down", "gone", "error-passive", "bus-off"};
  const char* bus = s.bus_state >= 0 && s.bus_state < 5 ? kBusStates[s.bus_state] : "unknown";
  std::snprintf(line, sizeof line,
                "  bus %s: rx %" PRId64 ", tx %" PRId64 ", rx dropped by kernel %" PRId64
                ", tx dropped %" PRId64 ", reconnects %" PRId64 ", bus-off %" PRId64 "\n",
                bus, s.bus_rx_frames, s.bus_tx_frames, s.bus_rx_dropped_by_kernel, s.bus_tx_dropped,
                s.bus_reconnects, s.bus_err_bus_off);
  out << line;
  static constexpr const char* kSimStates[] = {"init", "running", "paused", "fault", "ecu-timeout"};
  std::snprintf(line, sizeof line,
                "  sim state %s; commands applied %" PRId64 ", rejected by the loop %" PRId64
                "; model rejected steps %" PRId64 "; HIL_CAN mirror dropped %" PRId64 "\n",
                s.sim_state >= 0 && s.sim_state < 5 ? kSimStates[s.sim_state] : "unknown",
                s.commands_applied, s.commands_rejected, s.model_rejected_steps,
                s.frames_mirror_dropped);
  out << line;
  std::snprintf(line, sizeof line,
                "  monitor: states published %" PRId64 ", not seen %" PRId64
                ", publish errors %" PRId64 ", commands %" PRId64 " (rejected %" PRId64 ")\n",
                s.monitor_states_published, s.monitor_states_not_seen, s.monitor_publish_errors,
                s.monitor_commands_received, s.monitor_commands_rejected);
  out << line;
}

}  // namespace

std::int64_t percentile_of_sorted(const std::vector<std::int64_t>& sorted, double q) {
  if (sorted.empty()) return 0;
  const auto rank = static_cast<std::size_t>(
      std::max(1.0, std::ceil(std::clamp(q, 0.0, 1.0) * static_cast<double>(sorted.size()))));
  return sorted[rank - 1];
}

RunSummary summarize(LogFile& log) {
  RunSummary summary;
  summary.path = log.path();
  summary.file_bytes = log.size();
  log.rewind();
  std::vector<std::int64_t> state_ticks;
  hil::hil_state_t state{};
  LogEvent event;
  std::int64_t previous_event_number = -1;
  while (log.next(event)) {
    if (summary.events == 0) summary.first_us = event.timestamp_us;
    summary.last_us = event.timestamp_us;
    ++summary.events;
    if (previous_event_number >= 0 && event.event_number != previous_event_number + 1) {
      summary.problems.push_back(
          {event.event_number, event.offset,
           "event number jumps from " + std::to_string(previous_event_number)});
    }
    previous_event_number = event.event_number;

    ChannelSummary& channel = summary.channels[std::string(event.channel)];
    if (channel.messages == 0) {
      channel.first_us = event.timestamp_us;
      const auto columns = columns_for_message(event.data);
      if (columns) channel.type = std::string(columns->type_name());
    } else {
      channel.intervals_us.push_back(event.timestamp_us - channel.last_us);
    }
    channel.last_us = event.timestamp_us;
    ++channel.messages;

    const int size = static_cast<int>(event.data.size());
    bool decoded = true;
    if (channel.type == "hil_state_t") {
      decoded = state.decode(event.data.data(), 0, size) == size;
      if (decoded) {
        state_ticks.push_back(state.tick);
        summary.state.latency_ns.push_back(state.latency_ns);
      }
    } else if (channel.type == "hil_stats_t") {
      hil::hil_stats_t stats;
      decoded = stats.decode(event.data.data(), 0, size) == size;
      if (decoded) summary.last_stats = std::move(stats);
    } else if (channel.type == "hil_can_frame_t") {
      decoded = columns_for_message(event.data)->decode(event.data);
    }
    if (!decoded) {
      ++channel.undecodable;
      summary.problems.push_back(
          {event.event_number, event.offset,
           "not a valid " + channel.type + " on " + std::string(event.channel)});
    }
  }
  summary.damage = log.damage();
  count_state_ticks(state_ticks, summary.state);
  std::sort(summary.state.latency_ns.begin(), summary.state.latency_ns.end());
  return summary;
}

void print_summary(const RunSummary& s, std::ostream& out) {
  char line[512];
  out << "log " << s.path << ": " << s.file_bytes << " bytes, " << s.events << " valid events\n";
  if (s.events > 0) {
    std::snprintf(line, sizeof line, "  from %s, duration %.3f s\n", utc_text(s.first_us).c_str(),
                  static_cast<double>(s.last_us - s.first_us) / 1e6);
    out << line;
  }
  if (s.damage.empty()) {
    out << "  file intact: every byte belongs to a valid event\n";
  } else {
    out << "  DAMAGED: " << s.damage.size() << " region(s) hold no valid event:\n";
    for (const LogDamage& d : s.damage) {
      std::snprintf(line, sizeof line,
                    "    byte offset %llu, %llu bytes, after event %lld (%llu valid events "
                    "before it): %s\n",
                    static_cast<unsigned long long>(d.offset),
                    static_cast<unsigned long long>(d.length),
                    static_cast<long long>(d.after_event),
                    static_cast<unsigned long long>(d.after_index), d.what.c_str());
      out << line;
    }
  }
  if (!s.problems.empty()) {
    out << "  " << s.problems.size() << " problem event(s):\n";
    for (std::size_t i = 0; i < std::min(s.problems.size(), kListedItems); ++i) {
      const EventProblem& p = s.problems[i];
      std::snprintf(line, sizeof line, "    event %lld at byte offset %llu: %s\n",
                    static_cast<long long>(p.event_number),
                    static_cast<unsigned long long>(p.offset), p.what.c_str());
      out << line;
    }
    if (s.problems.size() > kListedItems) out << "    ...\n";
  }

  out << "channels:\n";
  for (const auto& [name, c] : s.channels) {
    const double span_s = static_cast<double>(c.last_us - c.first_us) / 1e6;
    const double rate = span_s > 0 ? static_cast<double>(c.messages - 1) / span_s : 0.0;
    const std::vector<Gap> gaps = gaps_of(c, s.first_us);
    const std::int64_t longest =
        c.intervals_us.empty() ? 0
                               : *std::max_element(c.intervals_us.begin(), c.intervals_us.end());
    std::snprintf(line, sizeof line,
                  "  %-12s %-16s %8llu messages, %9.2f Hz, interval median %.3f ms, max %.3f ms, "
                  "%zu gap(s) > %.0fx median\n",
                  name.c_str(), c.type.empty() ? "(unknown type)" : c.type.c_str(),
                  static_cast<unsigned long long>(c.messages), rate,
                  static_cast<double>(median(c.intervals_us)) / 1e3,
                  static_cast<double>(longest) / 1e3, gaps.size(), kGapFactor);
    out << line;
    for (std::size_t i = 0; i < std::min(gaps.size(), kListedItems); ++i) {
      std::snprintf(line, sizeof line, "      gap of %.3f ms ending at t = %.6f s\n",
                    static_cast<double>(gaps[i].length_us) / 1e3,
                    static_cast<double>(gaps[i].at_us) / 1e6);
      out << line;
    }
    if (gaps.size() > kListedItems) out << "      ...\n";
    if (c.undecodable > 0) out << "      " << c.undecodable << " undecodable message(s)\n";
  }

  const StateTicks& st = s.state;
  if (st.states > 0) {
    std::snprintf(line, sizeof line,
                  "HIL_STATE: ticks %lld..%lld, every %lld tick(s): %llu states, %llu missing, "
                  "%llu out of order\n",
                  static_cast<long long>(st.first_tick), static_cast<long long>(st.last_tick),
                  static_cast<long long>(st.step), static_cast<unsigned long long>(st.states),
                  static_cast<unsigned long long>(st.missing),
                  static_cast<unsigned long long>(st.out_of_order));
    out << line;
    const auto& l = st.latency_ns;
    std::snprintf(line, sizeof line,
                  "  wake-up latency (per state, %zu samples): p50 %.1f us, p99 %.1f, p99.9 %.1f, "
                  "max %.1f us\n",
                  l.size(), us_of(percentile_of_sorted(l, 0.5)),
                  us_of(percentile_of_sorted(l, 0.99)), us_of(percentile_of_sorted(l, 0.999)),
                  us_of(l.back()));
    out << line;
  }
  out << "loop (last HIL_STATS):\n";
  if (s.last_stats) {
    print_latency_from_stats(*s.last_stats, out);
  } else {
    out << "  no valid HIL_STATS message in the log: loop statistics unknown\n";
  }
}

}  // namespace hil::log
