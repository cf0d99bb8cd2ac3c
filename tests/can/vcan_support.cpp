#include "vcan_support.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

extern char** environ;

namespace hil::can::testing {

int run_shell(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::unique_ptr<VcanInterface> VcanInterface::create(bool fd_mtu) {
  static std::atomic<int> instance{0};
  const std::string name =
      "hv" + std::to_string(getpid() % 100000) + "_" + std::to_string(instance.fetch_add(1));
  auto interface = std::make_unique<VcanInterface>(name, fd_mtu);
  if (!interface->add_again()) {
    interface->name_.clear();  // nothing to delete
    return nullptr;
  }
  return interface;
}

VcanInterface::~VcanInterface() {
  if (!name_.empty()) run_shell("ip link delete dev " + name_ + " 2>/dev/null");
}

bool VcanInterface::set_up(bool up) const {
  return run_shell("ip link set dev " + name_ + (up ? " up" : " down")) == 0;
}

bool VcanInterface::remove() const { return run_shell("ip link delete dev " + name_) == 0; }

bool VcanInterface::add_again() const {
  // vcan's default MTU is CANFD_MTU (72); 16 makes it a classic-only interface.
  const std::string mtu = fd_mtu_ ? "72" : "16";
  return run_shell("ip link add dev " + name_ + " type vcan 2>/dev/null && ip link set dev " +
                   name_ + " mtu " + mtu + " up") == 0;
}

std::uint64_t VcanInterface::device_rx_dropped() const {
  std::ifstream in("/sys/class/net/" + name_ + "/statistics/rx_dropped");
  std::uint64_t dropped = 0;
  in >> dropped;
  return dropped;
}

BackgroundProcess::BackgroundProcess(const std::vector<std::string>& argv,
                                     const std::string& stdout_path) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, stdout_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  if (posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ) == 0) pid_ = pid;
  posix_spawn_file_actions_destroy(&actions);
}

int BackgroundProcess::wait() {
  if (pid_ <= 0) return -1;
  int status = 0;
  waitpid(pid_, &status, 0);
  pid_ = -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

void BackgroundProcess::stop() {
  if (pid_ <= 0) return;
  kill(pid_, SIGTERM);
  int status = 0;
  waitpid(pid_, &status, 0);
  pid_ = -1;
}

BackgroundProcess::~BackgroundProcess() { stop(); }

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream content;
  content << in.rdbuf();
  return content.str();
}

std::string temp_path(const std::string& stem) {
  static std::atomic<int> counter{0};
  return std::filesystem::temp_directory_path().string() + "/hil-" + stem + "-" +
         std::to_string(getpid()) + "-" + std::to_string(counter.fetch_add(1));
}

bool eventually(const std::function<bool()>& condition, std::chrono::milliseconds limit) {
  const auto deadline = std::chrono::steady_clock::now() + limit;
  while (!condition()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

std::int64_t realtime_ns() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return std::int64_t{ts.tv_sec} * 1'000'000'000 + ts.tv_nsec;
}

}  // namespace hil::can::testing
