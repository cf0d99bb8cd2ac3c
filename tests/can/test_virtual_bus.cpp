#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "hil/can/virtual_bus.hpp"

namespace hil::can {
namespace {

Frame make_frame(std::uint32_t id, std::uint8_t len, std::uint8_t first_byte = 0) {
  Frame f;
  f.id = id;
  f.len = len;
  for (std::uint8_t i = 0; i < len; ++i) f.data[i] = static_cast<std::uint8_t>(first_byte + i);
  return f;
}

// A clock that ticks 1000 ns per reading, so stamps are known in advance.
struct TickingClock {
  std::int64_t now = 0;
  VirtualMedium::TimeSource source() {
    return [this] { return now += 1000; };
  }
};

std::vector<Frame> drain(Bus& bus) {
  std::vector<Frame> all;
  std::array<Frame, 7> batch;
  while (const std::size_t n = bus.receive(batch))
    all.insert(all.end(), batch.begin(), batch.begin() + static_cast<long>(n));
  return all;
}

TEST(VirtualBus, FrameReachesEveryOtherEndpointButNotItsSender) {
  TickingClock clock;
  VirtualMedium medium(clock.source());
  VirtualBus sim(medium), ecu(medium), logger(medium);
  Frame sent = make_frame(0x123, 8, 0xA0);
  sent.extended = true;
  ASSERT_EQ(sim.send(sent), SendResult::kSent);

  for (Bus* bus : {static_cast<Bus*>(&ecu), static_cast<Bus*>(&logger)}) {
    const std::vector<Frame> got = drain(*bus);
    ASSERT_EQ(got.size(), 1u);
    EXPECT_EQ(got[0].id, 0x123u);
    EXPECT_TRUE(got[0].extended);
    EXPECT_EQ(got[0].len, 8);
    EXPECT_EQ(got[0].data, sent.data);
    EXPECT_EQ(got[0].timestamp_ns, 1000);  // the first clock reading
  }
  EXPECT_TRUE(drain(sim).empty());
  EXPECT_EQ(sim.counters().tx_frames, 1u);
  EXPECT_EQ(ecu.counters().rx_frames, 1u);
}

TEST(VirtualBus, FramesArriveInSendOrderAcrossPartialReceives) {
  VirtualMedium medium;
  VirtualBus a(medium), b(medium);
  for (std::uint32_t id = 1; id <= 20; ++id)
    ASSERT_EQ(a.send(make_frame(id, 1)), SendResult::kSent);
  const std::vector<Frame> got = drain(b);  // batches of 7: 7 + 7 + 6
  ASSERT_EQ(got.size(), 20u);
  for (std::uint32_t i = 0; i < 20; ++i) EXPECT_EQ(got[i].id, i + 1);
}

TEST(VirtualBus, ExactIdFiltersTellStandardFromExtended) {
  VirtualMedium medium;
  VirtualBusOptions only_0x100;
  only_0x100.receive_ids = {{0x100, false}, {0x18FF0001, true}};
  VirtualBus sender(medium), receiver(medium, only_0x100);
  Frame ext_0x100 = make_frame(0x100, 2);
  ext_0x100.extended = true;
  Frame ext_wanted = make_frame(0x18FF0001, 2);
  ext_wanted.extended = true;
  sender.send(make_frame(0x101, 2));
  sender.send(ext_0x100);
  sender.send(make_frame(0x100, 2));
  sender.send(ext_wanted);
  const std::vector<Frame> got = drain(receiver);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].id, 0x100u);
  EXPECT_FALSE(got[0].extended);
  EXPECT_EQ(got[1].id, 0x18FF0001u);
  EXPECT_TRUE(got[1].extended);
}

TEST(VirtualBus, FdFramesNeedFdOnBothEnds) {
  VirtualMedium medium;
  VirtualBusOptions fd_options;
  fd_options.fd = true;
  VirtualBus classic(medium), fd_a(medium, fd_options), fd_b(medium, fd_options);
  Frame fd = make_frame(0x200, 64, 1);
  fd.fd = true;
  fd.brs = true;
  EXPECT_EQ(classic.send(fd), SendResult::kInvalid);
  EXPECT_EQ(classic.counters().tx_invalid, 1u);
  EXPECT_EQ(fd_a.send(fd), SendResult::kSent);
  const std::vector<Frame> got = drain(fd_b);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_TRUE(got[0].fd);
  EXPECT_TRUE(got[0].brs);
  EXPECT_EQ(got[0].len, 64);
  EXPECT_EQ(got[0].data[63], 64);
  EXPECT_TRUE(drain(classic).empty());  // a classic socket never sees FD frames
}

TEST(VirtualBus, MalformedFramesAreRejectedAndCounted) {
  VirtualMedium medium;
  VirtualBus a(medium), b(medium);
  EXPECT_EQ(a.send(make_frame(0x800, 1)), SendResult::kInvalid);  // 12 bits, not extended
  EXPECT_EQ(a.send(make_frame(0x100, 9)), SendResult::kInvalid);  // 9 bytes classic
  EXPECT_EQ(a.counters().tx_invalid, 2u);
  EXPECT_EQ(a.counters().tx_frames, 0u);
  EXPECT_TRUE(drain(b).empty());
}

