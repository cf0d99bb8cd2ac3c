#pragma once
// Child processes for the LCM tools (lcm-logger, lcm-logplayer, hil-log).
#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace hil::test {

class Subprocess {
 public:
  // Starts argv[0] (searched in PATH) with stdout and stderr to output_path.
  Subprocess(const std::vector<std::string>& argv, const std::string& output_path);
  ~Subprocess();  // kills a child still running
  Subprocess(const Subprocess&) = delete;
  Subprocess& operator=(const Subprocess&) = delete;

  void signal(int signal_number) const;
  // Exit status, or -1 if it did not end within timeout (then it is killed).
  int wait(std::chrono::milliseconds timeout);

 private:
  pid_t pid_ = -1;
};

// Runs to completion (bounded by timeout) and returns the exit status; output
// (stdout and stderr) goes to output_path.
int run_command(const std::vector<std::string>& argv, const std::string& output_path,
                std::chrono::milliseconds timeout = std::chrono::seconds(60));

std::string read_text(const std::string& path);

}  // namespace hil::test
