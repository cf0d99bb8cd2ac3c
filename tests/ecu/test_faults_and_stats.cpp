// Fault line parsing, the speed-hold judgement and latency percentiles.
#include <gtest/gtest.h>

#include <stdexcept>

#include "fault.hpp"
#include "latency_samples.hpp"
#include "speed_hold_monitor.hpp"

namespace hil::ecu {
namespace {

TEST(FaultLine, ParsesEveryKindAndOption) {
  const Fault silence = parse_fault("silence ms=250 at=3000");
  EXPECT_EQ(silence.kind, FaultKind::kSilence);
  EXPECT_EQ(silence.duration_ms, 250);
  EXPECT_EQ(silence.at_ms, 3000);
  EXPECT_EQ(silence.message, "ECU_TorqueCmd");
  const Fault crc = parse_fault("  wrong-crc\tmessage=ECU_BrakeCmd frames=3 ");
  EXPECT_EQ(crc.kind, FaultKind::kWrongCrc);
  EXPECT_EQ(crc.message, "ECU_BrakeCmd");
  EXPECT_EQ(crc.frames, 3u);
  EXPECT_EQ(parse_fault("stuck-counter frames=4").kind, FaultKind::kStuckCounter);
  EXPECT_EQ(parse_fault("skip-counter steps=7").steps, 7u);
  EXPECT_EQ(parse_fault("wrong-dlc dlc=5").dlc, 5);
  const Fault burst = parse_fault("unknown-ids count=20 id=0x600");
  EXPECT_EQ(burst.kind, FaultKind::kUnknownIdBurst);
  EXPECT_EQ(burst.first_id, 0x600u);
  EXPECT_EQ(burst.count, 20u);
}

TEST(FaultLine, RejectsBadInputNamingIt) {
  const auto message_of = [](const char* line) {
    try {
      parse_fault(line);
    } catch (const std::invalid_argument& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message_of("explode").find("explode"), std::string::npos);
  EXPECT_NE(message_of("silence ms=abc").find("ms=abc"), std::string::npos);
  EXPECT_NE(message_of("silence colour=red").find("colour"), std::string::npos);
  EXPECT_NE(message_of("wrong-dlc dlc=9").find("dlc=9"), std::string::npos);
  EXPECT_NE(message_of("silence 100").find("key=value"), std::string::npos);
  EXPECT_NE(message_of("unknown-ids id=0x7F0 count=100").find("11-bit"), std::string::npos);
  EXPECT_NE(message_of("skip-counter steps=0").find("steps=0"), std::string::npos);
  EXPECT_NE(message_of("").find("empty"), std::string::npos);
}

TEST(SpeedHoldMonitor, ReachedHeldAndBroken) {
  SpeedHoldMonitor hold(20.0, 0.02, 1.0);
  hold.sample(0.0, 0.0);
  hold.sample(5.0, 19.7);  // inside the 0.4 m/s band: reached at 5 s
  hold.sample(5.5, 20.5);  // overshoot during settling: not judged
  hold.sample(6.0, 20.3);
  hold.sample(9.0, 19.8);
  EXPECT_DOUBLE_EQ(hold.reached_s(), 5.0);
  EXPECT_DOUBLE_EQ(hold.hold_seconds(), 3.0);
  EXPECT_NEAR(hold.hold_max_error_mps(), 0.3, 1e-12);
  EXPECT_NEAR(hold.hold_mean_speed_mps(), 20.05, 1e-12);
  EXPECT_TRUE(hold.held(2.0));
  EXPECT_FALSE(hold.held(4.0));  // judged window too short
  hold.sample(10.0, 20.5);       // leaves the band
  EXPECT_FALSE(hold.held(2.0));
}

TEST(SpeedHoldMonitor, NeverReached) {
  SpeedHoldMonitor hold(20.0, 0.02, 1.0);
  for (int i = 0; i < 100; ++i) hold.sample(i * 0.1, 15.0);
  EXPECT_FALSE(hold.reached());
  EXPECT_FALSE(hold.held(0.0));
}

TEST(LatencySamples, NearestRankPercentiles) {
  latency::LatencySamples samples(1000);
  for (int i = 1000; i >= 1; --i) samples.add(i * 1000);  // 1..1000 us, reversed
  samples.add_lost();
  EXPECT_EQ(samples.count(), 1000u);
  EXPECT_EQ(samples.lost(), 1u);
  EXPECT_EQ(samples.percentile_ns(0.5), 500'000);
  EXPECT_EQ(samples.percentile_ns(0.99), 990'000);
  EXPECT_EQ(samples.percentile_ns(0.999), 999'000);
  EXPECT_EQ(samples.percentile_ns(1.0), 1'000'000);
  EXPECT_EQ(samples.max_ns(), 1'000'000);
  EXPECT_EQ(samples.min_ns(), 1'000);
  EXPECT_THROW(samples.percentile_ns(0.0), std::invalid_argument);
}

TEST(LatencySamples, FewSamplesAndHistogram) {
  latency::LatencySamples samples(3);
  EXPECT_EQ(samples.percentile_ns(0.99), 0);
  samples.add(100);
  samples.add(300);
  samples.add(5000);
  EXPECT_EQ(samples.percentile_ns(0.5), 300);    // rank ceil(1.5) = 2
  EXPECT_EQ(samples.percentile_ns(0.99), 5000);  // rank 3
  const std::string text = samples.histogram(1000, 3, 10);
  EXPECT_NE(text.find("0 us        2"), std::string::npos) << text;
  EXPECT_NE(text.find(">="), std::string::npos) << text;  // 5000 ns lands in the overflow bin
}

}  // namespace
}  // namespace hil::ecu
