#include "hil/can/socketcan_bus.hpp"

#include <fcntl.h>
#include <linux/can.h>
#include <linux/can/raw.h>
#include <linux/sock_diag.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <utility>
#include <vector>

#include "error_frame.hpp"
#include "hil/can/frame_check.hpp"
#include "retrying_transmitter.hpp"

namespace hil::can {
namespace {

std::int64_t monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return std::int64_t{ts.tv_sec} * 1'000'000'000 + ts.tv_nsec;
}

// Room for the two control messages we ask for: SCM_TIMESTAMPNS and SO_RXQ_OVFL.
struct alignas(cmsghdr) ControlBuffer {
  std::array<char, CMSG_SPACE(sizeof(timespec)) + CMSG_SPACE(sizeof(std::uint32_t))> bytes;
};

// Why opening failed; the fatal ones become SocketCanError at construction.
enum class OpenFailure { kNone, kNoSocketCan, kNoInterface, kNotFdCapable, kOther };

struct OpenResult {
  int fd = -1;
  bool interface_up = false;
  OpenFailure failure = OpenFailure::kNone;
  int error = 0;          // errno of the failing call
  const char* step = "";  // the failing call, for the message
};

class Socket {
 public:
  explicit Socket(int fd) : fd_(fd) {}
  ~Socket() {
    if (fd_ >= 0) ::close(fd_);
  }
  Socket(const Socket&) = delete;
  Socket& operator=(const Socket&) = delete;
  int get() const { return fd_; }
  int release() { return std::exchange(fd_, -1); }

 private:
  int fd_;
};

ifreq interface_request(const std::string& name) {
  ifreq ifr{};
  std::memcpy(ifr.ifr_name, name.c_str(), name.size() + 1);  // length checked at construction
  return ifr;
}

template <typename T>
bool set_option(int fd, int level, int name, const T& value) {
  return setsockopt(fd, level, name, &value, sizeof(value)) == 0;
}

OpenResult open_socket(const SocketCanOptions& options, const std::vector<can_filter>& filters) {
  OpenResult result;
  auto fail = [&result](OpenFailure failure, const char* step) {
    result.failure = failure;
    result.error = errno;
    result.step = step;
    return result;
  };
  Socket socket(::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW));
  if (socket.get() < 0) {
    const bool no_can = errno == EAFNOSUPPORT || errno == EPROTONOSUPPORT;
    return fail(no_can ? OpenFailure::kNoSocketCan : OpenFailure::kOther, "socket(AF_CAN)");
  }
  const int fd = socket.get();
  ifreq ifr = interface_request(options.interface);
  if (ioctl(fd, SIOCGIFINDEX, &ifr) < 0) {
    return fail(errno == ENODEV ? OpenFailure::kNoInterface : OpenFailure::kOther, "SIOCGIFINDEX");
  }
  const int ifindex = ifr.ifr_ifindex;
  if (options.fd) {
    if (ioctl(fd, SIOCGIFMTU, &ifr) < 0) return fail(OpenFailure::kOther, "SIOCGIFMTU");
    if (ifr.ifr_mtu != CANFD_MTU) {
      errno = EPROTONOSUPPORT;
      return fail(OpenFailure::kNotFdCapable, "MTU check (interface MTU is not CANFD_MTU)");
    }
  }
  // No filter list means "receive all", the CAN_RAW default; an empty list would mean none.
  if (!filters.empty() &&
      setsockopt(fd, SOL_CAN_RAW, CAN_RAW_FILTER, filters.data(),
                 static_cast<socklen_t>(filters.size() * sizeof(can_filter))) < 0) {
    return fail(OpenFailure::kOther, "CAN_RAW_FILTER");
  }
  const can_err_mask_t error_classes = CAN_ERR_MASK;
  const int on = 1;
  const int off = 0;
  if (!set_option(fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, error_classes)) {
    return fail(OpenFailure::kOther, "CAN_RAW_ERR_FILTER");
  }
  // Loopback stays on so other local sockets (candump, an ECU process) see our frames;
  // our own frames are not received back.
  if (!set_option(fd, SOL_CAN_RAW, CAN_RAW_RECV_OWN_MSGS, off)) {
    return fail(OpenFailure::kOther, "CAN_RAW_RECV_OWN_MSGS");
  }
  if (options.fd && !set_option(fd, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, on)) {
    return fail(OpenFailure::kNotFdCapable, "CAN_RAW_FD_FRAMES");
  }
  if (options.receive_buffer_bytes > 0 &&
      !set_option(fd, SOL_SOCKET, SO_RCVBUFFORCE, options.receive_buffer_bytes) &&
      !set_option(fd, SOL_SOCKET, SO_RCVBUF, options.receive_buffer_bytes)) {
    return fail(OpenFailure::kOther, "SO_RCVBUF");
  }
  if (!set_option(fd, SOL_SOCKET, SO_TIMESTAMPNS, on))
    return fail(OpenFailure::kOther, "SO_TIMESTAMPNS");
  if (!set_option(fd, SOL_SOCKET, SO_RXQ_OVFL, on)) return fail(OpenFailure::kOther, "SO_RXQ_OVFL");
  sockaddr_can address{};
  address.can_family = AF_CAN;
  address.can_ifindex = ifindex;
  if (bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof(address)) < 0) {
    return fail(errno == ENODEV ? OpenFailure::kNoInterface : OpenFailure::kOther, "bind");
  }
  if (ioctl(fd, SIOCGIFFLAGS, &ifr) < 0) {
    return fail(errno == ENODEV ? OpenFailure::kNoInterface : OpenFailure::kOther, "SIOCGIFFLAGS");
  }
  result.interface_up = (ifr.ifr_flags & IFF_UP) != 0;
  result.fd = socket.release();
  return result;
}

