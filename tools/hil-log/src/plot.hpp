#pragma once
// `hil-log plot`: PNG plots of a run, drawn by hil-log-plot.py with matplotlib.
#include <string>

#include "log_file.hpp"
#include "run_summary.hpp"

namespace hil::log {

struct PlotRequest {
  std::string out_dir;
  std::string state_channel = "HIL_STATE";
  std::string script;  // hil-log-plot.py
};

// Writes out_dir/state.csv and out_dir/latency_histogram.csv, then runs the
// script on them; returns its exit status. Throws std::runtime_error when the
// directory or files cannot be written or python3 cannot be started, and
// std::invalid_argument when the log holds no state.
int plot_run(LogFile& log, const RunSummary& summary, const PlotRequest& request);

// hil-log-plot.py: $HIL_LOG_PLOT_SCRIPT, else beside the executable (build tree),
// else in ../share/hil-sim/ relative to it (installed). "" if none exists.
std::string find_plot_script();

}  // namespace hil::log
