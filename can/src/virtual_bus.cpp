#include "hil/can/virtual_bus.hpp"

#include <algorithm>
#include <chrono>

#include "fixed_ring.hpp"
#include "hil/can/frame_check.hpp"
#include "retrying_transmitter.hpp"

namespace hil::can {
namespace {

std::int64_t steady_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

bool accepts(const std::vector<ReceiveFilter>& filters, const Frame& frame) {
  if (frame.rtr && !filters.empty()) return false;  // exact-ID filters pass data frames only
  if (filters.empty()) return true;
  return std::any_of(filters.begin(), filters.end(), [&frame](const ReceiveFilter& f) {
    return f.id == frame.id && f.extended == frame.extended;
  });
}

bool link_usable(BusState state) {
  return state == BusState::kUp || state == BusState::kErrorPassive;
}

}  // namespace

struct VirtualMedium::Endpoint {
  explicit Endpoint(const VirtualBusOptions& opts)
      : options(opts),
        received(opts.receive_queue_capacity),
        transmitter(opts.tx_policy, opts.tx_retry_capacity) {}

  VirtualBusOptions options;
  FixedRing<Frame> received;            // guarded by the medium's mutex
  std::uint64_t dropped_by_medium = 0;  // guarded; folded into counters by the owner
  std::uint64_t dropped_seen = 0;       // owner only
  std::uint64_t outages_seen = 0;       // owner only
  RetryingTransmitter transmitter;      // owner only
  BusCounters counters;                 // owner only
};

VirtualMedium::VirtualMedium(TimeSource time_source)
    : time_source_(time_source ? std::move(time_source) : TimeSource(steady_ns)) {}

VirtualMedium::~VirtualMedium() = default;

void VirtualMedium::set_state(BusState state) {
  const std::lock_guard lock(mutex_);
  if (link_usable(state_) && !link_usable(state)) ++outages_;
  state_ = state;
}

BusState VirtualMedium::state() const {
  const std::lock_guard lock(mutex_);
  return state_;
}

void VirtualMedium::set_transmit_blocked(bool blocked) {
  const std::lock_guard lock(mutex_);
  transmit_blocked_ = blocked;
}

void VirtualMedium::attach(Endpoint* endpoint) {
  const std::lock_guard lock(mutex_);
  endpoints_.push_back(endpoint);
  endpoint->outages_seen = outages_;
}

void VirtualMedium::detach(Endpoint* endpoint) {
  const std::lock_guard lock(mutex_);
  std::erase(endpoints_, endpoint);
}

TransmitAttempt VirtualMedium::deliver(Endpoint& from, const Frame& frame) {
  if (!link_usable(state_)) return TransmitAttempt::kFailed;
  if (transmit_blocked_) return TransmitAttempt::kQueueFull;
  const std::int64_t now = time_source_();
  for (Endpoint* peer : endpoints_) {
    if (peer == &from || (frame.fd && !peer->options.fd) ||
        !accepts(peer->options.receive_ids, frame)) {
      continue;
    }
    Frame delivered = frame;
    delivered.timestamp_ns = now;
    if (!peer->received.push(delivered)) ++peer->dropped_by_medium;
  }
  return TransmitAttempt::kSent;
}

VirtualBus::VirtualBus(VirtualMedium& medium, VirtualBusOptions options)
    : medium_(medium), endpoint_(std::make_unique<VirtualMedium::Endpoint>(options)) {
  medium_.attach(endpoint_.get());
}

VirtualBus::~VirtualBus() { medium_.detach(endpoint_.get()); }

std::size_t VirtualBus::receive(std::span<Frame> out) {
  VirtualMedium::Endpoint& self = *endpoint_;
  const std::lock_guard lock(medium_.mutex_);
  std::size_t count = 0;
  while (count < out.size() && !self.received.empty()) {
    out[count++] = self.received.front();
    self.received.pop();
  }
  self.counters.rx_frames += count;
  self.counters.rx_dropped_by_kernel += self.dropped_by_medium - self.dropped_seen;
  self.dropped_seen = self.dropped_by_medium;
  return count;
}

SendResult VirtualBus::send(const Frame& frame) {
  VirtualMedium::Endpoint& self = *endpoint_;
  if (!is_sendable(frame, self.options.fd)) {
    ++self.counters.tx_invalid;
    return SendResult::kInvalid;
  }
  const std::lock_guard lock(medium_.mutex_);
  return self.transmitter.send(frame, self.counters,
                               [&](const Frame& f) { return medium_.deliver(self, f); });
}

void VirtualBus::poll() {
  VirtualMedium::Endpoint& self = *endpoint_;
  const std::lock_guard lock(medium_.mutex_);
  if (!link_usable(medium_.state_)) {
    self.transmitter.drop_waiting(self.counters);
    return;
  }
  if (self.outages_seen != medium_.outages_) {
    self.counters.reconnects += medium_.outages_ - self.outages_seen;
    self.outages_seen = medium_.outages_;
  }
  self.transmitter.flush(self.counters, [&](const Frame& f) { return medium_.deliver(self, f); });
}

BusState VirtualBus::state() const { return medium_.state(); }

const BusCounters& VirtualBus::counters() const { return endpoint_->counters; }

}  // namespace hil::can
