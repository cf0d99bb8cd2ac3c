// hil-sim as systemd runs it (Type=notify, WatchdogSec), with this test in the
// manager's place: our own NOTIFY_SOCKET, WATCHDOG_USEC and WATCHDOG_PID (set to the
// child's PID as systemd sets it). Expected behaviour is the protocol's
// (sd_notify(3), sd_watchdog_enabled(3)) and the documented exit status 4 of
// --require-rt. Label vcan: hil-sim needs a CAN interface (own vcan per test).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include "notify_socket.hpp"
#include "vcan_support.hpp"

namespace hil::systemd::testing {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;
namespace can_testing = hil::can::testing;

constexpr milliseconds kWatchdog{1000};
// AddressSanitizer turns mlockall() into a no-op that succeeds (it cannot lock its shadow
// memory), so an ASan hil-sim never reports an mlockall failure; SCHED_FIFO still fails.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kMlockallIsReal = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kMlockallIsReal = false;
#else
constexpr bool kMlockallIsReal = true;
#endif
#else
constexpr bool kMlockallIsReal = true;
#endif
constexpr seconds kHangGuard{120};  // start-up in an emulated guest is slow; not an assertion

// The default configuration, its DBC and vehicle named by absolute paths.
std::string write_config(const std::string& dir) {
  const std::string config_dir = std::string(HIL_SOURCE_DIR) + "/config";
  std::string yaml = can_testing::read_file(config_dir + "/hil.yaml");
  yaml.replace(yaml.find("dbc: hil.dbc"), 12, "dbc: " + config_dir + "/hil.dbc");
  yaml.replace(yaml.find("vehicle: vehicles/"), 18, "vehicle: " + config_dir + "/vehicles/");
  const std::string path = dir + "/hil.yaml";
  std::ofstream(path) << yaml;
  return path;
}

// hil-sim with stdout and stderr in one file, as a systemd service would be started.
class SimProcess {
 public:
  SimProcess(const std::vector<std::string>& argv, const std::string& notify_socket,
             const std::string& output)
      : output_(output) {
    pid_ = fork();
    if (pid_ != 0) return;
    std::freopen(output.c_str(), "w", stdout);
    dup2(STDOUT_FILENO, STDERR_FILENO);  // one file offset: neither overwrites the other
    setenv("NOTIFY_SOCKET", notify_socket.c_str(), 1);
    setenv("WATCHDOG_USEC", std::to_string(kWatchdog.count() * 1000).c_str(), 1);
    setenv("WATCHDOG_PID", std::to_string(getpid()).c_str(), 1);  // prlimit/setpriv exec
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execvp(args[0], args.data());
    _exit(127);
  }
  ~SimProcess() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  pid_t pid() const { return pid_; }
  // The first notification carrying `line`; gives up at once if hil-sim exits first.
  bool wait_for(NotifySocket& socket, const std::string& line,
                std::vector<Notification>* seen = nullptr) {
    const auto give_up = std::chrono::steady_clock::now() + kHangGuard;
    while (std::chrono::steady_clock::now() < give_up) {
      if (socket.wait_for(line, milliseconds(200), seen)) return true;
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        return false;
      }
    }
    return false;
  }
  std::string output() const { return can_testing::read_file(output_); }
  // Exit status, or -1 if it was killed by a signal or did not exit within the guard.
  int wait() {
    int status = 0;
    const bool exited = can_testing::eventually(
        [&] { return waitpid(pid_, &status, WNOHANG) == pid_; }, kHangGuard);
    if (!exited) return -1;
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

 private:
  pid_t pid_ = -1;
  std::string output_;
};

// Every thread of `pid` is in state T (stopped), as /proc/PID/task/TID/stat says.
bool all_threads_stopped(pid_t pid) {
  const std::string tasks = "/proc/" + std::to_string(pid) + "/task";
  bool any = false;
  for (const auto& task : std::filesystem::directory_iterator(tasks)) {
    const std::string stat = can_testing::read_file(task.path().string() + "/stat");
    const std::size_t paren = stat.rfind(')');
    if (paren == std::string::npos || paren + 2 >= stat.size()) return false;
    if (stat[paren + 2] != 'T') return false;
    any = true;
  }
  return any;
}

class HilSimServiceContract : public ::testing::Test {
 protected:
  void SetUp() override {
    vcan_ = can_testing::VcanInterface::create(false);
    if (!vcan_) GTEST_SKIP() << can_testing::kNoVcan;
    dir_ = can_testing::temp_path("sim-contract");
    std::filesystem::create_directories(dir_);
    config_ = write_config(dir_);
  }
  void TearDown() override {
    if (!dir_.empty()) std::filesystem::remove_all(dir_);
  }
  std::vector<std::string> sim_args(bool require_rt) const {
    std::vector<std::string> args{HIL_SIM_BINARY, "--config",    config_,
                                  "--interface",  vcan_->name(), "--no-lcm"};
    if (require_rt) args.emplace_back("--require-rt");
    return args;
  }
  // SCHED_FIFO and mlockall out of reach even for root: RLIMIT_RTPRIO 0, 64 KiB of
  // RLIMIT_MEMLOCK, and CAP_SYS_NICE/CAP_IPC_LOCK gone from the bounding and
  // inheritable sets (dropping them needs CAP_SETPCAP, so only as root; an ordinary
  // user has neither capability anyway).
  std::vector<std::string> without_realtime(std::vector<std::string> args) const {
    std::vector<std::string> wrapped{"prlimit", "--rtprio=0", "--memlock=65536"};
    if (geteuid() == 0) {
      wrapped.insert(wrapped.end(), {"setpriv", "--bounding-set=-sys_nice,-ipc_lock",
                                     "--inh-caps=-sys_nice,-ipc_lock"});
    }
    wrapped.insert(wrapped.end(), args.begin(), args.end());
    return wrapped;
  }