std::vector<can_filter> kernel_filters(const std::vector<ReceiveFilter>& receive_ids) {
  std::vector<can_filter> filters;
  filters.reserve(receive_ids.size());
  for (const ReceiveFilter& wanted : receive_ids) {
    const canid_t max_id = wanted.extended ? CAN_EFF_MASK : CAN_SFF_MASK;
    if (wanted.id > max_id) {
      char message[96];
      std::snprintf(message, sizeof(message), "SocketCanBus: receive filter ID 0x%X exceeds %s",
                    wanted.id, wanted.extended ? "29 bits" : "11 bits (not marked extended)");
      throw SocketCanError(message);
    }
    // Exact match on the identifier, the EFF flag and RTR=0 (data frames only).
    const canid_t flags = wanted.extended ? CAN_EFF_FLAG : 0;
    filters.push_back({wanted.id | flags, max_id | CAN_EFF_FLAG | CAN_RTR_FLAG});
  }
  return filters;
}

}  // namespace

struct SocketCanBus::Impl {
  explicit Impl(SocketCanOptions opts)
      : options(std::move(opts)),
        filters(kernel_filters(options.receive_ids)),
        transmitter(options.tx_policy, options.tx_retry_capacity),
        rx_frames(options.receive_batch),
        rx_iov(options.receive_batch),
        rx_control(options.receive_batch),
        rx_messages(options.receive_batch) {
    for (std::size_t i = 0; i < options.receive_batch; ++i) {
      rx_iov[i] = {&rx_frames[i], sizeof(canfd_frame)};
      msghdr& header = rx_messages[i].msg_hdr;
      header.msg_iov = &rx_iov[i];
      header.msg_iovlen = 1;
      header.msg_control = rx_control[i].bytes.data();
    }
    backoff_ns = min_backoff_ns();
  }

