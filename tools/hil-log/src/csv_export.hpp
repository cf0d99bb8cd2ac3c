#pragma once
// `hil-log csv`: one channel's messages as CSV rows, chosen columns.
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "log_file.hpp"
#include "run_summary.hpp"

namespace hil::log {

// Columns every channel has, from the log itself: the event number and the
// time lcm-logger received the message (us since the epoch).
inline constexpr const char* kEventColumn = "event";
inline constexpr const char* kLogTimeColumn = "log_time_us";

struct CsvRequest {
  std::string channel = "HIL_STATE";
  std::vector<std::string> fields;  // empty: log_time_us and every field of the type
};

struct CsvResult {
  std::uint64_t rows = 0;
  std::vector<EventProblem> problems;  // messages on the channel that did not decode
};

// The columns the channel offers: event, log_time_us, then its type's fields.
// Throws std::invalid_argument when the channel has no message or none of our types.
std::vector<std::string> csv_columns(LogFile& log, const std::string& channel);

// Throws std::invalid_argument for such a channel or an unknown field (naming the
// valid ones). Undecodable messages are skipped and listed in the result.
CsvResult export_csv(LogFile& log, const CsvRequest& request, std::ostream& out);

}  // namespace hil::log
