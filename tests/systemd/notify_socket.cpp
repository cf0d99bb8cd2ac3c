#include "notify_socket.hpp"

#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace hil::systemd::testing {

NotifySocket::NotifySocket() {
  static std::atomic<int> counter{0};
  path_ = (std::filesystem::temp_directory_path() /
           ("hil-notify-socket-" + std::to_string(getpid()) + "-" + std::to_string(counter++)))
              .string();
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  if (path_.size() >= sizeof(address.sun_path)) throw std::runtime_error("TMPDIR path too long");
  std::memcpy(address.sun_path, path_.c_str(), path_.size() + 1);
  fd_ = socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw std::runtime_error(std::string("socket: ") + std::strerror(errno));
  std::filesystem::remove(path_);
  if (bind(fd_, reinterpret_cast<const sockaddr*>(&address), sizeof(address)) != 0) {
    const int error = errno;
    close(fd_);
    throw std::runtime_error("bind " + path_ + ": " + std::strerror(error));
  }
}

NotifySocket::~NotifySocket() {
  close(fd_);
  std::filesystem::remove(path_);
}

std::optional<Notification> NotifySocket::receive(std::chrono::milliseconds limit) {
  pollfd waiting{fd_, POLLIN, 0};
  if (poll(&waiting, 1, static_cast<int>(limit.count())) <= 0) return std::nullopt;
  char buffer[4096];
  const ssize_t n = recv(fd_, buffer, sizeof(buffer), MSG_DONTWAIT);
  if (n < 0) return std::nullopt;
  return Notification{std::string(buffer, static_cast<std::size_t>(n)),
                      std::chrono::steady_clock::now()};
}

std::vector<Notification> NotifySocket::drain() {
  std::vector<Notification> all;
  while (std::optional<Notification> n = receive(std::chrono::milliseconds(0))) {
    all.push_back(*n);
  }
  return all;
}

bool NotifySocket::wait_for(const std::string& line, std::chrono::milliseconds limit,
                            std::vector<Notification>* seen) {
  const auto give_up = std::chrono::steady_clock::now() + limit;
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        give_up - std::chrono::steady_clock::now());
    if (left.count() <= 0) return false;
    std::optional<Notification> n = receive(left);
    if (!n) return false;
    if (has_assignment(n->text, line)) return true;
    if (seen != nullptr) seen->push_back(*n);
  }
}

bool has_assignment(const std::string& text, const std::string& line) {
  std::istringstream lines(text);
  for (std::string l; std::getline(lines, l);) {
    if (l == line) return true;
  }
  return false;
}

}  // namespace hil::systemd::testing
