#include "latency_samples.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace hil::latency {

LatencySamples::LatencySamples(std::size_t expected_samples) { samples_.reserve(expected_samples); }

void LatencySamples::add(std::int64_t latency_ns) {
  if (samples_.empty() || latency_ns > max_ns_) max_ns_ = latency_ns;
  if (samples_.empty() || latency_ns < min_ns_) min_ns_ = latency_ns;
  samples_.push_back(latency_ns);
}

std::int64_t LatencySamples::percentile_ns(double q) const {
  if (!(q > 0.0 && q <= 1.0)) throw std::invalid_argument("percentile: q must be in (0, 1]");
  if (samples_.empty()) return 0;
  std::vector<std::int64_t> sorted(samples_);
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(sorted.size())));
  const auto nth = sorted.begin() + static_cast<std::ptrdiff_t>(std::max<std::size_t>(rank, 1) - 1);
  std::nth_element(sorted.begin(), nth, sorted.end());
  return *nth;
}

std::string LatencySamples::histogram(std::int64_t bin_ns, std::size_t bins,
                                      std::size_t width) const {
  std::vector<std::size_t> counts(bins, 0);
  for (const auto sample : samples_) {
    const auto bin = static_cast<std::size_t>(std::max<std::int64_t>(sample, 0) / bin_ns);
    ++counts[std::min(bin, bins - 1)];
  }
  const std::size_t peak =
      std::max<std::size_t>(1, *std::max_element(counts.begin(), counts.end()));
  std::string text;
  char line[64];
  for (std::size_t b = 0; b < bins; ++b) {
    if (counts[b] == 0) continue;
    const double from_us = static_cast<double>(static_cast<std::int64_t>(b) * bin_ns) * 1e-3;
    if (b + 1 < bins) {
      std::snprintf(line, sizeof line, "  %8.0f us %8zu ", from_us, counts[b]);
    } else {
      std::snprintf(line, sizeof line, " >=%8.0f us %8zu ", from_us, counts[b]);
    }
    text += line;
    text.append(std::max<std::size_t>(1, counts[b] * width / peak), '#');
    text += '\n';
  }
  return text;
}

}  // namespace hil::latency
