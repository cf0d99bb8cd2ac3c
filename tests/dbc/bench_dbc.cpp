// Codec and parser speed. Goals (issue 4): decode of an 8-byte frame with 8
// mixed Intel/Motorola signals <= 25 ns, encode <= 50 ns, parse 1 MB <= 100 ms.
// BM_DecodeBitByBit is the baseline of the same frame decoded one bit at a time
// (how common open DBC libraries do it), measured in the same run for a ratio.
#include <benchmark/benchmark.h>

#include <array>
#include <string>

#include "hil/dbc/codec.hpp"
#include "hil/dbc/database.hpp"

namespace {

// 64 bits fully used: three Intel signals in bytes 0..3 and five Motorola ones
// in bytes 4..7, most of them crossing byte boundaries.
constexpr const char* kMixed = R"(
BO_ 256 Mixed: 8 A
 SG_ WheelFL : 0|12@1+ (0.05,0) [0|204.75] "km/h" B
 SG_ TorqueFL : 12|10@1- (0.5,0) [-256|255.5] "Nm" B
 SG_ TorqueFR : 22|10@1- (0.5,0) [-256|255.5] "Nm" B
 SG_ Yaw : 39|12@0+ (0.1,-204.8) [-204.8|204.7] "deg/s" B
 SG_ AccelX : 43|10@0- (0.01,0) [-5.12|5.11] "m/s^2" B
 SG_ Gear : 49|6@0+ (1,0) [0|63] "" B
 SG_ Mode : 59|2@0+ (1,0) [0|3] "" B
 SG_ Counter : 57|2@0+ (1,0) [0|3] "" B
)";

const hil::dbc::Database& mixed() {
  static const hil::dbc::Database db = hil::dbc::parse_string(kMixed, "mixed.dbc");
  return db;
}

constexpr std::array<std::uint8_t, 8> kFrame = {0x3A, 0x9C, 0x5E, 0x71, 0xC4, 0x2B, 0xE7, 0x96};

void BM_Decode(benchmark::State& state) {
  const hil::dbc::MessageCodec codec(mixed().messages[0]);
  std::array<double, 8> phys{};
  std::array<std::uint8_t, 8> valid{};
  for (auto _ : state) {
    benchmark::DoNotOptimize(kFrame.data());
    codec.decode(kFrame, phys, valid);
    benchmark::DoNotOptimize(phys.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_Decode);

void BM_Encode(benchmark::State& state) {
  const hil::dbc::MessageCodec codec(mixed().messages[0]);
  std::array<double, 8> phys = {101.3, -20.5, 17.0, 12.3, -1.5, 4, 2, 1};
  std::array<std::uint8_t, 8> data{};
  for (auto _ : state) {
    benchmark::DoNotOptimize(phys.data());
    codec.encode(phys, data);
    benchmark::DoNotOptimize(data.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_Encode);

// Baseline: the same eight signals extracted bit by bit from the signal table.
void BM_DecodeBitByBit(benchmark::State& state) {
  const auto& signals = mixed().messages[0].signals;
  std::array<double, 8> phys{};
  for (auto _ : state) {
    benchmark::DoNotOptimize(kFrame.data());
    for (std::size_t i = 0; i < signals.size(); ++i) {
      const auto& s = signals[i];
      std::uint64_t raw = 0;
      std::uint32_t pos = s.start_bit;
      for (std::uint32_t k = 0; k < s.length; ++k) {
        const std::uint32_t bit = s.byte_order == hil::dbc::ByteOrder::kIntel ? pos + k : pos;
        const std::uint64_t value = (kFrame[bit / 8] >> (bit % 8)) & 1u;
        if (s.byte_order == hil::dbc::ByteOrder::kIntel) {
          raw |= value << k;
        } else {
          raw |= value << (s.length - 1 - k);
          pos = pos % 8 == 0 ? pos + 15 : pos - 1;
        }
      }
      const double v = s.value_type == hil::dbc::ValueType::kSigned
                           ? static_cast<double>(hil::dbc::sign_extend(raw, s.length))
                           : static_cast<double>(raw);
      phys[i] = v * s.factor + s.offset;
    }
    benchmark::DoNotOptimize(phys.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_DecodeBitByBit);

std::string one_megabyte_dbc() {
  std::string text = "VERSION \"bench\"\n\nBU_: A B\n\n";
  for (std::uint32_t i = 0; text.size() < (1u << 20); ++i) {
    text += "BO_ " + std::to_string(0x80000000u | i) + " Message" + std::to_string(i) +
            ": 8 A\n"
            " SG_ Speed : 0|16@1+ (0.01,0) [0|655.35] \"km/h\" B\n"
            " SG_ Torque : 23|12@0- (0.5,0) [-1000|1000] \"Nm\" B\n"
            " SG_ Counter : 52|4@1+ (1,0) [0|15] \"\" B\n"
            " SG_ Crc : 56|8@1+ (1,0) [0|255] \"\" B\n\n";
    text += "CM_ BO_ " + std::to_string(0x80000000u | i) + " \"message number " +
            std::to_string(i) + "\";\n";
    text += "BA_ \"GenMsgCycleTime\" BO_ " + std::to_string(0x80000000u | i) + " 10;\n";
  }
  return "BA_DEF_ BO_ \"GenMsgCycleTime\" INT 0 65535;\n" + text;
}

void BM_Parse1MB(benchmark::State& state) {
  const std::string text = one_megabyte_dbc();
  std::size_t messages = 0;
  for (auto _ : state) {
    const auto db = hil::dbc::parse_string(text, "bench.dbc");
    messages = db.messages.size();
    benchmark::DoNotOptimize(messages);
  }
  state.counters["messages"] = static_cast<double>(messages);
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}
BENCHMARK(BM_Parse1MB)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
