#pragma once
#include <array>
#include <span>

#include "hil/can/bus.hpp"

namespace hil::rt::test {

// A bus without locks or allocation: the ECU's frames are queued in a fixed
// array, sent frames are only counted (SocketCanBus is the production bus).
class FixedQueueBus final : public can::Bus {
 public:
  std::size_t receive(std::span<can::Frame> out) override {
    std::size_t n = 0;
    while (n < out.size() && head_ != tail_) out[n++] = queue_[tail_++ % queue_.size()];
    counters_.rx_frames += n;
    return n;
  }
  can::SendResult send(const can::Frame&) override {
    ++counters_.tx_frames;
    return can::SendResult::kSent;
  }
  void poll() override {}
  can::BusState state() const override { return can::BusState::kUp; }
  const can::BusCounters& counters() const override { return counters_; }
  void inject(const can::Frame& frame) { queue_[head_++ % queue_.size()] = frame; }

 private:
  std::array<can::Frame, 64> queue_{};
  std::size_t head_ = 0;
  std::size_t tail_ = 0;
  can::BusCounters counters_;
};

}  // namespace hil::rt::test