  std::unique_ptr<can_testing::VcanInterface> vcan_;
  std::string dir_;
  std::string config_;
  NotifySocket socket_;
};

TEST_F(HilSimServiceContract, ReadyThenWatchdogOnlyWhileRunningThenStoppingOnSigterm) {
  SimProcess sim(sim_args(false), socket_.path(), dir_ + "/sim.out");
  ASSERT_GT(sim.pid(), 0);
  std::vector<Notification> before_ready;
  ASSERT_TRUE(sim.wait_for(socket_, "READY=1", &before_ready)) << sim.output();
  for (const Notification& n : before_ready) {
    EXPECT_FALSE(has_assignment(n.text, "WATCHDOG=1")) << "watchdog ping before READY=1";
  }

  // Half of WATCHDOG_USEC is 0.5 s: about 12 pings in 6 s. The bounds are loose below
  // (a stalled emulated guest delays pings) and firm above (never a flood).
  const auto window = seconds(6);
  const auto window_end = std::chrono::steady_clock::now() + window;
  int pings = 0;
  while (std::chrono::steady_clock::now() < window_end) {
    if (auto n = socket_.receive(milliseconds(50))) pings += has_assignment(n->text, "WATCHDOG=1");
  }
  std::cout << "WATCHDOG=1 pings in " << window.count()
            << " s with WATCHDOG_USEC=" << kWatchdog.count() * 1000 << ": " << pings << "\n";
  EXPECT_GE(pings, 4) << sim.output();
  EXPECT_LE(pings, 25) << sim.output();

  // Stopped: not one ping in three watchdog intervals (systemd acts after one).
  ASSERT_EQ(kill(sim.pid(), SIGSTOP), 0);
  ASSERT_TRUE(can_testing::eventually([&] { return all_threads_stopped(sim.pid()); }, kHangGuard));
  socket_.drain();  // sent before the stop took effect
  int pings_while_stopped = 0;
  const auto stopped_end = std::chrono::steady_clock::now() + 3 * kWatchdog;
  while (std::chrono::steady_clock::now() < stopped_end) {
    if (auto n = socket_.receive(milliseconds(50))) {
      pings_while_stopped += has_assignment(n->text, "WATCHDOG=1");
    }
  }
  EXPECT_EQ(pings_while_stopped, 0);

  // Continued: the loop advances again and so do the pings.
  ASSERT_EQ(kill(sim.pid(), SIGCONT), 0);
  EXPECT_TRUE(sim.wait_for(socket_, "WATCHDOG=1")) << sim.output();

  ASSERT_EQ(kill(sim.pid(), SIGTERM), 0);
  EXPECT_TRUE(sim.wait_for(socket_, "STOPPING=1")) << sim.output();
  EXPECT_EQ(sim.wait(), 0) << sim.output();
  EXPECT_NE(sim.output().find("ticks executed"), std::string::npos) << sim.output();
}

TEST_F(HilSimServiceContract, RequireRtRefusesToStartWithoutRealtime) {
  SimProcess sim(without_realtime(sim_args(true)), socket_.path(), dir_ + "/sim.out");
  ASSERT_GT(sim.pid(), 0);
  EXPECT_EQ(sim.wait(), 4) << sim.output();  // documented: --require-rt, no SCHED_FIFO/mlockall
  const std::string output = sim.output();
  EXPECT_NE(output.find("real-time setup failed (--require-rt)"), std::string::npos) << output;
  if (kMlockallIsReal) {
    EXPECT_NE(output.find("mlockall"), std::string::npos) << output;
  }
  EXPECT_NE(output.find("SCHED_FIFO"), std::string::npos) << output;
  for (const Notification& n : socket_.drain()) {
    EXPECT_FALSE(has_assignment(n.text, "READY=1")) << "READY=1 from a refused start";
  }
  std::cout << output;
}

TEST_F(HilSimServiceContract, WithoutRequireRtRunsBestEffortWithAWarning) {
  SimProcess sim(without_realtime(sim_args(false)), socket_.path(), dir_ + "/sim.out");
  ASSERT_GT(sim.pid(), 0);
  ASSERT_TRUE(sim.wait_for(socket_, "READY=1")) << sim.output();
  EXPECT_TRUE(sim.wait_for(socket_, "WATCHDOG=1")) << sim.output();
  ASSERT_EQ(kill(sim.pid(), SIGTERM), 0);
  EXPECT_EQ(sim.wait(), 0) << sim.output();
  const std::string output = sim.output();
  EXPECT_NE(output.find("warning: running best-effort"), std::string::npos) << output;
  if (kMlockallIsReal) {
    EXPECT_NE(output.find("mlockall"), std::string::npos) << output;
  }
  EXPECT_NE(output.find("SCHED_FIFO"), std::string::npos) << output;
}

}  // namespace
}  // namespace hil::systemd::testing