  std::string describe(const OpenResult& r) const {
    std::string message = "SocketCanBus(" + options.interface + "): ";
    switch (r.failure) {
      case OpenFailure::kNoSocketCan:
        message += "the kernel has no SocketCAN (load modules can, can-raw; vcan for vcan0)";
        break;
      case OpenFailure::kNoInterface:
        message += "no such CAN interface (for vcan: ip link add dev " + options.interface +
                   " type vcan && ip link set " + options.interface + " up)";
        break;
      case OpenFailure::kNotFdCapable:
        message +=
            "CAN FD requested but the interface is not FD-capable (MTU must be 72: "
            "ip link set " +
            options.interface + " mtu 72)";
        break;
      case OpenFailure::kOther:
      case OpenFailure::kNone:
        message += "cannot open";
        break;
    }
    return message + " [" + r.step + ": " + std::strerror(r.error) + "]";
  }

  // Installs a freshly opened socket; false (nothing changed) if opening failed.
  bool try_open(OpenResult& result) {
    result = open_socket(options, filters);
    if (result.fd < 0) return false;
    close_socket();
    fd = result.fd;
    last_overflow_count = 0;
    link = result.interface_up ? BusState::kUp : BusState::kDown;
    controller = BusState::kUp;
    return true;
  }

  void close_socket() {
    if (fd >= 0) ::close(fd);
    fd = -1;
  }

  void start_outage(BusState outage) {
    if (outage == BusState::kGone) close_socket();
    if (link == BusState::kUp) {
      backoff_ns = min_backoff_ns();
      next_reopen_ns = monotonic_ns();  // first check at once, then back off
    }
    link = outage;
    transmitter.drop_waiting(counters);
  }

  void end_outage() {
    link = BusState::kUp;
    controller = BusState::kUp;
    ++counters.reconnects;
  }

  // Maps a socket error to the outage it means.
  void on_socket_error(int error) {
    start_outage(error == ENETDOWN ? BusState::kDown : BusState::kGone);
  }

  std::int64_t min_backoff_ns() const {
    return std::chrono::nanoseconds(options.reopen_backoff_min).count();
  }

  void try_reconnect() {
    const std::int64_t now = monotonic_ns();
    if (now < next_reopen_ns) return;
    ++counters.reopen_attempts;
    if (link == BusState::kDown && fd >= 0) {
      // Still bound with our filters: resume the same socket once the interface is up.
      ifreq ifr = interface_request(options.interface);
      if (ioctl(fd, SIOCGIFFLAGS, &ifr) == 0) {
        if (ifr.ifr_flags & IFF_UP) return end_outage();
      } else {
        start_outage(BusState::kGone);
      }
    } else {
      OpenResult result;
      if (try_open(result) && link == BusState::kUp) return end_outage();
    }
    next_reopen_ns = now + backoff_ns;
    backoff_ns =
        std::min(2 * backoff_ns, std::chrono::nanoseconds(options.reopen_backoff_max).count());
  }

  TransmitAttempt transmit(const Frame& frame) {
    canfd_frame raw{};
    raw.can_id = frame.id | (frame.extended ? CAN_EFF_FLAG : 0U) | (frame.rtr ? CAN_RTR_FLAG : 0U);
    raw.len = frame.len;
    if (frame.brs) raw.flags = CANFD_BRS;
    if (!frame.rtr) std::copy_n(frame.data.begin(), frame.len, raw.data);
    const std::size_t size = frame.fd ? CANFD_MTU : CAN_MTU;
    const ssize_t written = ::send(fd, &raw, size, MSG_DONTWAIT);
    if (written == static_cast<ssize_t>(size)) return TransmitAttempt::kSent;
    if (written < 0 && (errno == ENOBUFS || errno == EAGAIN)) return TransmitAttempt::kQueueFull;
    if (written < 0 && (errno == ENETDOWN || errno == ENODEV || errno == ENXIO)) {
      on_socket_error(errno == ENETDOWN ? ENETDOWN : ENODEV);
    }
    return TransmitAttempt::kFailed;
  }

