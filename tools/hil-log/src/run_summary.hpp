#pragma once
// One pass over a log: what `hil-log summary` prints.
#include <cstdint>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "hil/hil_stats_t.hpp"
#include "log_file.hpp"

namespace hil::log {

struct ChannelSummary {
  std::string type;  // hil type name, or "" if not one of ours
  std::uint64_t messages = 0;
  std::uint64_t undecodable = 0;  // fingerprint ours, bytes not a valid message
  std::int64_t first_us = 0;
  std::int64_t last_us = 0;
  std::vector<std::int64_t> intervals_us;  // between consecutive messages, log time
};

struct Gap {
  std::int64_t at_us = 0;  // log time of the message after the gap, from the first event
  std::int64_t length_us = 0;
};

struct EventProblem {
  std::int64_t event_number = 0;
  std::uint64_t offset = 0;
  std::string what;
};

struct StateTicks {
  std::uint64_t states = 0;
  std::int64_t first_tick = 0;
  std::int64_t last_tick = 0;
  std::int64_t step = 0;                 // the most frequent tick increment
  std::uint64_t missing = 0;             // states absent at that step
  std::uint64_t out_of_order = 0;        // tick not above the previous one
  std::vector<std::int64_t> latency_ns;  // per-state wake-up latency
};

struct RunSummary {
  std::string path;
  std::uint64_t file_bytes = 0;
  std::uint64_t events = 0;
  std::int64_t first_us = 0;
  std::int64_t last_us = 0;
  std::vector<LogDamage> damage;
  std::vector<EventProblem> problems;  // undecodable messages, event-number jumps
  std::map<std::string, ChannelSummary> channels;
  StateTicks state;
  std::optional<hil::hil_stats_t> last_stats;

  bool damaged() const { return !damage.empty() || !problems.empty(); }
};

RunSummary summarize(LogFile& log);
void print_summary(const RunSummary& summary, std::ostream& out);

// Nearest-rank percentile of sorted samples; 0 if empty.
std::int64_t percentile_of_sorted(const std::vector<std::int64_t>& sorted, double q);

}  // namespace hil::log
