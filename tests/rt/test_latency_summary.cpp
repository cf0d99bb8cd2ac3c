#include <gtest/gtest.h>

#include "hil/rt/latency_summary.hpp"

namespace hil::rt {
namespace {

TEST(LatencySummary, PercentilesOfAKnownHistogram) {
  LoopStats stats;
  // 90 samples at 2 us, 9 at 10 us, 1 at 50 us: p50 = 2, p99 = 10, p99.9 = 50.
  stats.latency_histogram_us[2] = 90;
  stats.latency_histogram_us[10] = 9;
  stats.latency_histogram_us[50] = 1;
  stats.ticks = 100;
  stats.latency_max_ns = 50'400;
  const LatencySummary s = summarize_latency(stats);
  EXPECT_EQ(s.p50_us, 2U);
  EXPECT_EQ(s.p99_us, 10U);
  EXPECT_EQ(s.p999_us, 50U);
  EXPECT_DOUBLE_EQ(s.max_us, 50.4);
}

TEST(LatencySummary, EmptyHistogramGivesZero) {
  LoopStats stats;
  EXPECT_EQ(histogram_percentile_us(stats.latency_histogram_us, 0.99), 0U);
}

}  // namespace
}  // namespace hil::rt
