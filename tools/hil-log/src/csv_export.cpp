#include "csv_export.hpp"

#include <algorithm>
#include <memory>
#include <stdexcept>

#include "message_columns.hpp"

namespace hil::log {
namespace {

// The column table for the channel's type, from its first message.
std::unique_ptr<MessageColumns> columns_of_channel(LogFile& log, const std::string& channel) {
  log.rewind();
  LogEvent event;
  std::vector<std::string> seen;
  while (log.next(event)) {
    if (event.channel == channel) {
      auto columns = columns_for_message(event.data);
      if (!columns) {
        throw std::invalid_argument("channel " + channel +
                                    " carries none of the hil types (hil_state_t, hil_stats_t, "
                                    "hil_can_frame_t)");
      }
      return columns;
    }
    if (std::find(seen.begin(), seen.end(), event.channel) == seen.end()) {
      seen.emplace_back(event.channel);
    }
  }
  std::string list;
  for (const std::string& name : seen) list += (list.empty() ? "" : ", ") + name;
  throw std::invalid_argument("no valid message on channel " + channel + " in " + log.path() +
                              " (channels: " + (list.empty() ? "none" : list) + ")");
}

std::vector<std::string> all_columns(const MessageColumns& columns) {
  std::vector<std::string> names = {kEventColumn, kLogTimeColumn};
  names.insert(names.end(), columns.names().begin(), columns.names().end());
  return names;
}

}  // namespace

std::vector<std::string> csv_columns(LogFile& log, const std::string& channel) {
  return all_columns(*columns_of_channel(log, channel));
}

CsvResult export_csv(LogFile& log, const CsvRequest& request, std::ostream& out) {
  const std::unique_ptr<MessageColumns> columns = columns_of_channel(log, request.channel);
  const std::vector<std::string> available = all_columns(*columns);

  std::vector<std::string> chosen = request.fields;
  if (chosen.empty()) chosen.assign(available.begin() + 1, available.end());
  // Index into `available`: 0 event, 1 log time, 2.. the type's fields.
  std::vector<std::size_t> indices;
  for (const std::string& name : chosen) {
    const auto it = std::find(available.begin(), available.end(), name);
    if (it == available.end()) {
      std::string list;
      for (const std::string& a : available) list += (list.empty() ? "" : ",") + a;
      throw std::invalid_argument("channel " + request.channel + " (" +
                                  std::string(columns->type_name()) + ") has no field '" + name +
                                  "'; fields: " + list);
    }
    indices.push_back(static_cast<std::size_t>(it - available.begin()));
  }

  for (std::size_t i = 0; i < chosen.size(); ++i) out << (i ? "," : "") << chosen[i];
  out << '\n';

  CsvResult result;
  log.rewind();
  LogEvent event;
  while (log.next(event)) {
    if (event.channel != request.channel) continue;
    if (!columns->decode(event.data)) {
      result.problems.push_back(
          {event.event_number, event.offset,
           "not a valid " + std::string(columns->type_name()) + ": left out of the CSV"});
      continue;
    }
    for (std::size_t i = 0; i < indices.size(); ++i) {
      if (i) out << ',';
      if (indices[i] == 0) {
        out << event.event_number;
      } else if (indices[i] == 1) {
        out << event.timestamp_us;
      } else {
        columns->write(out, indices[i] - 2);
      }
    }
    out << '\n';
    ++result.rows;
  }
  return result;
}

}  // namespace hil::log
