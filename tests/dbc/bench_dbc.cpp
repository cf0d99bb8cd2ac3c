// Codec and parser speed. Goals: decode of an 8-byte frame with 8 mixed
// Intel/Motorola signals <= 25 ns, encode <= 50 ns, parse 1 MB <= 100 ms.
// BM_DecodeBitByBit is the baseline of the same frame decoded one bit at a time
// (how common open DBC libraries do it), measured in the same run for a ratio.
// The shapes of real files that are hard for a codec: a multiplexed message of
// 60 signals (one switch, ten variants) and 34 one-bit flags, over 1000 random
// payloads.
#include <benchmark/benchmark.h>

#include <array>
#include <cstring>
#include <random>
#include <string>
#include <vector>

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

// Switch "Page" in byte 0 selects one of ten variants of 5 or 6 signals in bytes 1..7.
std::string shapes_dbc() {
  std::string text = "BO_ 258 Mux60: 8 A\n SG_ Page M : 0|8@1+ (1,0) [0|255] \"\" B\n";
  int n = 0;
  for (int variant = 0; variant < 10; ++variant) {
    const std::vector<int> widths =
        variant < 9 ? std::vector<int>{8, 8, 16, 8, 8, 8} : std::vector<int>{16, 16, 8, 8, 8};
    int bit = 8;
    for (const int w : widths) {
      text += " SG_ P" + std::to_string(variant) + "_" + std::to_string(n) + " m" +
              std::to_string(variant) + " : " + std::to_string(bit) + "|" + std::to_string(w) +
              "@1" + (n % 3 == 0 ? "-" : "+") + " (0.1,-5) [0|0] \"\" B\n";
      bit += w;
      ++n;
    }
  }
  text += "BO_ 259 Flags34: 8 A\n";
  for (int i = 0; i < 34; ++i) {
    text += " SG_ F" + std::to_string(i) + " : " + std::to_string(i) + "|1@1+ (1,0) [0|1] \"\" B\n";
  }
  return text;
}

const hil::dbc::Database& shapes() {
  static const hil::dbc::Database db = hil::dbc::parse_string(shapes_dbc(), "shapes.dbc");
  return db;
}

constexpr std::size_t kPayloads = 1000;

// Random payloads; with a switch, byte 0 in 0..11 so that most frames select a variant.
std::vector<std::array<std::uint8_t, 8>> random_payloads(bool switch_in_byte0) {
  std::mt19937_64 rng(1);
  std::vector<std::array<std::uint8_t, 8>> out(kPayloads);
  for (auto& p : out) {
    const std::uint64_t w = rng();
    std::memcpy(p.data(), &w, sizeof w);
    if (switch_in_byte0) p[0] = static_cast<std::uint8_t>(rng() % 12);
  }
  return out;
}

// Per item: one message of the 1000 payloads.
void decode_payloads(benchmark::State& state, const hil::dbc::Message& m, bool mux) {
  const hil::dbc::MessageCodec codec(m);
  const auto payloads = random_payloads(mux);
  std::vector<double> phys(codec.signal_count());
  std::vector<std::uint8_t> valid(codec.signal_count());
  for (auto _ : state) {
    for (const auto& p : payloads) {
      codec.decode(p, phys, valid);
      benchmark::DoNotOptimize(phys.data());
      benchmark::ClobberMemory();
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(kPayloads));
}

void encode_payloads(benchmark::State& state, const hil::dbc::Message& m, bool mux) {
  const hil::dbc::MessageCodec codec(m);
  const std::size_t n = codec.signal_count();
  std::vector<double> phys(n * kPayloads);
  std::vector<std::uint8_t> valid(n);
  const auto payloads = random_payloads(mux);
  for (std::size_t k = 0; k < kPayloads; ++k) {
    codec.decode(payloads[k], std::span(phys).subspan(k * n, n), valid);
  }
  std::array<std::uint8_t, 8> data{};
  for (auto _ : state) {
    for (std::size_t k = 0; k < kPayloads; ++k) {
      codec.encode(std::span<const double>(phys).subspan(k * n, n), data);
      benchmark::DoNotOptimize(data.data());
      benchmark::ClobberMemory();
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(kPayloads));
}

void BM_DecodeMux60(benchmark::State& state) {
  decode_payloads(state, shapes().messages[0], true);
}
BENCHMARK(BM_DecodeMux60);
void BM_EncodeMux60(benchmark::State& state) {
  encode_payloads(state, shapes().messages[0], true);
}
BENCHMARK(BM_EncodeMux60);
void BM_DecodeFlags34(benchmark::State& state) {
  decode_payloads(state, shapes().messages[1], false);
}
BENCHMARK(BM_DecodeFlags34);
void BM_EncodeFlags34(benchmark::State& state) {
  encode_payloads(state, shapes().messages[1], false);
}
BENCHMARK(BM_EncodeFlags34);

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
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(text.size()));
}
BENCHMARK(BM_Parse1MB)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
