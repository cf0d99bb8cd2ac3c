#pragma once
// The transmit policy shared by both buses: a frame the driver cannot take now
// (queue full) is dropped or kept, in order, for the next period; frames behind
// a waiting frame queue up behind it so that per-ID order is never inverted.
#include <cstddef>

#include "fixed_ring.hpp"
#include "hil/can/bus.hpp"
#include "hil/can/bus_options.hpp"

namespace hil::can {

// What one attempt to hand a frame to the driver did.
// kFailed: not sendable now for another reason (link down, removed); the frame and all
// waiting frames are dropped, as they would be stale when the link returns.
enum class TransmitAttempt { kSent, kQueueFull, kFailed };

class RetryingTransmitter {
 public:
  RetryingTransmitter(TxPolicy policy, std::size_t capacity)
      : policy_(policy), waiting_(policy == TxPolicy::kRetryNextPeriod ? capacity : 0) {}

  // `attempt(const Frame&) -> TransmitAttempt` hands one frame to the driver.
  template <typename Attempt>
  SendResult send(const Frame& frame, BusCounters& counters, Attempt&& attempt) {
    if (!flush(counters, attempt)) return enqueue_or_drop(frame, counters);
    switch (attempt(frame)) {
      case TransmitAttempt::kSent:
        ++counters.tx_frames;
        return SendResult::kSent;
      case TransmitAttempt::kQueueFull:
        return enqueue_or_drop(frame, counters);
      case TransmitAttempt::kFailed:
        break;
    }
    ++counters.tx_dropped;
    return SendResult::kDropped;
  }

  // Sends waiting frames in order; true when none is left waiting.
  template <typename Attempt>
  bool flush(BusCounters& counters, Attempt&& attempt) {
    while (!waiting_.empty()) {
      switch (attempt(waiting_.front())) {
        case TransmitAttempt::kSent:
          ++counters.tx_frames;
          waiting_.pop();
          break;
        case TransmitAttempt::kQueueFull:
          return false;
        case TransmitAttempt::kFailed:
          drop_waiting(counters);
          return true;
      }
    }
    return true;
  }

  // On an outage waiting frames are stale: dropped and counted.
  void drop_waiting(BusCounters& counters) {
    counters.tx_dropped += waiting_.size();
    waiting_.clear();
  }

  std::size_t waiting() const { return waiting_.size(); }

 private:
  SendResult enqueue_or_drop(const Frame& frame, BusCounters& counters) {
    if (policy_ == TxPolicy::kRetryNextPeriod && waiting_.push(frame)) {
      ++counters.tx_retried;
      return SendResult::kQueuedForRetry;
    }
    ++counters.tx_dropped;
    return SendResult::kDropped;
  }

  TxPolicy policy_;
  FixedRing<Frame> waiting_;
};

}  // namespace hil::can