  // The kernel's drop count only grows; values may arrive out of date (a frame's stamp
  // is taken when it was queued), so only a newer value adds.
  void account_drops(std::uint32_t dropped_total) {
    const auto newer_by = static_cast<std::int32_t>(dropped_total - last_overflow_count);
    if (newer_by <= 0) return;
    counters.rx_dropped_by_kernel += static_cast<std::uint32_t>(newer_by);
    last_overflow_count = dropped_total;
  }

  // SO_RXQ_OVFL only reports drops with the next frame that makes it into the queue; after
  // a burst that ends in drops, nothing would tell. SO_MEMINFO reads the count now.
  void reconcile_drops() {
    std::array<std::uint32_t, SK_MEMINFO_VARS> meminfo{};
    socklen_t size = sizeof(meminfo);
    if (getsockopt(fd, SOL_SOCKET, SO_MEMINFO, meminfo.data(), &size) == 0 &&
        size >= (SK_MEMINFO_DROPS + 1) * sizeof(std::uint32_t)) {
      account_drops(meminfo[SK_MEMINFO_DROPS]);
    }
  }

  // One received message into `out`; false if it was not a data frame for the caller.
  bool decode(std::size_t index, Frame& out) {
    const mmsghdr& message = rx_messages[index];
    const msghdr& header = message.msg_hdr;
    std::int64_t timestamp_ns = 0;
    for (cmsghdr* c = CMSG_FIRSTHDR(&header); c != nullptr;
         c = CMSG_NXTHDR(const_cast<msghdr*>(&header), c)) {
      if (c->cmsg_level != SOL_SOCKET) continue;
      if (c->cmsg_type == SCM_TIMESTAMPNS) {
        timespec ts;
        std::memcpy(&ts, CMSG_DATA(c), sizeof(ts));
        timestamp_ns = std::int64_t{ts.tv_sec} * 1'000'000'000 + ts.tv_nsec;
      } else if (c->cmsg_type == SO_RXQ_OVFL) {
        std::uint32_t dropped_total;  // socket's cumulative drop count when this frame queued
        std::memcpy(&dropped_total, CMSG_DATA(c), sizeof(dropped_total));
        account_drops(dropped_total);
      }
    }
    const canfd_frame& raw = rx_frames[index];
    const bool fd_frame = message.msg_len == CANFD_MTU;
    const bool size_ok = message.msg_len == CAN_MTU || fd_frame;
    if (!size_ok || (header.msg_flags & MSG_TRUNC) != 0) {
      ++counters.rx_invalid;
      return false;
    }
    if (raw.can_id & CAN_ERR_FLAG) {
      std::span<const std::uint8_t, 8> error_data(raw.data, 8);
      if (const auto reported = count_error_frame(raw.can_id, error_data, counters)) {
        controller = *reported;
      }
      return false;
    }
    if (raw.len > (fd_frame ? kMaxFdPayload : kMaxClassicPayload) ||
        (fd_frame && !is_fd_length(raw.len))) {
      ++counters.rx_invalid;
      return false;
    }
    out.extended = (raw.can_id & CAN_EFF_FLAG) != 0;
    out.id = raw.can_id & (out.extended ? CAN_EFF_MASK : CAN_SFF_MASK);
    out.rtr = !fd_frame && (raw.can_id & CAN_RTR_FLAG) != 0;
    out.fd = fd_frame;
    out.brs = fd_frame && (raw.flags & CANFD_BRS) != 0;
    out.len = raw.len;
    out.data.fill(0);
    if (!out.rtr) std::copy_n(raw.data, raw.len, out.data.begin());
    out.timestamp_ns = timestamp_ns;
    ++counters.rx_frames;
    return true;
  }

