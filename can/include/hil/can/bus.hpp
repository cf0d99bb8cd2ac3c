#pragma once
// The transport interface everything above can/ talks to. Both implementations
// (SocketCanBus on a real or virtual interface, VirtualBus in-process) are
// non-blocking: receive() returns what is queued now, send() never waits.
#include <cstddef>
#include <cstdint>
#include <span>

#include "hil/can/frame.hpp"

namespace hil::can {

enum class BusState : std::uint8_t {
  kUp,            // interface up, socket open
  kDown,          // interface down (ENETDOWN); reopen attempts continue
  kGone,          // interface removed (ENODEV); reopen attempts continue
  kErrorPassive,  // controller reported error passive
  kBusOff,        // controller reported bus-off
};

const char* to_string(BusState state);

enum class SendResult : std::uint8_t {
  kSent,
  kQueuedForRetry,  // transmit queue full; kept and retried on the next send()/poll()
  kDropped,         // transmit queue full or interface down; frame dropped and counted
  kInvalid,         // frame not valid for this bus (length, FD on a classic bus); counted
};

// Monotonic counters since open; never reset by a reconnect.
struct BusCounters {
  std::uint64_t rx_frames = 0;
  std::uint64_t tx_frames = 0;
  std::uint64_t rx_dropped_by_kernel = 0;  // SO_RXQ_OVFL
  std::uint64_t tx_dropped = 0;            // ENOBUFS/EAGAIN/ENETDOWN, dropped
  std::uint64_t tx_retried = 0;            // ENOBUFS/EAGAIN, queued for retry
  std::uint64_t tx_invalid = 0;
  std::uint64_t rx_invalid = 0;       // malformed frames (bad length) seen on the socket
  std::uint64_t reconnects = 0;       // outages ended: interface back up or reopened
  std::uint64_t reopen_attempts = 0;  // reopen tries while down or gone (back-off paced)
  std::uint64_t rx_error_frames = 0;  // error frames received; each also counted by class below
  // error frames by class (can_err_mask)
  std::uint64_t err_bus_off = 0;
  std::uint64_t err_passive = 0;
  std::uint64_t err_warning = 0;
  std::uint64_t err_controller = 0;
  std::uint64_t err_protocol = 0;
  std::uint64_t err_lost_arbitration = 0;
  std::uint64_t err_restarted = 0;
  std::uint64_t err_other = 0;
};

class Bus {
 public:
  virtual ~Bus() = default;
  // Copies up to out.size() received frames into out; returns how many. Never blocks.
  virtual std::size_t receive(std::span<Frame> out) = 0;
  // Queues one frame for transmission. Never blocks.
  virtual SendResult send(const Frame& frame) = 0;
  // Housekeeping without blocking: retries queued frames and reopens a lost interface
  // (with back-off). Call once per period.
  virtual void poll() = 0;
  virtual BusState state() const = 0;
  virtual const BusCounters& counters() const = 0;
};

}  // namespace hil::can
