// After the whole file is read: attach CM_/BA_/VAL_/SIG_VALTYPE_/BO_TX_BU_/
// SG_MUL_VAL_ to their objects, derive cycle time, CAN FD and start values, and
// enforce the rules a codec depends on (frame bounds, float widths, one
// multiplexor per multiplexed signal, no overlap between signals that can be
// present together).
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "bit_layout.hpp"
#include "parse_state.hpp"

namespace hil::dbc::detail {
namespace {

std::string quote(std::string_view s) {
  std::string out(1, '\'');
  out.append(s);
  out.push_back('\'');
  return out;
}

class Resolver {
 public:
  Resolver(Database& db, ParseState& state) : db_(db), st_(state) {}

  void run() {
    index_messages();
    apply_comments();
    apply_attributes();
    apply_values();
    apply_value_types();
    apply_transmitters();
    apply_mux_values();
    derive_from_attributes();
    for (std::size_t m = 0; m < db_.messages.size(); ++m) {
      resolve_multiplexing(m);
      check_layout(m);
    }
  }

 private:
  [[noreturn]] void fail(Position at, const std::string& message) const {
    throw ParseError(st_.file_name, at.line, at.column, message);
  }
  void warn(Position at, const std::string& text) {
    db_.warnings.push_back(st_.file_name + ":" + std::to_string(at.line) + ":" +
                           std::to_string(at.column) + ": " + text);
  }

  static std::uint32_t dbc_id(const Message& m) { return m.id | (m.extended ? 0x80000000u : 0u); }

  void index_messages() {
    by_id_.reserve(db_.messages.size());
    for (std::size_t i = 0; i < db_.messages.size(); ++i) {
      const Message& m = db_.messages[i];
      // An id > 0x7FF written without bit 31 was promoted to extended: index both spellings.
      const auto [it, inserted] = by_id_.emplace(dbc_id(m), i);
      if (!inserted) {
        fail(st_.message_at[i], "expected a unique message id, found id " + std::to_string(m.id) +
                                    " again (first used by " +
                                    quote(db_.messages[it->second].name) + ")");
      }
      if (m.extended && m.id > 0x7FFu) by_id_.emplace(m.id, i);
      std::unordered_map<std::string_view, std::size_t> names;
      for (std::size_t s = 0; s < m.signals.size(); ++s) {
        if (!names.emplace(m.signals[s].name, s).second) {
          fail(st_.signal_start_at[i][s], "expected unique signal names in message " +
                                              quote(m.name) + ", found " +
                                              quote(m.signals[s].name) + " twice");
        }
      }
    }
  }

  Message* message(const ObjectRef& ref, std::string_view what) {
    const auto it = by_id_.find(ref.message_id);
    if (it == by_id_.end()) {
      const auto& independent = st_.independent_ids;
      if (std::find(independent.begin(), independent.end(), ref.message_id) == independent.end()) {
        warn(ref.at, std::string(what) + " for unknown message " + std::to_string(ref.message_id) +
                         " ignored");
      }
      return nullptr;
    }
    return &db_.messages[it->second];
  }

  Signal* signal(const ObjectRef& ref, std::string_view what) {
    Message* m = message(ref, what);
    if (m == nullptr) return nullptr;
    for (Signal& s : m->signals) {
      if (s.name == ref.name) return &s;
    }
    warn(ref.at, std::string(what) + " for unknown signal " + quote(ref.name) + " of message " +
                     quote(m->name) + " ignored");
    return nullptr;
  }

  void apply_comments() {
    for (PendingComment& c : st_.comments) {
      switch (c.object.kind) {
        case ObjectKind::kDatabase:
          db_.comment = std::move(c.text);
          break;
        case ObjectKind::kMessage:
          if (Message* m = message(c.object, "CM_")) m->comment = std::move(c.text);
          break;
        case ObjectKind::kSignal:
          if (Signal* s = signal(c.object, "CM_")) s->comment = std::move(c.text);
          break;
        case ObjectKind::kNode:
        case ObjectKind::kEnvVar:
          break;  // nodes and environment variables carry nothing the codec uses
      }
    }
  }

  // A BA_ value in the type its BA_DEF_ declares; ENUM indices become names.
  AttributeValue typed(std::string_view name,
                       const std::variant<double, std::string>& value) const {
    const auto def = st_.attribute_definitions.find(name);
    const double* number = std::get_if<double>(&value);
    if (def == st_.attribute_definitions.end() || number == nullptr) {
      if (number == nullptr) return std::get<std::string>(value);
      if (*number == std::trunc(*number) && std::fabs(*number) < 9.0e18) {
        return static_cast<std::int64_t>(*number);
      }
      return *number;
    }
    switch (def->second.type) {
      case AttributeType::kInt:
      case AttributeType::kHex:
        if (*number == std::trunc(*number) && std::fabs(*number) < 9.0e18) {
          return static_cast<std::int64_t>(*number);
        }
        return *number;
      case AttributeType::kFloat:
        return *number;
      case AttributeType::kEnum: {
        const auto& values = def->second.enum_values;
        if (*number >= 0 && *number < static_cast<double>(values.size())) {
          return values[static_cast<std::size_t>(*number)];
        }
        return *number;  // an index outside the enumeration: kept as written
      }
      case AttributeType::kString:
        break;
    }
    return std::to_string(*number);
  }

