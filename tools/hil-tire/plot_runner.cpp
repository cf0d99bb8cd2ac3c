#include "plot_runner.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

namespace hil::tools {
namespace {
constexpr int kExecFailed = 127;  // the shell's code for "command not found"
constexpr int kNoMatplotlib = 3;  // hil-tire-plot.py's code for a failed import
constexpr const char* kSystemPython = "/usr/bin/python3";
}  // namespace

std::filesystem::path plot_script_path() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return (ec ? std::filesystem::path() : exe.parent_path()) / "hil-tire-plot.py";
}

std::string run_plot_script(const std::filesystem::path& script, const std::filesystem::path& csv,
                            const std::filesystem::path& png, const std::string& title) {
  if (!std::filesystem::exists(script)) {
    return "plot script " + script.string() + " not found (it is installed next to hil-tire)";
  }
  // Debian's python3-matplotlib belongs to the system interpreter; a python3 found
  // first on PATH (a virtualenv, pyenv) may lack it.
  const std::string python =
      std::filesystem::exists(kSystemPython) ? kSystemPython : std::string("python3");
  const std::string script_s = script.string(), csv_s = csv.string(), png_s = png.string();
  // No shell: file names with spaces or quotes are passed as they are.
  char* const argv[] = {const_cast<char*>(python.c_str()), const_cast<char*>(script_s.c_str()),
                        const_cast<char*>(csv_s.c_str()),  const_cast<char*>(png_s.c_str()),
                        const_cast<char*>(title.c_str()),  nullptr};
  const pid_t child = fork();
  if (child < 0) return std::string("fork failed: ") + std::strerror(errno);
  if (child == 0) {
    execvp(argv[0], argv);
    _exit(kExecFailed);
  }
  int status = 0;
  while (waitpid(child, &status, 0) < 0) {
    if (errno != EINTR) return std::string("waitpid failed: ") + std::strerror(errno);
  }
  if (WIFEXITED(status)) {
    const int code = WEXITSTATUS(status);
    if (code == 0) return "";
    if (code == kExecFailed) return "python3 not found (Debian: apt-get install python3)";
    if (code == kNoMatplotlib) {
      return "python3-matplotlib is missing (Debian: apt-get install python3-matplotlib)";
    }
    return "the plot script failed with exit status " + std::to_string(code);
  }
  return "the plot script was killed by signal " + std::to_string(WTERMSIG(status));
}

}  // namespace hil::tools
