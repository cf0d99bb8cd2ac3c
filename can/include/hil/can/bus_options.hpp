#pragma once
// What a user of a bus configures, common to SocketCanBus and VirtualBus, so that
// code above can/ configures both the same way.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace hil::can {

// One exact identifier to receive (the ID and its 11/29-bit kind must both match).
struct ReceiveFilter {
  std::uint32_t id = 0;
  bool extended = false;
};

// What send() does when the transmit queue is full (ENOBUFS/EAGAIN).
enum class TxPolicy : std::uint8_t {
  kDrop,             // drop the frame, count tx_dropped
  kRetryNextPeriod,  // keep it in a bounded FIFO, retried on the next send()/poll()
};

struct BusOptions {
  // Exact-ID receive filters. Empty: receive every identifier.
  std::vector<ReceiveFilter> receive_ids;
  bool fd = false;  // CAN FD: send and receive FD frames (the interface must be FD-capable)
  TxPolicy tx_policy = TxPolicy::kDrop;
  std::size_t tx_retry_capacity = 64;  // frames kept for kRetryNextPeriod; full: new frame dropped
};

}  // namespace hil::can
