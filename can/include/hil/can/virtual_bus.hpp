#pragma once
// An in-process CAN medium with any number of endpoints, for deterministic tests of
// everything above can/. A frame sent by one endpoint is delivered at once, in send
// order, to every other endpoint whose filters and FD setting accept it (as with
// CAN_RAW: own frames are not received back). Each endpoint has a bounded receive
// queue; overflow is counted as rx_dropped_by_kernel, like SO_RXQ_OVFL.
//
// Fault injection on the medium: link down / removed (ENETDOWN/ENODEV outages),
// transmit queue full (ENOBUFS), controller states (error passive, bus-off).
//
// Thread-safe: endpoints may be driven from different threads (one mutex in the medium).
// An endpoint's counters() are written only by calls on that endpoint.
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

#include "hil/can/bus.hpp"
#include "hil/can/bus_options.hpp"

namespace hil::can {

class VirtualBus;
enum class TransmitAttempt;

class VirtualMedium {
 public:
  // Receive timestamps in ns; default: CLOCK_MONOTONIC. Inject for reproducible stamps.
  using TimeSource = std::function<std::int64_t()>;

  explicit VirtualMedium(TimeSource time_source = {});
  ~VirtualMedium();
  VirtualMedium(const VirtualMedium&) = delete;
  VirtualMedium& operator=(const VirtualMedium&) = delete;

  // Outages and controller states as the endpoints will see them: kDown/kGone make sends
  // fail (dropped, counted) and deliver nothing; kErrorPassive/kBusOff are reported by
  // state() (bus-off also drops sends). kUp restores; endpoints count a reconnect.
  void set_state(BusState state);
  BusState state() const;

  // Simulates a full transmit queue (ENOBUFS) for every endpoint while true.
  void set_transmit_blocked(bool blocked);

 private:
  friend class VirtualBus;
  struct Endpoint;
  void attach(Endpoint* endpoint);
  void detach(Endpoint* endpoint);
  // Hands one frame to every accepting peer; caller holds mutex_.
  TransmitAttempt deliver(Endpoint& from, const Frame& frame);

  TimeSource time_source_;
  mutable std::mutex mutex_;
  std::vector<Endpoint*> endpoints_;
  BusState state_ = BusState::kUp;
  std::uint64_t outages_ = 0;  // times the medium left kUp/kErrorPassive
  bool transmit_blocked_ = false;
};

struct VirtualBusOptions : BusOptions {
  std::size_t receive_queue_capacity = 1024;  // frames; overflow counted and dropped
};

class VirtualBus final : public Bus {
 public:
  VirtualBus(VirtualMedium& medium, VirtualBusOptions options = {});
  ~VirtualBus() override;
  VirtualBus(const VirtualBus&) = delete;
  VirtualBus& operator=(const VirtualBus&) = delete;

  std::size_t receive(std::span<Frame> out) override;
  SendResult send(const Frame& frame) override;
  void poll() override;
  BusState state() const override;
  const BusCounters& counters() const override;

 private:
  VirtualMedium& medium_;
  std::unique_ptr<VirtualMedium::Endpoint> endpoint_;
};

}  // namespace hil::can