  void apply_attributes() {
    for (const PendingAttribute& a : st_.attributes) {
      AttributeValue v = typed(a.name, a.value);
      switch (a.object.kind) {
        case ObjectKind::kDatabase:
          db_.database_attributes[a.name] = std::move(v);
          break;
        case ObjectKind::kMessage:
          if (Message* m = message(a.object, "BA_")) m->attributes[a.name] = std::move(v);
          break;
        case ObjectKind::kSignal:
          if (Signal* s = signal(a.object, "BA_")) s->attributes[a.name] = std::move(v);
          break;
        case ObjectKind::kNode:
        case ObjectKind::kEnvVar:
          break;
      }
    }
  }

  void apply_values() {
    for (PendingValues& v : st_.values) {
      if (Signal* s = signal(v.object, "VAL_")) s->values = std::move(v.values);
    }
  }

  void apply_value_types() {
    for (const PendingValueType& t : st_.value_types) {
      Signal* s = signal(t.object, "SIG_VALTYPE_");
      if (s == nullptr || t.type == 0) continue;
      const std::uint32_t width = t.type == 1 ? 32 : 64;
      if (s->length != width) {
        fail(t.object.at, "expected signal " + quote(s->name) + " to be " + std::to_string(width) +
                              " bits long for SIG_VALTYPE_ " + std::to_string(t.type) + ", found " +
                              std::to_string(s->length));
      }
      s->value_type = t.type == 1 ? ValueType::kFloat32 : ValueType::kFloat64;
    }
  }

  void apply_transmitters() {
    for (PendingTransmitters& t : st_.transmitters) {
      if (Message* m = message(t.object, "BO_TX_BU_")) m->extra_transmitters = std::move(t.nodes);
    }
  }

  void apply_mux_values() {
    for (PendingMuxValues& v : st_.mux_values) {
      Message* m = message(v.object, "SG_MUL_VAL_");
      Signal* s = m == nullptr ? nullptr : signal(v.object, "SG_MUL_VAL_");
      if (s == nullptr) continue;
      Signal* mux = nullptr;
      for (Signal& candidate : m->signals) {
        if (candidate.name == v.multiplexor) mux = &candidate;
      }
      if (mux == nullptr || mux == s) {
        fail(v.object.at, "expected a multiplexor signal of message " + quote(m->name) +
                              ", found " + quote(v.multiplexor));
      }
      if (!mux->mux.is_multiplexor) {
        warn(v.object.at, "signal " + quote(mux->name) +
                              " is used as multiplexor by SG_MUL_VAL_ but not marked M");
        mux->mux.is_multiplexor = true;
      }
      s->mux.is_multiplexed = true;
      s->mux.multiplexor = v.multiplexor;
      s->mux.ranges = std::move(v.ranges);
    }
  }

  std::optional<AttributeValue> effective(const Attributes& attributes,
                                          std::string_view name) const {
    if (const auto it = attributes.find(name); it != attributes.end()) return it->second;
    const auto def = st_.attribute_definitions.find(name);
    if (def == st_.attribute_definitions.end()) return std::nullopt;
    if (const auto* d = std::get_if<double>(&def->second.default_value)) return typed(name, *d);
    if (const auto* s = std::get_if<std::string>(&def->second.default_value)) return *s;
    return std::nullopt;
  }

  static std::optional<double> as_number(const std::optional<AttributeValue>& v) {
    if (!v) return std::nullopt;
    if (const auto* i = std::get_if<std::int64_t>(&*v)) return static_cast<double>(*i);
    if (const auto* d = std::get_if<double>(&*v)) return *d;
    return std::nullopt;
  }

  void derive_from_attributes() {
    for (Message& m : db_.messages) {
      if (const auto cycle = as_number(effective(m.attributes, "GenMsgCycleTime"));
          cycle && *cycle > 0 && *cycle < 4.0e9) {
        m.cycle_time_ms = static_cast<std::uint32_t>(*cycle);
      }
      if (const auto format = effective(m.attributes, "VFrameFormat")) {
        if (const auto* name = std::get_if<std::string>(&*format)) {
          if (name->find("FD") != std::string::npos) m.fd = true;
        }
      }
      for (Signal& s : m.signals) {
        s.start_value_raw = as_number(effective(s.attributes, "GenSigStartValue"));
      }
    }
  }

