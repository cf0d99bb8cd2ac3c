#include "hil/monitor/latency_percentile.hpp"

#include <algorithm>
#include <cmath>

namespace hil::monitor {

std::int64_t latency_percentile_ns(std::span<const std::uint32_t> histogram_us, double q,
                                   std::int64_t max_ns) {
  std::uint64_t total = 0;
  for (const std::uint32_t count : histogram_us) total += count;
  if (total == 0) return 0;
  // Rank of the sample that is the quantile, 1-based ("nearest rank").
  const double rank_real = std::ceil(std::clamp(q, 0.0, 1.0) * static_cast<double>(total));
  const std::uint64_t rank = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(rank_real));
  std::uint64_t cumulative = 0;
  for (std::size_t bin = 0; bin < histogram_us.size(); ++bin) {
    cumulative += histogram_us[bin];
    if (cumulative < rank) continue;
    if (bin + 1 == histogram_us.size()) return max_ns;  // overflow bin
    const auto upper_edge_ns = static_cast<std::int64_t>(bin + 1) * 1000;
    return std::min(upper_edge_ns, max_ns);
  }
  return max_ns;  // not reached: cumulative ends at total >= rank
}

}  // namespace hil::monitor
