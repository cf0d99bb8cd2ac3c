// hil-dbc dump: messages, signals and a byte/bit map of each frame.
#include <cstdio>
#include <string>

#include "commands.hpp"
#include "hil/dbc/codec.hpp"

namespace hil::dbc_tool {
namespace {

std::string hex_id(const dbc::Message& m) {
  char buf[16];
  std::snprintf(buf, sizeof buf, m.extended ? "%08X" : "%03X", m.id);
  return buf;
}

const char* type_name(const dbc::Signal& s) {
  switch (s.value_type) {
    case dbc::ValueType::kUnsigned:
      return "unsigned";
    case dbc::ValueType::kSigned:
      return "signed";
    case dbc::ValueType::kFloat32:
      return "float";
    case dbc::ValueType::kFloat64:
      return "double";
  }
  return "?";
}

std::string mux_text(const dbc::Signal& s) {
  std::string text;
  if (s.mux.is_multiplexor) text = "multiplexor";
  if (s.mux.is_multiplexed) {
    if (!text.empty()) text += ", ";
    text.append("when ").append(s.mux.multiplexor).append(" in ");
    for (std::size_t i = 0; i < s.mux.ranges.size(); ++i) {
      const auto& r = s.mux.ranges[i];
      if (i > 0) text += ",";
      text += std::to_string(r.low);
      if (r.high != r.low) text.append("-").append(std::to_string(r.high));
    }
  }
  return text;
}

char letter(std::size_t i) {
  static constexpr char kLetters[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ";
  return i < sizeof kLetters - 1 ? kLetters[i] : '*';
}

// One row per byte, bits 7..0 left to right as in the DBC editors; a bit used
// by several (multiplexed) signals shows '#'.
void print_layout(const dbc::Message& m, std::ostream& out) {
  if (m.length == 0) return;
  std::vector<char> owner(m.length * 8u, '.');
  const dbc::MessageCodec codec(m);
  std::vector<std::uint8_t> probe(m.length);
  for (std::size_t i = 0; i < m.signals.size(); ++i) {
    std::fill(probe.begin(), probe.end(), std::uint8_t{0});
    codec.encode_raw(~std::uint64_t{0}, i, probe);
    for (std::size_t bit = 0; bit < owner.size(); ++bit) {
      if ((probe[bit / 8] >> (bit % 8) & 1u) == 0) continue;
      owner[bit] = owner[bit] == '.' ? letter(i) : '#';
    }
  }
  out << "  layout  bit 7 6 5 4 3 2 1 0\n";
  for (std::size_t byte = 0; byte < m.length; ++byte) {
    char head[32];
    std::snprintf(head, sizeof head, "    byte %2zu    ", byte);
    out << head;
    for (int bit = 7; bit >= 0; --bit) {
      out << owner[byte * 8 + static_cast<std::size_t>(bit)] << (bit > 0 ? " " : "\n");
    }
  }
}

}  // namespace

int dump(const dbc::Database& db, std::ostream& out) {
  if (!db.version.empty()) out << "version  " << db.version << "\n";
  out << "nodes   ";
  for (const auto& n : db.nodes) out << " " << n;
  out << "\n" << db.messages.size() << " messages\n";
  for (const dbc::Message& m : db.messages) {
    out << "\n" << hex_id(m) << " " << m.name << "  " << m.length << " bytes";
    if (m.extended) out << "  extended";
    if (m.fd) out << "  CAN FD";
    if (!m.transmitter.empty()) out << "  from " << m.transmitter;
    if (m.cycle_time_ms) out << "  every " << *m.cycle_time_ms << " ms";
    out << "\n";
    if (!m.comment.empty()) out << "  \"" << m.comment << "\"\n";
    for (std::size_t i = 0; i < m.signals.size(); ++i) {
      const dbc::Signal& s = m.signals[i];
      char line[256];
      std::snprintf(line, sizeof line, "  %c %-24s %3u|%-2u %-8s %-8s x%s %+g [%s, %s] %s",
                    letter(i), s.name.c_str(), s.start_bit, s.length,
                    s.byte_order == dbc::ByteOrder::kIntel ? "Intel" : "Motorola", type_name(s),
                    format_number(s.factor).c_str(), s.offset, format_number(s.minimum).c_str(),
                    format_number(s.maximum).c_str(), s.unit.c_str());
      out << line;
      if (const std::string mux = mux_text(s); !mux.empty()) out << "  (" << mux << ")";
      if (!s.values.empty()) {
        out << "  {";
        for (std::size_t v = 0; v < s.values.size(); ++v) {
          out << (v > 0 ? ", " : "") << s.values[v].raw << " " << s.values[v].text;
        }
        out << "}";
      }
      out << "\n";
    }
    print_layout(m, out);
  }
  if (!db.warnings.empty()) out << "\n";
  return print_warnings(db, out);
}

int print_warnings(const dbc::Database& db, std::ostream& out) {
  for (const auto& w : db.warnings) out << "warning: " << w << "\n";
  return kExitOk;
}

}  // namespace hil::dbc_tool
