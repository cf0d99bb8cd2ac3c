#pragma once
// Helpers for tests and benchmarks on real vcan interfaces: create a private interface,
// run can-utils, wait for conditions with a hang guard (never a timing assertion).
#include <sys/types.h>

#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace hil::can::testing {

// Runs `command` through /bin/sh; returns its exit status (-1 if it did not exit).
int run_shell(const std::string& command);

// A vcan interface of our own (unique name per process and instance), up on creation,
// deleted on destruction. create() is null where the kernel has no vcan.
class VcanInterface {
 public:
  VcanInterface(std::string name, bool fd_mtu) : name_(std::move(name)), fd_mtu_(fd_mtu) {}
  static std::unique_ptr<VcanInterface> create(bool fd_mtu = true);
  VcanInterface(const VcanInterface&) = delete;
  VcanInterface& operator=(const VcanInterface&) = delete;
  ~VcanInterface();

  const std::string& name() const { return name_; }
  bool set_up(bool up) const;
  bool remove() const;                      // ip link delete (destructor tolerates it being gone)
  bool add_again() const;                   // re-create with the same name, MTU and up
  std::uint64_t device_rx_dropped() const;  // frames the device dropped before any socket

 private:
  std::string name_;
  bool fd_mtu_;
};

// Why vcan tests skip; says how to run them.
inline constexpr const char* kNoVcan =
    "no vcan on this kernel (needs root and the vcan module): run via tests/vm/run-in-vm";

// A background process with stdout to a file; killed (SIGTERM) and reaped on destruction.
class BackgroundProcess {
 public:
  BackgroundProcess(const std::vector<std::string>& argv, const std::string& stdout_path);
  ~BackgroundProcess();
  BackgroundProcess(const BackgroundProcess&) = delete;
  BackgroundProcess& operator=(const BackgroundProcess&) = delete;
  bool running() const { return pid_ > 0; }
  // Waits for exit (no signal); returns the exit status, -1 if killed or not started.
  int wait();
  // SIGTERM, then waits; the process may flush and exit cleanly.
  void stop();

 private:
  pid_t pid_ = -1;
};

std::string read_file(const std::string& path);
std::string temp_path(const std::string& stem);

// Polls `condition` every millisecond until true or `limit` passes (a hang guard only).
bool eventually(const std::function<bool()>& condition,
                std::chrono::milliseconds limit = std::chrono::seconds(120));

std::int64_t realtime_ns();

}  // namespace hil::can::testing
