// Random physical values inside each signal's range -> encode -> decode gives
// the value back within one LSB (|factor|), for every signal of the test DBCs.
#include <cmath>
#include <random>

#include "test_support.hpp"

namespace hil::dbc::test {
namespace {

// The physical interval both inside [min, max] (if given) and representable by the raw bits.
std::pair<double, double> phys_interval(const Signal& s) {
  double lo = 0.0;
  double hi = 0.0;
  if (s.value_type == ValueType::kFloat32) {
    lo = -1e6;
    hi = 1e6;
  } else if (s.value_type == ValueType::kFloat64) {
    lo = -1e12;
    hi = 1e12;
  } else {
    const int bits = static_cast<int>(s.length);
    const double raw_lo = s.value_type == ValueType::kSigned ? -std::ldexp(1.0, bits - 1) : 0.0;
    const double raw_hi = s.value_type == ValueType::kSigned ? std::ldexp(1.0, bits - 1) - 1
                                                             : std::ldexp(1.0, bits) - 1;
    lo = std::min(raw_lo * s.factor + s.offset, raw_hi * s.factor + s.offset);
    hi = std::max(raw_lo * s.factor + s.offset, raw_hi * s.factor + s.offset);
  }
  if (!(s.minimum == 0.0 && s.maximum == 0.0)) {
    lo = std::max(lo, s.minimum);
    hi = std::min(hi, s.maximum);
  }
  return {lo, hi};
}

double tolerance(const Signal& s, double value) {
  if (s.value_type == ValueType::kFloat32) return std::fabs(value) * 1e-7 + 1e-30;
  if (s.value_type == ValueType::kFloat64) return std::fabs(value) * 1e-15;
  // One LSB, plus the spacing of doubles for 64-bit raw values beyond 2^53.
  return std::fabs(s.factor) + std::fabs(value) * 1e-15;
}

void round_trip_all(const Database& db, std::mt19937_64& rng) {
  for (const Message& m : db.messages) {
    const MessageCodec codec(m);
    std::vector<double> phys(codec.signal_count());
    std::vector<double> out(codec.signal_count());
    std::vector<std::uint8_t> valid(codec.signal_count());
    std::vector<std::uint8_t> data(m.length);
    std::vector<std::size_t> seen(codec.signal_count(), 0);
    for (int round = 0; round < 400; ++round) {
      for (std::size_t i = 0; i < phys.size(); ++i) {
        const Signal& s = m.signals[i];
        const auto [lo, hi] = phys_interval(s);
        double v = std::uniform_real_distribution<double>(lo, hi)(rng);
        // Multiplexor values: small integers so that every variant gets selected.
        if (s.mux.is_multiplexor) v = std::floor(std::uniform_real_distribution<double>(0, 7)(rng));
        phys[i] = v;
      }
      const EncodeResult e = codec.encode(phys, data);
      ASSERT_EQ(e.saturated, 0u) << m.name;
      ASSERT_EQ(e.non_finite, 0u);
      const DecodeResult d = codec.decode(data, out, valid);
      EXPECT_EQ(d.missing, 0u);
      for (std::size_t i = 0; i < phys.size(); ++i) {
        if (valid[i] == 0) continue;
        ++seen[i];
        EXPECT_NEAR(out[i], phys[i], tolerance(m.signals[i], phys[i]))
            << m.name << "." << m.signals[i].name;
      }
    }
    for (std::size_t i = 0; i < seen.size(); ++i) {
      EXPECT_GT(seen[i], 0u) << m.name << "." << m.signals[i].name << " never selected";
    }
  }
}

TEST(CodecRoundTrip, EverySignalOfTheTestDatabases) {
  std::mt19937_64 rng(20261212);
  round_trip_all(default_interface(), rng);
  round_trip_all(codec_cases(), rng);
  round_trip_all(parse_file(std::string(HIL_DBC_TEST_DATA) + "/sloppy.dbc"), rng);
}

}  // namespace
}  // namespace hil::dbc::test
