// The publisher's rate arithmetic and its behaviour without LCM (an URL that
// cannot be created): it keeps counting, never throws, never blocks.
#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>

#include "hil/monitor/lcm_publisher.hpp"
#include "test_snapshots.hpp"

using hil::monitor::LcmPublisher;
using hil::monitor::PublisherConfig;

namespace {

// lcm_create() refuses a provider it does not know, without touching the network.
constexpr const char* kUncreatableUrl = "nosuchprovider://nowhere";

PublisherConfig config(double period_s, double state_rate_hz) {
  PublisherConfig c;
  c.url = kUncreatableUrl;
  c.loop_period_s = period_s;
  c.state_rate_hz = state_rate_hz;
  return c;
}

}  // namespace

TEST(PublisherConfig, StateDecimationNeverExceedsTheRequestedRate) {
  EXPECT_EQ(LcmPublisher(config(1e-3, 1000), nullptr).state_decimation(), 1u);
  EXPECT_EQ(LcmPublisher(config(100e-6, 1000), nullptr).state_decimation(), 10u);
  EXPECT_EQ(LcmPublisher(config(1e-3, 300), nullptr).state_decimation(), 4u);  // 250 Hz
  EXPECT_EQ(LcmPublisher(config(1e-3, 500), nullptr).state_decimation(), 2u);
  EXPECT_EQ(LcmPublisher(config(2e-3, 1000), nullptr).state_decimation(), 1u);  // every tick
}

TEST(PublisherConfig, OutOfRangeConfigurationIsRejected) {
  EXPECT_THROW(LcmPublisher(config(1e-3, 2000), nullptr), std::invalid_argument);
  EXPECT_THROW(LcmPublisher(config(1e-3, -1), nullptr), std::invalid_argument);
  EXPECT_THROW(LcmPublisher(config(0.0, 1000), nullptr), std::invalid_argument);
  EXPECT_THROW(LcmPublisher(config(1e-3, std::nan("")), nullptr), std::invalid_argument);
}

TEST(PublisherWithoutLcm, KeepsCountingAndNeverBlocks) {
  PublisherConfig c = config(1e-3, 1000);
  int commands = 0;
  LcmPublisher publisher(c, [&commands](const hil::rt::Command&) {
    ++commands;
    return true;
  });
  EXPECT_FALSE(publisher.lcm_available());
  for (const std::uint64_t tick : {0u, 1u, 2u, 5u, 5u}) {  // 3 and 4 never seen, 5 twice
    publisher.publish(hil::test::make_snapshot(tick));
  }
  const auto& counters = publisher.counters();
  EXPECT_FALSE(counters.lcm_available);
  EXPECT_EQ(counters.states_not_seen, 2u);
  EXPECT_EQ(counters.states_published, 0u);
  EXPECT_EQ(counters.not_published, 4u + 1u);  // four states, the first stats
  EXPECT_EQ(counters.publish_errors, 0u);

  publisher.publish_frame(hil::rt::FrameRecord{}, 5);
  EXPECT_EQ(counters.not_published, 5u) << "HIL_CAN is off by default";

  EXPECT_EQ(publisher.handle_commands(0), 0);
  EXPECT_EQ(commands, 0);
}

TEST(PublisherWithoutLcm, DecimatedStatesCountOnlyDueStatesAsNotSeen) {
  LcmPublisher publisher(config(100e-6, 1000), nullptr);  // every 10th tick
  for (const std::uint64_t tick : {0u, 10u, 20u, 50u, 55u, 60u}) {
    publisher.publish(hil::test::make_snapshot(tick, 100'000));
  }
  // Due: 0, 10, 20, 30, 40, 50, 60. Published (attempted): 0, 10, 20, 50, 60.
  EXPECT_EQ(publisher.counters().states_not_seen, 2u);
  EXPECT_EQ(publisher.counters().not_published, 5u + 1u);
}
