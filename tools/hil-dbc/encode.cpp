// hil-dbc encode: signal assignments in, one cansend-ready frame out.
#include <algorithm>
#include <array>
#include <charconv>
#include <cstdio>
#include <string>

#include "commands.hpp"
#include "hil/dbc/codec.hpp"

namespace hil::dbc_tool {
namespace {

const dbc::Message* find_message(const dbc::Database& db, const std::string& name_or_id) {
  if (const dbc::Message* m = db.find(name_or_id)) return m;
  std::string_view text = name_or_id;
  int base = 10;
  if (text.starts_with("0x") || text.starts_with("0X")) {
    text.remove_prefix(2);
    base = 16;
  }
  std::uint32_t id = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), id, base);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size()) return nullptr;
  if (const dbc::Message* m = db.find(id, false)) return m;
  return db.find(id, true);
}

std::optional<double> parse_value(const dbc::Signal& s, std::string_view text) {
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (!text.empty() && ec == std::errc() && end == text.data() + text.size()) return value;
  for (const dbc::ValueDescription& v : s.values) {
    if (v.text == text) return static_cast<double>(v.raw) * s.factor + s.offset;
  }
  return std::nullopt;
}

}  // namespace

int encode(const dbc::Database& db, const std::string& message,
           const std::vector<std::string>& assignments, int fd_flags, std::ostream& out,
           std::ostream& err) {
  const dbc::Message* m = find_message(db, message);
  if (m == nullptr) {
    err << "hil-dbc: no message '" << message << "' (by name or id) in the DBC file\n";
    return kExitUsage;
  }
  const dbc::MessageCodec codec(*m);
  // Unassigned signals take their start value (GenSigStartValue), else 0.
  std::vector<double> phys(codec.signal_count(), 0.0);
  for (std::size_t i = 0; i < phys.size(); ++i) {
    if (const auto start = m->signals[i].start_value_raw) {
      phys[i] = *start * m->signals[i].factor + m->signals[i].offset;
    }
  }
  for (const std::string& a : assignments) {
    const std::size_t eq = a.find('=');
    const std::string name = a.substr(0, eq);
    const auto index = codec.signal_index(name);
    if (eq == std::string::npos || !index) {
      err << "hil-dbc: expected SIGNAL=VALUE with a signal of " << m->name << ", found '" << a
          << "'\n";
      return kExitUsage;
    }
    const auto value = parse_value(m->signals[*index], std::string_view(a).substr(eq + 1));
    if (!value) {
      err << "hil-dbc: '" << a.substr(eq + 1) << "' is neither a number nor a value name of "
          << name << "\n";
      return kExitUsage;
    }
    phys[*index] = *value;
  }
  std::vector<std::uint8_t> data(m->length);
  const dbc::EncodeResult r = codec.encode(phys, data);
  // CAN FD carries 0..8, 12, 16, 20, 24, 32, 48 or 64 bytes: pad up to the next.
  if (m->fd && data.size() > 8) {
    constexpr std::array<std::size_t, 7> kFdLengths = {12, 16, 20, 24, 32, 48, 64};
    data.resize(*std::lower_bound(kFdLengths.begin(), kFdLengths.end(), data.size()), 0);
  }
  if (r.saturated > 0) {
    err << "hil-dbc: warning: " << r.saturated
        << " value(s) outside the signal range were saturated\n";
  }
  char id[16];
  std::snprintf(id, sizeof id, m->extended ? "%08X" : "%03X", m->id);
  out << id << "#";
  if (m->fd) out << "#" << std::hex << fd_flags << std::dec;
  for (const std::uint8_t b : data) {
    char hex[4];
    std::snprintf(hex, sizeof hex, "%02X", b);
    out << hex;
  }
  out << "\n";
  return kExitOk;
}

}  // namespace hil::dbc_tool
