#pragma once
// Percentiles of a 1 us latency histogram, the way cyclictest's histogram reads.
#include <array>
#include <cstdint>

#include "hil/rt/snapshot.hpp"

namespace hil::rt {

// Smallest bin (in us) at or below which a fraction q of the samples lie; 0 when empty.
// A result of kLatencyBins - 1 means "in the overflow bin or beyond".
std::uint32_t histogram_percentile_us(const std::array<std::uint32_t, kLatencyBins>& histogram,
                                      double q);

struct LatencySummary {
  std::uint64_t samples = 0;
  std::uint32_t p50_us = 0;
  std::uint32_t p99_us = 0;
  std::uint32_t p999_us = 0;
  double max_us = 0.0;
};

LatencySummary summarize_latency(const LoopStats& stats);

}  // namespace hil::rt
