#pragma once
// Snapshots whose every field has a distinct value that depends on the tick, and
// the HIL_STATE CSV columns written out by hand from docs/lcm.md (name -> which
// snapshot field), to check a round trip field by field. long double holds
// every int64 and every double exactly.
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "hil/rt/snapshot.hpp"

namespace hil::test {

rt::Snapshot make_snapshot(std::uint64_t tick, std::int64_t period_ns = 1'000'000);

using SnapshotField = std::function<long double(const rt::Snapshot&)>;
std::vector<std::pair<std::string, SnapshotField>> expected_state_columns();

}  // namespace hil::test
