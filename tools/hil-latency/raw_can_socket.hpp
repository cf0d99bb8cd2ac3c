#pragma once
// A bare CAN_RAW socket for timing: kernel receive timestamps (SO_TIMESTAMPNS),
// and optionally our own transmitted frames received back (CAN_RAW_RECV_OWN_MSGS,
// flagged MSG_CONFIRM) so that a frame's departure is timestamped by the same
// kernel clock as the arrival of its answer. Deliberately independent of
// hil::can::SocketCanBus: the meter should not share code with what it measures.
#include <cstdint>
#include <string>
#include <vector>

#include "hil/can/frame.hpp"

namespace hil::latency {

struct TimedFrame {
  can::Frame frame;
  std::int64_t kernel_ns = 0;  // CLOCK_REALTIME, as stamped by the kernel
  bool own = false;            // our own frame, received back (MSG_CONFIRM)
};

class RawCanSocket {
 public:
  // Throws std::runtime_error naming the interface and the cause.
  RawCanSocket(const std::string& interface, const std::vector<std::uint32_t>& receive_ids,
               bool receive_own);
  ~RawCanSocket();
  RawCanSocket(const RawCanSocket&) = delete;
  RawCanSocket& operator=(const RawCanSocket&) = delete;

  bool send(const can::Frame& frame) noexcept;
  // Waits up to timeout_ms (-1: forever) for one frame. False on timeout or error.
  bool receive(TimedFrame& out, int timeout_ms) noexcept;

 private:
  int fd_ = -1;
};

std::int64_t realtime_now_ns() noexcept;

}  // namespace hil::latency
