// Percentiles of a 1 us-bin latency histogram, against ranks counted by hand.
#include <gtest/gtest.h>

#include <vector>

#include "hil/monitor/latency_percentile.hpp"

using hil::monitor::latency_percentile_ns;

TEST(LatencyPercentile, EmptyHistogramIsZero) {
  const std::vector<std::uint32_t> histogram(1000, 0);
  EXPECT_EQ(latency_percentile_ns(histogram, 0.99, 0), 0);
}

TEST(LatencyPercentile, UpperEdgeOfTheBinHoldingTheRankClampedToMax) {
  std::vector<std::uint32_t> histogram(1000, 0);
  histogram[10] = 90;  // 10..11 us
  histogram[20] = 9;   // 20..21 us
  histogram[40] = 1;   // 40..41 us, the maximum was 40.7 us
  const std::int64_t max_ns = 40'700;
  EXPECT_EQ(latency_percentile_ns(histogram, 0.50, max_ns), 11'000);   // rank 50
  EXPECT_EQ(latency_percentile_ns(histogram, 0.90, max_ns), 11'000);   // rank 90: last in bin 10
  EXPECT_EQ(latency_percentile_ns(histogram, 0.91, max_ns), 21'000);   // rank 91
  EXPECT_EQ(latency_percentile_ns(histogram, 0.99, max_ns), 21'000);   // rank 99
  EXPECT_EQ(latency_percentile_ns(histogram, 0.999, max_ns), 40'700);  // rank 100, clamped
}

TEST(LatencyPercentile, OverflowBinReportsTheMaximum) {
  std::vector<std::uint32_t> histogram(1000, 0);
  histogram[1] = 90;
  histogram[999] = 10;  // >= 999 us
  EXPECT_EQ(latency_percentile_ns(histogram, 0.5, 2'500'000), 2'000);
  EXPECT_EQ(latency_percentile_ns(histogram, 0.99, 2'500'000), 2'500'000);
}

TEST(LatencyPercentile, NearestRankAtTheBoundary) {
  std::vector<std::uint32_t> histogram(1000, 0);
  histogram[3] = 1;
  histogram[7] = 1;
  EXPECT_EQ(latency_percentile_ns(histogram, 0.50, 7'200), 4'000);  // rank ceil(1.0) = 1
  EXPECT_EQ(latency_percentile_ns(histogram, 0.51, 7'200), 7'200);  // rank 2, 8 us clamped
}
