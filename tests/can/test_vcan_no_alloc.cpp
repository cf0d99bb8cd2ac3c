// The per-call paths of SocketCanBus (receive, send, poll), including an outage and a
// reopen, allocate nothing after open: every operator new on this thread is counted
// while a bus call runs. Needs vcan (see test_vcan.cpp).
#include <gtest/gtest.h>

#include <array>
#include <memory>

#include "counting_scope.hpp"
#include "hil/can/socketcan_bus.hpp"
#include "vcan_support.hpp"

namespace hil::can {
namespace {

std::size_t allocations = 0;  // by bus calls, summed over the test

// Runs one bus call with allocation counting on.
template <typename Call>
auto counted(Call&& call) {
  hil::test::CountingScope counting;
  auto result = call();
  allocations += static_cast<std::size_t>(counting.allocations());
  return result;
}

TEST(VcanNoAlloc, ReceiveSendPollOutageAndReopenAllocateNothing) {
  std::unique_ptr<testing::VcanInterface> vcan = testing::VcanInterface::create();
  if (!vcan) GTEST_SKIP() << testing::kNoVcan;
  SocketCanOptions options;
  options.interface = vcan->name();
  options.fd = true;
  options.receive_ids = {{0x100, false}, {0x200, false}};
  options.tx_policy = TxPolicy::kRetryNextPeriod;
  options.reopen_backoff_min = std::chrono::milliseconds(5);
  SocketCanBus bus(options);
  SocketCanBus peer([&] {
    SocketCanOptions o;
    o.interface = vcan->name();
    o.fd = true;
    return o;
  }());
  std::array<Frame, 16> batch;
  Frame frame;
  frame.id = 0x100;
  frame.len = 8;
  Frame fd_frame = frame;
  fd_frame.fd = true;
  fd_frame.len = 64;

  std::size_t received = 0;
  auto exercise = [&] {
    counted([&] { return bus.send(frame); });
    counted([&] { return bus.send(fd_frame); });
    counted([&] { return peer.send(frame); });
    received += counted([&] { return bus.receive(batch); });
    counted([&] {
      bus.poll();
      return 0;
    });
  };
  testing::eventually([&] {
    exercise();
    return received > 10;  // the peer's frames (own frames never come back)
  });
  EXPECT_GT(received, 10u);

  ASSERT_TRUE(vcan->set_up(false));
  testing::eventually([&] {
    exercise();
    return bus.state() == BusState::kDown;
  });
  ASSERT_TRUE(vcan->set_up(true));
  testing::eventually([&] {
    exercise();
    return bus.state() == BusState::kUp;
  });
  ASSERT_TRUE(vcan->remove());
  testing::eventually([&] {
    exercise();
    return bus.state() == BusState::kGone;
  });
  ASSERT_TRUE(vcan->add_again());
  testing::eventually([&] {
    exercise();
    return bus.state() == BusState::kUp;
  });
  EXPECT_EQ(bus.counters().reconnects, 2u);
  EXPECT_EQ(allocations, 0u);
}

}  // namespace
}  // namespace hil::can