  std::size_t receive(std::span<Frame> out) {
    std::size_t count = 0;
    while (fd >= 0 && count < out.size()) {
      const std::size_t want = std::min(out.size() - count, options.receive_batch);
      for (std::size_t i = 0; i < want; ++i) {
        rx_messages[i].msg_hdr.msg_controllen = sizeof(ControlBuffer);
        rx_messages[i].msg_hdr.msg_flags = 0;
      }
      const int got =
          recvmmsg(fd, rx_messages.data(), static_cast<unsigned>(want), MSG_DONTWAIT, nullptr);
      if (got < 0) {
        if (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) on_socket_error(errno);
        break;
      }
      for (std::size_t i = 0; i < static_cast<std::size_t>(got); ++i) {
        if (decode(i, out[count])) ++count;
      }
      if (static_cast<std::size_t>(got) < want) break;  // queue drained
    }
    return count;
  }

  SocketCanOptions options;
  std::vector<can_filter> filters;
  RetryingTransmitter transmitter;
  std::vector<canfd_frame> rx_frames;
  std::vector<iovec> rx_iov;
  std::vector<ControlBuffer> rx_control;
  std::vector<mmsghdr> rx_messages;
  BusCounters counters;
  int fd = -1;
  BusState link = BusState::kGone;        // kUp, kDown or kGone
  BusState controller = BusState::kUp;    // kUp, kErrorPassive or kBusOff, from error frames
  std::uint32_t last_overflow_count = 0;  // SO_RXQ_OVFL value last seen on this socket
  std::int64_t next_reopen_ns = 0;
  std::int64_t backoff_ns = 0;
};

SocketCanBus::SocketCanBus(SocketCanOptions options) {
  if (options.interface.empty() || options.interface.size() >= IFNAMSIZ) {
    throw SocketCanError("SocketCanBus: interface name '" + options.interface +
                         "' must have 1 to " + std::to_string(IFNAMSIZ - 1) + " characters");
  }
  if (options.receive_buffer_bytes < 0) {
    throw SocketCanError("SocketCanBus: receive_buffer_bytes must be >= 0");
  }
  if (options.receive_batch == 0) throw SocketCanError("SocketCanBus: receive_batch must be > 0");
  if (options.reopen_backoff_min.count() <= 0 ||
      options.reopen_backoff_max < options.reopen_backoff_min) {
    throw SocketCanError("SocketCanBus: need 0 < reopen_backoff_min <= reopen_backoff_max");
  }
  impl_ = std::make_unique<Impl>(std::move(options));
  OpenResult result;
  if (impl_->try_open(result)) return;
  const bool transient = result.failure == OpenFailure::kNoInterface;
  if (!transient || !impl_->options.wait_for_interface)
    throw SocketCanError(impl_->describe(result));
  impl_->link = BusState::kUp;  // so that start_outage() schedules the first reopen
  impl_->start_outage(BusState::kGone);
}

SocketCanBus::~SocketCanBus() { impl_->close_socket(); }

std::size_t SocketCanBus::receive(std::span<Frame> out) { return impl_->receive(out); }

SendResult SocketCanBus::send(const Frame& frame) {
  Impl& d = *impl_;
  if (!is_sendable(frame, d.options.fd)) {
    ++d.counters.tx_invalid;
    return SendResult::kInvalid;
  }
  if (d.link != BusState::kUp) {
    ++d.counters.tx_dropped;
    return SendResult::kDropped;
  }
  return d.transmitter.send(frame, d.counters, [&d](const Frame& f) { return d.transmit(f); });
}

void SocketCanBus::poll() {
  Impl& d = *impl_;
  if (d.link == BusState::kUp) {
    d.reconcile_drops();
    d.transmitter.flush(d.counters, [&d](const Frame& f) { return d.transmit(f); });
  } else {
    d.try_reconnect();
  }
}

BusState SocketCanBus::state() const {
  return impl_->link == BusState::kUp ? impl_->controller : impl_->link;
}

const BusCounters& SocketCanBus::counters() const { return impl_->counters; }

const SocketCanOptions& SocketCanBus::options() const { return impl_->options; }

}  // namespace hil::can
