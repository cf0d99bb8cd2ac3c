// hil-dbc encode: signal assignments in, one cansend-ready frame out.
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <utility>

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

// Integer text for an integer signal with factor 1 and offset 0: its raw value
// exactly (a double carries 53 bits, such a signal up to 64), saturated to the
// signal's bits and to [min, max]. nullopt: not such a signal or not integer text.
std::optional<std::uint64_t> exact_raw(const dbc::Signal& s, std::string_view text,
                                       bool& saturated) {
  const bool is_signed = s.value_type == dbc::ValueType::kSigned;
  if ((!is_signed && s.value_type != dbc::ValueType::kUnsigned) || s.factor != 1.0 ||
      s.offset != 0.0) {
    return std::nullopt;
  }
  // long double holds every 64-bit integer exactly (x86-64: 64-bit mantissa).
  long double value = 0;
  if (text.starts_with('-')) {
    std::int64_t v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
    value = static_cast<long double>(v);
  } else {
    std::uint64_t v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (text.empty() || ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
    value = static_cast<long double>(v);
  }
  const int bits = static_cast<int>(s.length);
  long double low = is_signed ? -std::ldexp(1.0L, bits - 1) : 0.0L;
  long double high = std::ldexp(1.0L, is_signed ? bits - 1 : bits) - 1;
  if (!(s.minimum == 0.0 && s.maximum == 0.0) && s.minimum <= s.maximum) {
    low = std::max(low, std::ceil(static_cast<long double>(s.minimum)));
    high = std::min(high, std::floor(static_cast<long double>(s.maximum)));
  }
  if (value < low || value > high) {
    saturated = true;
    value = std::clamp(value, low, high);
  }
  const std::uint64_t mask = bits >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << bits) - 1;
  if (value < 0) return static_cast<std::uint64_t>(static_cast<std::int64_t>(value)) & mask;
  return static_cast<std::uint64_t>(value);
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
  std::vector<std::pair<std::size_t, std::uint64_t>> exact;  // (signal, raw), written last
  std::size_t saturated = 0;
  for (const std::string& a : assignments) {
    const std::size_t eq = a.find('=');
    const std::string name = a.substr(0, eq);
    const auto index = codec.signal_index(name);
    if (eq == std::string::npos || !index) {
      err << "hil-dbc: expected SIGNAL=VALUE with a signal of " << m->name << ", found '" << a
          << "'\n";
      return kExitUsage;
    }
    const dbc::Signal& signal = m->signals[*index];
    const std::string_view text = std::string_view(a).substr(eq + 1);
    bool clamped = false;
    if (const auto raw = exact_raw(signal, text, clamped)) {
      exact.emplace_back(*index, *raw);
      saturated += clamped ? 1 : 0;
      // A multiplexor's value decides which signals are written; a switch is never wider than 53
      // bits in practice, so its double is exact. Others get a placeholder, overwritten below.
      phys[*index] = signal.mux.is_multiplexor ? static_cast<double>(*raw) : 0.0;
      continue;
    }
    const auto value = parse_value(signal, text);
    if (!value) {
      err << "hil-dbc: '" << a.substr(eq + 1) << "' is neither a number nor a value name of "
          << name << "\n";
      return kExitUsage;
    }
    phys[*index] = *value;
  }
  std::vector<std::uint8_t> data(m->length);
  const dbc::EncodeResult r = codec.encode(phys, data);
  saturated += r.saturated;
  if (!exact.empty()) {
    // Only the signals the multiplexors select: the ones decode finds.
    std::vector<double> decoded(codec.signal_count());
    std::vector<std::uint8_t> valid(codec.signal_count());
    codec.decode(data, decoded, valid);
    for (const auto& [index, raw] : exact) {
      if (valid[index] != 0) codec.encode_raw(raw, index, data);
    }
  }
  // CAN FD carries 0..8, 12, 16, 20, 24, 32, 48 or 64 bytes: pad up to the next.
  if (m->fd && data.size() > 8) {
    constexpr std::array<std::size_t, 7> kFdLengths = {12, 16, 20, 24, 32, 48, 64};
    data.resize(*std::lower_bound(kFdLengths.begin(), kFdLengths.end(), data.size()), 0);
  }
  if (saturated > 0) {
    err << "hil-dbc: warning: " << saturated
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