  void resolve_multiplexing(std::size_t mi) {
    Message& m = db_.messages[mi];
    const auto& at = st_.signal_start_at[mi];
    std::vector<std::size_t> multiplexors;
    for (std::size_t i = 0; i < m.signals.size(); ++i) {
      if (m.signals[i].mux.is_multiplexor) multiplexors.push_back(i);
    }
    for (std::size_t i = 0; i < m.signals.size(); ++i) {
      Signal& s = m.signals[i];
      if (!s.mux.is_multiplexed || !s.mux.multiplexor.empty()) continue;
      std::vector<std::size_t> candidates;
      for (const std::size_t x : multiplexors) {
        if (x != i) candidates.push_back(x);
      }
      if (candidates.size() != 1) {
        fail(at[i], "expected one multiplexor (M) for multiplexed signal " + quote(s.name) +
                        " in message " + quote(m.name) + ", found " +
                        std::to_string(candidates.size()) +
                        (candidates.empty() ? "" : " (extended multiplexing needs SG_MUL_VAL_)"));
      }
      s.mux.multiplexor = m.signals[candidates.front()].name;
    }
    // Every chain of multiplexors must end at an unconditional one.
    for (std::size_t i = 0; i < m.signals.size(); ++i) {
      const Signal* cur = &m.signals[i];
      for (std::size_t depth = 0; cur->mux.is_multiplexed; ++depth) {
        const Signal* parent = m.find_signal(cur->mux.multiplexor);
        if (parent == nullptr || depth > m.signals.size()) {
          fail(at[i], "expected the multiplexors of signal " + quote(m.signals[i].name) +
                          " to form a chain without loops, found a loop");
        }
        if (parent->value_type == ValueType::kFloat32 ||
            parent->value_type == ValueType::kFloat64) {
          fail(at[i], "expected an integer multiplexor, found float signal " + quote(parent->name));
        }
        cur = parent;
      }
    }
  }

  // The (multiplexor, ranges) conditions under which a signal is present.
  struct Condition {
    const Signal* multiplexor;
    const std::vector<MuxRange>* ranges;
  };
  static std::vector<Condition> conditions(const Message& m, const Signal& s) {
    std::vector<Condition> out;
    const Signal* cur = &s;
    while (cur->mux.is_multiplexed) {
      const Signal* parent = m.find_signal(cur->mux.multiplexor);
      out.push_back({parent, &cur->mux.ranges});
      cur = parent;
    }
    return out;
  }
  static bool intersect(const std::vector<MuxRange>& a, const std::vector<MuxRange>& b) {
    for (const MuxRange& x : a) {
      for (const MuxRange& y : b) {
        if (x.low <= y.high && y.low <= x.high) return true;
      }
    }
    return false;
  }
  static bool can_coexist(const std::vector<Condition>& a, const std::vector<Condition>& b) {
    for (const Condition& x : a) {
      for (const Condition& y : b) {
        if (x.multiplexor == y.multiplexor && !intersect(*x.ranges, *y.ranges)) return false;
      }
    }
    return true;
  }

  // Strict: an error; else a warning, and the file loads.
  void complain(Position at, const std::string& error, const std::string& warning) {
    if (st_.strict) fail(at, error);
    warn(at, warning);
  }

  void check_layout(std::size_t mi) {
    const Message& m = db_.messages[mi];
    const auto& at = st_.signal_start_at[mi];
    // A signal past the frame is never decoded (the codec finds the same), so it overlaps nothing.
    std::vector<std::bitset<kMaxPayloadBits>> bits(m.signals.size());
    std::vector<std::vector<Condition>> conds(m.signals.size());
    for (std::size_t i = 0; i < m.signals.size(); ++i) {
      const Signal& s = m.signals[i];
      const auto layout = bit_layout(s.start_bit, s.length, s.byte_order);
      if (!layout || layout->end_byte > m.length) {
        const std::string reach =
            layout ? "byte " + std::to_string(layout->end_byte - 1) : "outside bytes 0..63";
        complain(at[i],
                 "expected signal " + quote(s.name) + " to lie within the " +
                     std::to_string(m.length) + "-byte frame of message " + quote(m.name) +
                     ", found it reaching " + reach,
                 "signal " + quote(s.name) + " reaches " + reach + ", past the " +
                     std::to_string(m.length) + "-byte frame of message " + quote(m.name) +
                     ": never decoded nor encoded");
        continue;
      }
      bits[i] = layout->bits;
      conds[i] = conditions(m, s);
    }
    for (std::size_t j = 1; j < m.signals.size(); ++j) {
      for (std::size_t i = 0; i < j; ++i) {
        const auto shared = bits[i] & bits[j];
        if (shared.none() || !can_coexist(conds[i], conds[j])) continue;
        std::size_t first = 0;
        while (!shared.test(first)) ++first;
        const std::string other = quote(m.signals[i].name) + " (line " +
                                  std::to_string(m.signals[i].line) + ") in message " +
                                  quote(m.name);
        complain(at[j],
                 "expected signal " + quote(m.signals[j].name) + " not to overlap signal " + other +
                     ", found both using bit " + std::to_string(first),
                 "signal " + quote(m.signals[j].name) + " overlaps signal " + other + " at bit " +
                     std::to_string(first) + ": both are decoded");
      }
    }
  }

  Database& db_;
  ParseState& st_;
  std::unordered_map<std::uint32_t, std::size_t> by_id_;
};

}  // namespace

void resolve_and_check(Database& db, ParseState& state) { Resolver(db, state).run(); }

}  // namespace hil::dbc::detail
