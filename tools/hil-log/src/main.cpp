// hil-log: looks at LCM logs of hil-sim runs (files written by lcm-logger).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "csv_export.hpp"
#include "log_file.hpp"
#include "plot.hpp"
#include "run_summary.hpp"

namespace {

constexpr int kExitOk = 0;
constexpr int kExitError = 1;
constexpr int kExitDamaged = 2;
constexpr int kExitPlotFailed = 3;

constexpr const char* kDescription = R"(hil-log - look at the LCM log of a hil-sim run

Reads a log file written by lcm-logger (for example
  lcm-logger --lcm-url='udpm://239.255.76.67:7667?ttl=0' run.lcmlog
while hil-sim runs) and summarises it, exports channels to CSV or draws plots.
Messages are recognised by their LCM type fingerprint: hil_state_t (HIL_STATE),
hil_stats_t (HIL_STATS), hil_can_frame_t (HIL_CAN); other channels are counted.

A truncated or corrupted log is read as far as it is valid: every damaged byte
range is reported with its byte offset and the last valid event before it, the
reader resyncs at the next valid event, and everything valid is used.)";

constexpr const char* kFooter = R"(
EXIT STATUS
  0  success
  1  usage error, unreadable log, unknown channel or field, unwritable output
  2  the log is damaged (truncated, corrupted, undecodable messages or event
     numbers that jump); the valid part was processed and the damage reported
  3  the plot script (python3 + matplotlib) failed

EXAMPLES
  hil-log summary run.lcmlog
  hil-log csv run.lcmlog --channel HIL_STATE --fields sim_time_s,speed_over_ground_mps -o v.csv
  hil-log csv run.lcmlog --channel HIL_STATS --list-fields
  hil-log plot run.lcmlog --out plots/

ENVIRONMENT
  HIL_LOG_PLOT_SCRIPT  path of hil-log-plot.py (default: beside hil-log, or
                       ../share/hil-sim/ relative to it))";

void report_damage(const hil::log::LogFile& log,
                   const std::vector<hil::log::EventProblem>& problems) {
  for (const hil::log::LogDamage& d : log.damage()) {
    std::fprintf(stderr,
                 "hil-log: %s: damaged at byte offset %llu (%llu bytes, after event %lld, "
                 "%llu valid events before it): %s\n",
                 log.path().c_str(), static_cast<unsigned long long>(d.offset),
                 static_cast<unsigned long long>(d.length), static_cast<long long>(d.after_event),
                 static_cast<unsigned long long>(d.after_index), d.what.c_str());
  }
  for (const hil::log::EventProblem& p : problems) {
    std::fprintf(stderr, "hil-log: %s: event %lld at byte offset %llu: %s\n", log.path().c_str(),
                 static_cast<long long>(p.event_number), static_cast<unsigned long long>(p.offset),
                 p.what.c_str());
  }
}

int run_summary(const std::string& path) {
  hil::log::LogFile log(path);
  const hil::log::RunSummary summary = hil::log::summarize(log);
  hil::log::print_summary(summary, std::cout);
  return summary.damaged() ? kExitDamaged : kExitOk;
}

int run_csv(const std::string& path, const hil::log::CsvRequest& request, const std::string& output,
            bool list_fields) {
  hil::log::LogFile log(path);
  if (list_fields) {
    for (const std::string& name : hil::log::csv_columns(log, request.channel)) {
      std::cout << name << '\n';
    }
    return kExitOk;
  }
  hil::log::CsvResult result;
  if (output.empty() || output == "-") {
    result = hil::log::export_csv(log, request, std::cout);
  } else {
    std::ofstream out(output);
    if (!out) throw std::runtime_error("cannot write " + output);
    result = hil::log::export_csv(log, request, out);
    out.close();
    if (!out) throw std::runtime_error("cannot write " + output);
  }
  report_damage(log, result.problems);
  const bool damaged = !log.damage().empty() || !result.problems.empty();
  if (damaged) {
    std::fprintf(stderr, "hil-log: exported the %llu valid %s messages\n",
                 static_cast<unsigned long long>(result.rows), request.channel.c_str());
  }
  return damaged ? kExitDamaged : kExitOk;
}

int run_plot(const std::string& path, hil::log::PlotRequest request) {
  request.script = hil::log::find_plot_script();
  if (request.script.empty()) {
    throw std::runtime_error("hil-log-plot.py not found (set HIL_LOG_PLOT_SCRIPT)");
  }
  hil::log::LogFile log(path);
  const hil::log::RunSummary summary = hil::log::summarize(log);
  const int status = hil::log::plot_run(log, summary, request);
  report_damage(log, summary.problems);
  if (status != 0) {
    std::fprintf(stderr, "hil-log: %s exited with status %d\n", request.script.c_str(), status);
    return kExitPlotFailed;
  }
  return summary.damaged() ? kExitDamaged : kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{kDescription, "hil-log"};
  app.footer(kFooter);
  app.require_subcommand(1);

  std::string log_path;
  auto* summary = app.add_subcommand(
      "summary",
      "Print the run: duration, messages and rate per channel, gaps (intervals over 3x the "
      "median), HIL_STATE ticks missing or out of order, wake-up latency percentiles, misses, "
      "rejections by cause, bus and monitor counters (from the last HIL_STATS), damage.");
  summary->add_option("LOG", log_path, "LCM log file")->required()->check(CLI::ExistingFile);

  hil::log::CsvRequest csv_request;
  std::string csv_fields;
  std::string csv_output;
  bool list_fields = false;
  auto* csv = app.add_subcommand(
      "csv",
      "Export one channel as CSV: one row per valid message, a header line of column names. "
      "Columns: event (log event number), log_time_us (when lcm-logger received it), then the "
      "type's fields; array fields get suffixes _fl/_fr/_rl/_rr (wheels), _x/_y/_z (vectors), "
      "_roll/_pitch/_yaw (euler_rad). Numbers are written so they read back bit-exact.");
  csv->add_option("LOG", log_path, "LCM log file")->required()->check(CLI::ExistingFile);
  csv->add_option("--channel,-c", csv_request.channel, "channel to export")->capture_default_str();
  csv->add_option("--fields,-f", csv_fields,
                  "comma-separated columns, in this order (default: log_time_us and all fields)");
  csv->add_option("--output,-o", csv_output, "output file (default: standard output)");
  csv->add_flag("--list-fields", list_fields, "print the channel's columns and exit");

  hil::log::PlotRequest plot_request;
  auto* plot = app.add_subcommand(
      "plot",
      "Draw PNG plots with python3-matplotlib: speed.png, yaw_rate.png, "
      "lateral_acceleration.png, wheel_speeds.png, torques.png (commanded vs applied, per "
      "wheel), latency_histogram.png; the CSV files they are drawn from stay beside them.");
  plot->add_option("LOG", log_path, "LCM log file")->required()->check(CLI::ExistingFile);
  plot->add_option("--out,-o", plot_request.out_dir, "directory for the plots (created)")
      ->required();
  plot->add_option("--channel,-c", plot_request.state_channel, "hil_state_t channel")
      ->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitOk : kExitError;
  }

  try {
    if (*summary) return run_summary(log_path);
    if (*csv) {
      for (std::size_t start = 0; start < csv_fields.size();) {
        const std::size_t comma = std::min(csv_fields.find(',', start), csv_fields.size());
        if (comma > start) csv_request.fields.push_back(csv_fields.substr(start, comma - start));
        start = comma + 1;
      }
      return run_csv(log_path, csv_request, csv_output, list_fields);
    }
    return run_plot(log_path, plot_request);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hil-log: %s\n", e.what());
    return kExitError;
  }
}
