#pragma once
// Runs one of our command-line tools as a user would, from a shell: its exit
// status and everything it printed (stdout and stderr together).
#include <string>

namespace hil::test {

struct ToolRun {
  int status = -1;  // exit status; -1 if it did not exit normally
  std::string out;
};

// command: the tool's path and its arguments, as typed in a shell.
ToolRun run_tool(const std::string& command);

}  // namespace hil::test
