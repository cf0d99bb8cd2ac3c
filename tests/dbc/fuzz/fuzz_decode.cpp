// libFuzzer target: a frame for a message of the test databases. Byte 0 picks
// the message, byte 1 the received length, the rest is payload. Decode, the E2E
// check and re-encoding must stay within bounds, and every signal decoded from a
// full-length frame must re-encode to the same raw bits unless it saturates.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "hil/dbc/codec.hpp"
#include "hil/dbc/e2e.hpp"

namespace {

struct Target {
  std::vector<hil::dbc::Database> databases;
  std::vector<hil::dbc::MessageCodec> codecs;
  std::vector<hil::dbc::E2eReceiver> receivers;  // hil.dbc messages with CRC + counter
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
    for (const auto& codec : out.codecs) {
      const auto& m = codec.message();
      for (const auto& s : m.signals) {
        if (s.name.ends_with("_CRC")) {
          hil::dbc::E2eConfig config;
          config.checksum_signal = s.name;
          config.algorithm = hil::dbc::ChecksumAlgorithm::kCrc8SaeJ1850;
          for (const auto& c : m.signals) {
            if (c.name.ends_with("_Counter")) config.counter_signal = c.name;
          }
          out.receivers.emplace_back(codec, config);
        }
      }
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
  for (auto& rx : t.receivers) (void)rx.check(frame);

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
