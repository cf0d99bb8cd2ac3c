// hil-dbc decode: candump log lines in, one line per frame out.
#include <bit>
#include <cstdio>
#include <string>
#include <unordered_map>

#include "candump_line.hpp"
#include "commands.hpp"
#include "hil/dbc/codec.hpp"

namespace hil::dbc_tool {
namespace {

std::uint64_t key(std::uint32_t id, bool extended) { return (std::uint64_t{extended} << 32) | id; }

std::string id_text(const can::Frame& f) {
  char buf[16];
  std::snprintf(buf, sizeof buf, f.extended ? "%08X" : "%03X", f.id);
  return buf;
}

// Raw value as canmatrix and cantools report it: signed signals sign-extended,
// IEEE signals as their floating-point value.
std::string raw_text(const dbc::Signal& s, std::uint64_t raw) {
  char buf[40];
  switch (s.value_type) {
    case dbc::ValueType::kUnsigned:
      return std::to_string(raw);
    case dbc::ValueType::kSigned:
      return std::to_string(dbc::sign_extend(raw, s.length));
    case dbc::ValueType::kFloat32:
      std::snprintf(buf, sizeof buf, "%.9g",
                    static_cast<double>(std::bit_cast<float>(static_cast<std::uint32_t>(raw))));
      return buf;
    case dbc::ValueType::kFloat64:
      std::snprintf(buf, sizeof buf, "%.17g", std::bit_cast<double>(raw));
      return buf;
  }
  return "?";
}

}  // namespace

std::string format_number(double value) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", value);
  return buf;
}

int decode(const dbc::Database& db, std::istream& in, std::ostream& out, std::ostream& err,
           const DecodeOptions& options) {
  std::unordered_map<std::uint64_t, dbc::MessageCodec> codecs;
  for (const dbc::Message& m : db.messages) codecs.emplace(key(m.id, m.extended), m);
  std::vector<double> phys;
  std::vector<std::uint8_t> valid;
  std::string line;
  std::string error;
  std::size_t line_number = 0;
  std::size_t bad_lines = 0;
  while (std::getline(in, line)) {
    ++line_number;
    const auto parsed = parse_candump_line(line, error);
    if (!parsed) {
      if (!error.empty()) {
        err << "hil-dbc: line " << line_number << ": " << error << "\n";
        ++bad_lines;
      }
      continue;
    }
    const can::Frame& f = parsed->frame;
    std::string head;
    if (!options.raw) {
      if (!parsed->timestamp.empty()) head += "(" + parsed->timestamp + ") ";
      if (!parsed->interface.empty()) head += parsed->interface + " ";
    }
    head += id_text(f);
    const auto it = codecs.find(key(f.id, f.extended));
    if (it == codecs.end()) {
      out << head << (options.raw ? " ?" : " unknown id") << "\n";
      continue;
    }
    const dbc::MessageCodec& codec = it->second;
    const dbc::Message& m = codec.message();
    if (f.rtr) {
      out << head << " " << m.name << " remote request\n";
      continue;
    }
    phys.resize(codec.signal_count());
    valid.resize(codec.signal_count());
    const std::span<const std::uint8_t> data(f.data.data(), f.len);
    const dbc::DecodeResult r = codec.decode(data, phys, valid);
    out << head << " " << m.name;
    for (std::size_t i = 0; i < phys.size(); ++i) {
      if (valid[i] == 0) continue;
      const dbc::Signal& s = m.signals[i];
      const std::uint64_t raw = codec.decode_raw(data, i);
      if (options.raw) {
        out << " " << s.name << "=" << raw_text(s, raw);
        continue;
      }
      // Exact for any width: a double carries 53 bits, such a signal up to 64.
      const bool integer = (s.value_type == dbc::ValueType::kUnsigned ||
                            s.value_type == dbc::ValueType::kSigned) &&
                           s.factor == 1.0 && s.offset == 0.0;
      out << " " << s.name << "=" << (integer ? raw_text(s, raw) : format_number(phys[i]));
      if (!s.unit.empty()) out << " " << s.unit;
      const auto signed_raw = s.value_type == dbc::ValueType::kSigned
                                  ? dbc::sign_extend(raw, s.length)
                                  : static_cast<std::int64_t>(raw);
      if (const auto text = s.value_text(signed_raw); !text.empty()) out << " (" << text << ")";
    }
    if (!options.raw && f.len != m.length) {
      out << "  [" << static_cast<int>(f.len) << " of " << m.length << " bytes";
      if (r.missing > 0) out << ", " << r.missing << " signal(s) missing";
      out << "]";
    }
    out << "\n";
  }
  if (bad_lines > 0) {
    err << "hil-dbc: " << bad_lines << " of " << line_number << " lines were not CAN frames\n";
    return kExitBadLines;
  }
  return kExitOk;
}

}  // namespace hil::dbc_tool
