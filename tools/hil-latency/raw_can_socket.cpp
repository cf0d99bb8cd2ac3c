#include "raw_can_socket.hpp"

#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <stdexcept>

namespace hil::latency {

namespace {
[[noreturn]] void fail(const std::string& interface, const char* what) {
  throw std::runtime_error("CAN interface " + interface + ": " + what + ": " +
                           std::strerror(errno));
}
}  // namespace

std::int64_t realtime_now_ns() noexcept {
  timespec now{};
  clock_gettime(CLOCK_REALTIME, &now);
  return static_cast<std::int64_t>(now.tv_sec) * 1'000'000'000 + now.tv_nsec;
}

RawCanSocket::RawCanSocket(const std::string& interface,
                           const std::vector<std::uint32_t>& receive_ids, bool receive_own) {
  fd_ = ::socket(PF_CAN, SOCK_RAW, CAN_RAW);
  if (fd_ < 0) fail(interface, "socket(PF_CAN) (no CAN support in this kernel?)");
  std::vector<can_filter> filters;
  for (const auto id : receive_ids)
    filters.push_back({id, CAN_SFF_MASK | CAN_EFF_FLAG | CAN_RTR_FLAG});
  const int one = 1;
  if (::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, filters.data(),
                   static_cast<socklen_t>(filters.size() * sizeof(can_filter))) != 0 ||
      ::setsockopt(fd_, SOL_SOCKET, SO_TIMESTAMPNS, &one, sizeof one) != 0 ||
      (receive_own &&
       ::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_RECV_OWN_MSGS, &one, sizeof one) != 0)) {
    ::close(fd_);
    fail(interface, "setsockopt");
  }
  ifreq request{};
  std::strncpy(request.ifr_name, interface.c_str(), IFNAMSIZ - 1);
  if (::ioctl(fd_, SIOCGIFINDEX, &request) != 0) {
    ::close(fd_);
    fail(interface, "no such interface");
  }
  sockaddr_can address{};
  address.can_family = AF_CAN;
  address.can_ifindex = request.ifr_ifindex;
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
    ::close(fd_);
    fail(interface, "bind");
  }
}

RawCanSocket::~RawCanSocket() { ::close(fd_); }

bool RawCanSocket::send(const can::Frame& frame) noexcept {
  can_frame raw{};
  raw.can_id = frame.id | (frame.extended ? CAN_EFF_FLAG : 0U);
  raw.len = frame.len;
  std::memcpy(raw.data, frame.data.data(), std::min<std::size_t>(frame.len, CAN_MAX_DLEN));
  return ::write(fd_, &raw, sizeof raw) == static_cast<ssize_t>(sizeof raw);
}

bool RawCanSocket::receive(TimedFrame& out, int timeout_ms) noexcept {
  pollfd request{fd_, POLLIN, 0};
  if (::poll(&request, 1, timeout_ms) <= 0) return false;
  can_frame raw{};
  iovec io{&raw, sizeof raw};
  alignas(cmsghdr) char control[CMSG_SPACE(sizeof(timespec))];
  msghdr message{};
  message.msg_iov = &io;
  message.msg_iovlen = 1;
  message.msg_control = control;
  message.msg_controllen = sizeof control;
  if (::recvmsg(fd_, &message, 0) != static_cast<ssize_t>(sizeof raw)) return false;
  out = TimedFrame{};
  out.frame.id = raw.can_id & ((raw.can_id & CAN_EFF_FLAG) ? CAN_EFF_MASK : CAN_SFF_MASK);
  out.frame.extended = (raw.can_id & CAN_EFF_FLAG) != 0;
  out.frame.len = std::min<std::uint8_t>(raw.len, CAN_MAX_DLEN);
  std::memcpy(out.frame.data.data(), raw.data, out.frame.len);
  out.own = (message.msg_flags & MSG_CONFIRM) != 0;
  out.kernel_ns = realtime_now_ns();
  for (cmsghdr* c = CMSG_FIRSTHDR(&message); c != nullptr; c = CMSG_NXTHDR(&message, c)) {
    if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SO_TIMESTAMPNS) {
      timespec stamp{};
      std::memcpy(&stamp, CMSG_DATA(c), sizeof stamp);
      out.kernel_ns = static_cast<std::int64_t>(stamp.tv_sec) * 1'000'000'000 + stamp.tv_nsec;
    }
  }
  out.frame.timestamp_ns = out.kernel_ns;
  return true;
}

}  // namespace hil::latency
