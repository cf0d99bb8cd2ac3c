#pragma once
// Bus over a Linux SocketCAN CAN_RAW socket (vcan0 on a desk, can0 on a rig).
// All buffers are allocated in the constructor; receive(), send() and poll() allocate
// nothing and never block.
#include <chrono>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

#include "hil/can/bus.hpp"
#include "hil/can/bus_options.hpp"

namespace hil::can {

// A configuration or platform problem that waiting will not fix (no AF_CAN in the kernel,
// unknown interface at open, CAN FD asked of a classic interface, bad filter ID).
class SocketCanError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct SocketCanOptions : BusOptions {
  std::string interface = "vcan0";
  std::size_t receive_batch = 64;  // frames per recvmmsg() call
  // Socket receive buffer (SO_RCVBUF; SO_RCVBUFFORCE when allowed). 0: kernel default,
  // about 300 classic frames; a loop polling once per period needs room for one period's
  // worth of traffic.
  int receive_buffer_bytes = 0;
  // true: a missing interface at open is an outage (state kGone, reopened by poll())
  // rather than a SocketCanError.
  bool wait_for_interface = false;
  std::chrono::milliseconds reopen_backoff_min{50};
  std::chrono::milliseconds reopen_backoff_max{2000};
};

class SocketCanBus final : public Bus {
 public:
  // Throws SocketCanError (message names the interface and the cause).
  explicit SocketCanBus(SocketCanOptions options);
  ~SocketCanBus() override;
  SocketCanBus(const SocketCanBus&) = delete;
  SocketCanBus& operator=(const SocketCanBus&) = delete;

  std::size_t receive(std::span<Frame> out) override;
  SendResult send(const Frame& frame) override;
  void poll() override;
  BusState state() const override;
  const BusCounters& counters() const override;

  const SocketCanOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hil::can
