// libFuzzer target: any bytes as a DBC file. The parser must either return a
// database or throw ParseError; every database it returns must compile into
// codecs that decode and encode any payload without a sanitizer report.
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "hil/dbc/codec.hpp"
#include "hil/dbc/database.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  hil::dbc::Database db;
  try {
    db = hil::dbc::parse_string(text, "fuzz.dbc");
  } catch (const hil::dbc::ParseError&) {
    return 0;
  }
  std::vector<std::uint8_t> payload(64);
  for (std::size_t i = 0; i < payload.size(); ++i) {
    payload[i] = size > 0 ? data[i % size] : 0;
  }
  for (const hil::dbc::Message& m : db.messages) {
    const hil::dbc::MessageCodec codec(m);
    std::vector<double> phys(codec.signal_count());
    std::vector<std::uint8_t> valid(codec.signal_count());
    codec.decode(payload, phys, valid);
    codec.decode(std::span(payload).first(m.length / 2), phys, valid);
    std::vector<std::uint8_t> out(m.length);
    codec.encode(phys, out);
  }
  return 0;
}
