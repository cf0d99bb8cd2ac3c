#pragma once
// Round-trip latency samples of one path (hil-sim, or the baseline echo): exact
// nearest-rank percentiles over all samples, lost round trips, and a histogram
// for printing. Storage is reserved up front for the expected number of samples.
#include <cstdint>
#include <string>
#include <vector>

namespace hil::latency {

class LatencySamples {
 public:
  explicit LatencySamples(std::size_t expected_samples);
  void add(std::int64_t latency_ns);
  void add_lost() noexcept { ++lost_; }

  std::size_t count() const noexcept { return samples_.size(); }
  std::uint64_t lost() const noexcept { return lost_; }
  // Nearest-rank percentile, q in (0, 1]: the smallest sample with at least q of
  // all samples at or below it. 0 without samples.
  std::int64_t percentile_ns(double q) const;
  std::int64_t max_ns() const noexcept { return max_ns_; }
  std::int64_t min_ns() const noexcept { return min_ns_; }
  // Text histogram: bins of bin_ns from 0; the last bin holds everything beyond.
  std::string histogram(std::int64_t bin_ns, std::size_t bins, std::size_t width) const;

 private:
  std::vector<std::int64_t> samples_;
  std::uint64_t lost_ = 0;
  std::int64_t max_ns_ = 0;
  std::int64_t min_ns_ = 0;
};

}  // namespace hil::latency
