// libFuzzer target: a frame for a message of the test databases. Byte 0 picks
// the message, byte 1 the received length, the rest is payload. Decode and
// re-encoding must stay within bounds, and every signal decoded from a full-length
// frame must re-encode to the same raw bits unless it saturates. (E2E checks are
// fuzzed in the engine, with the profiles hil.yaml configures: fuzz_engine_rx.)
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "hil/dbc/codec.hpp"

namespace {

struct Target {
  std::vector<hil::dbc::Database> databases;
  std::vector<hil::dbc::MessageCodec> codecs;
};

Target& target() {
  static Target t = [] {
    Target out;
    out.databases.reserve(2);
    out.databases.push_back(hil::dbc::parse_file(HIL_DEFAULT_DBC));
    out.databases.push_back(
        hil::dbc::parse_file(std::string(HIL_DBC_TEST_DATA) + "/codec_cases.dbc"));
    for (const auto& db : out.databases) {
      for (const auto& m : db.messages) out.codecs.emplace_back(m);
    }
    return out;
  }();
  return t;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  Target& t = target();
  const auto& codec = t.codecs[data[0] % t.codecs.size()];
  const std::size_t length = std::min<std::size_t>(data[1] % 65, size - 2);
  const std::vector<std::uint8_t> frame(data + 2, data + 2 + length);
  std::vector<double> phys(codec.signal_count());
  std::vector<std::uint8_t> valid(codec.signal_count());
  const auto result = codec.decode(frame, phys, valid);
  if (result.decoded + result.missing > codec.signal_count()) std::abort();

  const auto& m = codec.message();
  if (frame.size() != m.length) return 0;
  std::vector<std::uint8_t> again(m.length);
  codec.encode(phys, again);
  for (std::size_t i = 0; i < codec.signal_count(); ++i) {
    const auto& s = m.signals[i];
    if (valid[i] == 0 || s.value_type == hil::dbc::ValueType::kFloat32 ||
        s.value_type == hil::dbc::ValueType::kFloat64 || s.length > 52) {
      continue;  // IEEE NaN payloads and raw values beyond 2^52 need not survive a double
    }
    const bool in_range =
        (s.minimum == 0.0 && s.maximum == 0.0) || (phys[i] >= s.minimum && phys[i] <= s.maximum);
    if (in_range && codec.decode_raw(again, i) != codec.decode_raw(frame, i)) std::abort();
  }
  return 0;
}
