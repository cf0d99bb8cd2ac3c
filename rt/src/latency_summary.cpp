#include "hil/rt/latency_summary.hpp"

#include <cmath>

namespace hil::rt {

std::uint32_t histogram_percentile_us(const std::array<std::uint32_t, kLatencyBins>& histogram,
                                      double q) {
  std::uint64_t total = 0;
  for (const std::uint32_t count : histogram) total += count;
  if (total == 0) return 0;
  const auto needed = static_cast<std::uint64_t>(std::ceil(q * static_cast<double>(total)));
  std::uint64_t seen = 0;
  for (std::size_t bin = 0; bin < histogram.size(); ++bin) {
    seen += histogram[bin];
    if (seen >= needed && seen > 0) return static_cast<std::uint32_t>(bin);
  }
  return static_cast<std::uint32_t>(histogram.size() - 1);
}

LatencySummary summarize_latency(const LoopStats& stats) {
  LatencySummary summary;
  summary.samples = stats.ticks;
  summary.p50_us = histogram_percentile_us(stats.latency_histogram_us, 0.50);
  summary.p99_us = histogram_percentile_us(stats.latency_histogram_us, 0.99);
  summary.p999_us = histogram_percentile_us(stats.latency_histogram_us, 0.999);
  summary.max_us = static_cast<double>(stats.latency_max_ns) / 1000.0;
  return summary;
}

}  // namespace hil::rt
