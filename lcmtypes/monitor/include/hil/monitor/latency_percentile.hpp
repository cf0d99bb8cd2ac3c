#pragma once
// Percentiles of a cyclictest-style wake-up latency histogram (1 us bins, the
// last bin is overflow).
#include <cstdint>
#include <span>

namespace hil::monitor {

// The q-quantile (0 < q <= 1) as the upper edge of the bin that holds it, clamped
// to max_ns: a bin only says "below its upper edge", and no sample exceeded the
// maximum. A quantile in the overflow bin is max_ns. An empty histogram gives 0.
std::int64_t latency_percentile_ns(std::span<const std::uint32_t> histogram_us, double q,
                                   std::int64_t max_ns);

}  // namespace hil::monitor
