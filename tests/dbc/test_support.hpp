#pragma once
// Shared helpers of the DBC tests: the test databases, decoding into vectors.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "hil/dbc/codec.hpp"
#include "hil/dbc/database.hpp"

namespace hil::dbc::test {

inline const Database& codec_cases() {
  static const Database db = parse_file(std::string(HIL_DBC_TEST_DATA) + "/codec_cases.dbc");
  return db;
}

inline const Database& default_interface() {
  static const Database db = parse_file(HIL_DEFAULT_DBC);
  return db;
}

inline const Message& message(const Database& db, std::string_view name) {
  const Message* m = db.find(name);
  if (m == nullptr) throw std::runtime_error("no message " + std::string(name));
  return *m;
}

struct Decoded {
  std::vector<double> phys;
  std::vector<std::uint8_t> valid;
  DecodeResult result;

  double at(const MessageCodec& codec, std::string_view signal) const {
    return phys.at(*codec.signal_index(signal));
  }
  bool is_valid(const MessageCodec& codec, std::string_view signal) const {
    return valid.at(*codec.signal_index(signal)) != 0;
  }
};

inline Decoded decode(const MessageCodec& codec, const std::vector<std::uint8_t>& data) {
  Decoded d;
  d.phys.assign(codec.signal_count(), -12345.0);
  d.valid.assign(codec.signal_count(), 0xEE);
  d.result = codec.decode(data, d.phys, d.valid);
  return d;
}

}  // namespace hil::dbc::test
