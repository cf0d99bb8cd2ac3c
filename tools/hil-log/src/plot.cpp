#include "plot.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "csv_export.hpp"

extern char** environ;

namespace hil::log {
namespace {

std::ofstream open_output(const std::filesystem::path& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path.string());
  return out;
}

void write_histogram(const RunSummary& summary, const std::filesystem::path& path) {
  std::ofstream out = open_output(path);
  out << "latency_us,count\n";
  if (!summary.last_stats) return;  // the script falls back to per-state latencies
  const auto& histogram = summary.last_stats->latency_histogram_us;
  for (std::size_t bin = 0; bin < histogram.size(); ++bin) {
    out << bin << ',' << histogram[bin] << '\n';
  }
}

int run_and_wait(const std::vector<std::string>& arguments) {
  std::vector<char*> argv;
  for (const std::string& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int error = posix_spawnp(&pid, argv[0], nullptr, nullptr, argv.data(), environ);
  if (error != 0) {
    throw std::runtime_error(std::string("cannot start ") + argv[0] + ": " + std::strerror(error));
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

}  // namespace

std::string find_plot_script() {
  namespace fs = std::filesystem;
  if (const char* from_env = std::getenv("HIL_LOG_PLOT_SCRIPT"); from_env && *from_env) {
    return from_env;
  }
  std::error_code error;
  const fs::path exe_dir = fs::read_symlink("/proc/self/exe", error).parent_path();
  if (error) return {};
  for (const fs::path& candidate :
       {exe_dir / "hil-log-plot.py", exe_dir / ".." / "share" / "hil-sim" / "hil-log-plot.py"}) {
    if (fs::exists(candidate, error)) return candidate.string();
  }
  return {};
}

int plot_run(LogFile& log, const RunSummary& summary, const PlotRequest& request) {
  namespace fs = std::filesystem;
  const fs::path dir(request.out_dir);
  std::error_code error;
  fs::create_directories(dir, error);
  if (error) throw std::runtime_error("cannot create " + dir.string() + ": " + error.message());

  const fs::path state_csv = dir / "state.csv";
  {
    std::ofstream out = open_output(state_csv);
    export_csv(log, {request.state_channel, {}}, out);
    if (!out) throw std::runtime_error("cannot write " + state_csv.string());
  }
  const fs::path histogram_csv = dir / "latency_histogram.csv";
  write_histogram(summary, histogram_csv);
  // Debian's interpreter, where python3-matplotlib is, before whatever PATH offers.
  const std::string python = fs::exists("/usr/bin/python3", error) ? "/usr/bin/python3" : "python3";
  return run_and_wait({python, request.script, "--state", state_csv.string(), "--histogram",
                       histogram_csv.string(), "--out", dir.string()});
}

}  // namespace hil::log