TEST(VirtualBus, ReceiveQueueOverflowIsCountedNotHidden) {
  VirtualMedium medium;
  VirtualBusOptions small;
  small.receive_queue_capacity = 4;
  VirtualBus sender(medium), receiver(medium, small);
  for (std::uint32_t id = 1; id <= 10; ++id) sender.send(make_frame(id, 0));
  const std::vector<Frame> got = drain(receiver);
  ASSERT_EQ(got.size(), 4u);
  EXPECT_EQ(got.front().id, 1u);  // the oldest frames are kept, like a socket queue
  EXPECT_EQ(got.back().id, 4u);
  EXPECT_EQ(receiver.counters().rx_dropped_by_kernel, 6u);
  EXPECT_EQ(receiver.counters().rx_frames, 4u);
}

TEST(VirtualBus, FullTransmitQueueDropsUnderDropPolicy) {
  VirtualMedium medium;
  VirtualBus a(medium), b(medium);
  medium.set_transmit_blocked(true);
  EXPECT_EQ(a.send(make_frame(1, 0)), SendResult::kDropped);
  medium.set_transmit_blocked(false);
  a.poll();
  EXPECT_TRUE(drain(b).empty());
  EXPECT_EQ(a.counters().tx_dropped, 1u);
  EXPECT_EQ(a.counters().tx_retried, 0u);
}

TEST(VirtualBus, RetryPolicyKeepsOrderAndBound) {
  VirtualMedium medium;
  VirtualBusOptions retry;
  retry.tx_policy = TxPolicy::kRetryNextPeriod;
  retry.tx_retry_capacity = 3;
  VirtualBus a(medium, retry), b(medium);
  medium.set_transmit_blocked(true);
  for (std::uint32_t id = 1; id <= 3; ++id) {
    EXPECT_EQ(a.send(make_frame(id, 0)), SendResult::kQueuedForRetry);
  }
  EXPECT_EQ(a.send(make_frame(4, 0)), SendResult::kDropped);  // bound reached
  medium.set_transmit_blocked(false);
  // The next send goes out behind the three waiting frames, never before them.
  EXPECT_EQ(a.send(make_frame(5, 0)), SendResult::kSent);
  const std::vector<Frame> got = drain(b);
  ASSERT_EQ(got.size(), 4u);
  EXPECT_EQ(got[0].id, 1u);
  EXPECT_EQ(got[1].id, 2u);
  EXPECT_EQ(got[2].id, 3u);
  EXPECT_EQ(got[3].id, 5u);
  EXPECT_EQ(a.counters().tx_retried, 3u);
  EXPECT_EQ(a.counters().tx_dropped, 1u);
  EXPECT_EQ(a.counters().tx_frames, 4u);
}

TEST(VirtualBus, PollRetriesWaitingFrames) {
  VirtualMedium medium;
  VirtualBusOptions retry;
  retry.tx_policy = TxPolicy::kRetryNextPeriod;
  VirtualBus a(medium, retry), b(medium);
  medium.set_transmit_blocked(true);
  a.send(make_frame(7, 0));
  a.poll();
  EXPECT_TRUE(drain(b).empty());
  medium.set_transmit_blocked(false);
  a.poll();
  const std::vector<Frame> got = drain(b);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].id, 7u);
}

TEST(VirtualBus, OutageIsReportedDropsStaleFramesAndCountsReconnect) {
  VirtualMedium medium;
  VirtualBusOptions retry;
  retry.tx_policy = TxPolicy::kRetryNextPeriod;
  VirtualBus a(medium, retry), b(medium);
  medium.set_transmit_blocked(true);
  a.send(make_frame(1, 0));  // waiting
  medium.set_transmit_blocked(false);
  medium.set_state(BusState::kGone);
  EXPECT_EQ(a.state(), BusState::kGone);
  EXPECT_EQ(a.send(make_frame(2, 0)), SendResult::kDropped);
  EXPECT_EQ(a.counters().tx_dropped, 2u);  // the waiting frame is stale too
  medium.set_state(BusState::kUp);
  a.poll();
  b.poll();
  EXPECT_EQ(a.state(), BusState::kUp);
  EXPECT_EQ(a.counters().reconnects, 1u);
  EXPECT_EQ(b.counters().reconnects, 1u);
  EXPECT_EQ(a.send(make_frame(3, 0)), SendResult::kSent);
  const std::vector<Frame> got = drain(b);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].id, 3u);
}

TEST(VirtualBus, BusOffDropsSendsButErrorPassiveStillTransmits) {
  VirtualMedium medium;
  VirtualBus a(medium), b(medium);
  medium.set_state(BusState::kErrorPassive);
  EXPECT_EQ(a.state(), BusState::kErrorPassive);
  EXPECT_EQ(a.send(make_frame(1, 0)), SendResult::kSent);
  medium.set_state(BusState::kBusOff);
  EXPECT_EQ(a.send(make_frame(2, 0)), SendResult::kDropped);
  EXPECT_EQ(drain(b).size(), 1u);
}

TEST(VirtualBus, EndpointLeavingTheMediumStopsReceiving) {
  VirtualMedium medium;
  VirtualBus a(medium);
  { VirtualBus temporary(medium); }
  EXPECT_EQ(a.send(make_frame(1, 0)), SendResult::kSent);  // no dangling peer touched
}

}  // namespace
}  // namespace hil::can
