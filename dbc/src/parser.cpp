// Statement parser of the DBC format: one function per keyword. Statements that
// refer to messages by id are collected in ParseState and applied afterwards.
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <fstream>
#include <string>

#include "hil/dbc/database.hpp"
#include "parse_state.hpp"
#include "scanner.hpp"

namespace hil::dbc {
namespace {

using detail::AttributeDefinition;
using detail::AttributeType;
using detail::ObjectKind;
using detail::ObjectRef;
using detail::Position;
using detail::Scanner;

// The pseudo message under which Vector tools keep signals not mapped to any
// frame. Its id varies between tools (0xC0000000, 0x40000000), its name does not.
constexpr std::string_view kIndependentSignalsName = "VECTOR__INDEPENDENT_SIG_MSG";
constexpr std::uint32_t kExtendedFlag = 0x80000000u;

// Statements the codec does not need: recognised and skipped up to their ';'.
constexpr std::array<std::string_view, 19> kSkippedKeywords = {
    "BA_DEF_REL_", "BA_REL_",     "BA_DEF_DEF_REL_", "SIG_GROUP_",       "EV_",
    "ENVVAR_DATA_", "SGTYPE_",    "SGTYPE_VAL_",     "BA_DEF_SGTYPE_",   "BA_SGTYPE_",
    "SIG_TYPE_REF_", "CAT_DEF_",  "CAT_",            "FILTER",           "EV_DATA_",
    "SIGTYPE_VALTYPE_", "BU_SG_REL_", "BU_EV_REL_",  "BU_BO_REL_"};
constexpr std::array<std::string_view, 15> kParsedKeywords = {
    "VERSION", "NS_",  "BS_",     "BU_",         "BO_",          "SG_",       "CM_",        "BA_DEF_",
    "BA_DEF_DEF_", "BA_", "VAL_", "VAL_TABLE_", "SIG_VALTYPE_", "BO_TX_BU_", "SG_MUL_VAL_"};

bool is_skipped_keyword(std::string_view word) {
  return std::find(kSkippedKeywords.begin(), kSkippedKeywords.end(), word) !=
         kSkippedKeywords.end();
}

// A word that starts a statement: what ends a node list or a statement whose ';' is missing.
bool is_known_keyword(std::string_view word) {
  return is_skipped_keyword(word) ||
         std::find(kParsedKeywords.begin(), kParsedKeywords.end(), word) != kParsedKeywords.end();
}

bool is_keyword_like(std::string_view word) {
  for (const char c : word) {
    if (!(std::isupper(static_cast<unsigned char>(c)) != 0 || c == '_' ||
          std::isdigit(static_cast<unsigned char>(c)) != 0)) {
      return false;
    }
  }
  return !word.empty();
}

class Parser {
 public:
  Parser(std::string_view text, std::string_view file_name, const ParseOptions& options)
      : s_(text, file_name) {
    state_.file_name = std::string(file_name);
    state_.strict = options.strict;
  }

  Database run() {
    while (true) {
      s_.skip_space();
      if (s_.at_end()) break;
      const Position at = s_.position();
      const char c = s_.peek();
      if (!(std::isalpha(static_cast<unsigned char>(c)) != 0 || c == '_')) {
        s_.fail("a keyword such as BO_, SG_ or CM_");
      }
      statement(s_.name(), at);
    }
    detail::resolve_and_check(db_, state_);
    return std::move(db_);
  }

 private:
  void statement(std::string_view kw, Position at) {
    if (kw == "VERSION") {
      s_.skip_space();
      if (s_.peek() == '"') db_.version = s_.string();
    } else if (kw == "NS_") {
      new_symbols();
    } else if (kw == "BS_") {
      s_.accept(':');
      s_.skip_line();
    } else if (kw == "BU_") {
      nodes();
    } else if (kw == "BO_") {
      message(at);
    } else if (kw == "SG_") {
      signal(at);
    } else if (kw == "CM_") {
      comment();
    } else if (kw == "BA_DEF_") {
      attribute_definition();
    } else if (kw == "BA_DEF_DEF_") {
      attribute_default();
    } else if (kw == "BA_") {
      attribute();
    } else if (kw == "VAL_") {
      values();
    } else if (kw == "VAL_TABLE_") {
      value_table();
    } else if (kw == "SIG_VALTYPE_") {
      value_type();
    } else if (kw == "BO_TX_BU_") {
      transmitters();
    } else if (kw == "SG_MUL_VAL_") {
      mux_values();
    } else if (is_skipped_keyword(kw)) {
      s_.skip_statement();  // understood, not needed by the codec
    } else if (is_keyword_like(kw)) {
      warn(at, "unknown keyword '" + std::string(kw) + "' skipped up to the next ';'");
      s_.skip_statement();
    } else {
      s_.fail_at(at, "expected a keyword such as BO_, SG_ or CM_, found '" + std::string(kw) + "'");
    }
  }

  void warn(Position at, const std::string& text) {
    db_.warnings.push_back(state_.file_name + ":" + std::to_string(at.line) + ":" +
                           std::to_string(at.column) + ": " + text);
  }

  // NS_ : followed by indented symbol names; ends at the first unindented line.
  void new_symbols() {
    s_.accept(':');
    while (true) {
      s_.skip_space();
      if (s_.at_end() || s_.at_line_start_unindented() || s_.peek_name("BS_")) return;
      s_.name();
    }
  }

  // BU_: names, on its line or continued over the following ones, up to the next keyword.
  void nodes() {
    s_.accept(':');
    while (true) {
      if (s_.accept(',')) continue;
      const std::string_view next = s_.peek_word();
      if (next.empty() || is_known_keyword(next)) return;
      db_.nodes.emplace_back(s_.name());
    }
  }

  void message(Position at) {
    s_.skip_space();
    const Position id_at = s_.position();
    const std::uint32_t id = message_id();
    const std::string_view name = s_.name();
    s_.expect(':');
    s_.skip_space();
    const Position length_at = s_.position();
    const std::uint64_t length = s_.unsigned_integer("a message length in bytes");
    const std::string_view transmitter = s_.optional_name();
    if (name == kIndependentSignalsName) {
      in_independent_ = true;  // its SG_ lines belong to no frame
      state_.independent_ids.push_back(id);
      return;
    }
    in_independent_ = false;
    if (db_.messages.size() >= kMaxMessages) {
      s_.fail_at(at, "expected at most " + std::to_string(kMaxMessages) +
                         " messages, found more (file too large)");
    }
    if (length > 64) {
      s_.fail_at(length_at,
                 "expected a message length of 0..64 bytes, found " + std::to_string(length));
    }
    Message m;
    m.extended = (id & kExtendedFlag) != 0;
    m.id = id & ~kExtendedFlag;
    if (m.id > 0x1FFFFFFFu) {
      s_.fail_at(id_at, "expected a 29-bit identifier (with bit 31 as extended flag), found " +
                            std::to_string(id));
    }
    if (!m.extended && m.id > 0x7FFu) {
      warn(id_at, "message " + std::string(name) + ": id " + std::to_string(m.id) +
                   " exceeds 11 bits without the extended flag (bit 31); taken as extended");
      m.extended = true;
    }
    m.name = name;
    m.length = static_cast<std::uint32_t>(length);
    m.fd = m.length > 8;
    if (transmitter != "Vector__XXX") m.transmitter = transmitter;
    m.line = at.line;
    db_.messages.push_back(std::move(m));
    state_.message_at.push_back(id_at);
    state_.message_length_at.push_back(length_at);
    state_.signal_start_at.emplace_back();
  }

  void signal(Position at) {
    if (!in_independent_ && db_.messages.empty()) {
      s_.fail_at(at, "expected BO_ before the first SG_, found SG_");
    }
    Signal sig;
    sig.line = at.line;
    sig.name = s_.name();
    if (!s_.accept(':')) {
      s_.skip_space();
      const Position mux_at = s_.position();
      multiplex_indicator(s_.name(), mux_at, sig.mux);
      s_.expect(':');
    }
    s_.skip_space();
    const Position start_at = s_.position();
    const std::uint64_t start = s_.unsigned_integer("a start bit");
    if (start > 511)
      s_.fail_at(start_at, "expected a start bit of 0..511, found " + std::to_string(start));
    s_.expect('|');
    s_.skip_space();
    const Position length_at = s_.position();
    const std::uint64_t length = s_.unsigned_integer("a signal length in bits");
    if (length < 1 || length > 64) {
      s_.fail_at(length_at,
                 "expected a signal length of 1..64 bits, found " + std::to_string(length));
    }
    s_.expect('@');
    s_.skip_space();
    const char order = s_.peek();
    if (order != '0' && order != '1') s_.fail("byte order 0 (Motorola) or 1 (Intel)");
    s_.accept(order);
    if (s_.accept('-')) {
      sig.value_type = ValueType::kSigned;
    } else if (!s_.accept('+')) {
      s_.fail("'+' (unsigned) or '-' (signed)");
    }
    sig.start_bit = static_cast<std::uint32_t>(start);
    sig.length = static_cast<std::uint32_t>(length);
    sig.byte_order = order == '1' ? ByteOrder::kIntel : ByteOrder::kMotorola;
    s_.expect('(');
    s_.skip_space();
    const Position factor_at = s_.position();
    sig.factor = s_.number("a factor");
    if (sig.factor == 0.0) s_.fail_at(factor_at, "expected a non-zero factor, found 0");
    s_.expect(',');
    sig.offset = s_.number("an offset");
    s_.expect(')');
    s_.expect('[');
    sig.minimum = s_.number("a minimum");
    s_.expect('|');
    sig.maximum = s_.number("a maximum");
    s_.expect(']');
    sig.unit = s_.string();
    while (!s_.at_line_end()) {
      if (s_.accept(',')) continue;
      const std::string_view receiver = s_.name();
      if (receiver != "Vector__XXX") sig.receivers.emplace_back(receiver);
    }
    if (in_independent_) return;
    if (++signal_total_ > kMaxSignals) {
      s_.fail_at(at, "expected at most " + std::to_string(kMaxSignals) +
                         " signals, found more (file too large)");
    }
    db_.messages.back().signals.push_back(std::move(sig));
    state_.signal_start_at.back().push_back(start_at);
  }

  // "M", "m<value>" or "m<value>M" (a cascaded multiplexor).
  void multiplex_indicator(std::string_view text, Position at, Multiplexing& mux) {
    if (text == "M") {
      mux.is_multiplexor = true;
      return;
    }
    std::string_view digits = text.substr(text.empty() ? 0 : 1);
    if (digits.ends_with('M')) {
      mux.is_multiplexor = true;
      digits.remove_suffix(1);
    }
    std::uint64_t value = 0;
    bool ok = text.starts_with('m') && !digits.empty() && digits.size() <= 19;
    for (const char c : digits) {
      if (std::isdigit(static_cast<unsigned char>(c)) == 0) ok = false;
      value = value * 10 + static_cast<std::uint64_t>(c - '0');
    }
    if (!ok) {
      s_.fail_at(at, "expected ':' or a multiplex indicator (M, m<n> or m<n>M), found '" +
                         std::string(text) + "'");
    }
    mux.is_multiplexed = true;
    mux.ranges.push_back({value, value});
  }

  // The object part of CM_ and BA_: [BU_ name | BO_ id | SG_ id name | EV_ name].
  // Tolerated in a CM_ (whose text follows): a bare id, taken as BO_ id, and
  // SG_ id without a signal name (the comment is dropped: nullopt).
  std::optional<ObjectRef> object_ref(std::string_view keyword) {
    ObjectRef ref;
    s_.skip_space();
    ref.at = s_.position();
    const bool comment = keyword == "CM_";
    if (comment && std::isdigit(static_cast<unsigned char>(s_.peek())) != 0) {
      ref.kind = ObjectKind::kMessage;
      ref.message_id = message_id();
      warn(ref.at, "CM_ " + std::to_string(ref.message_id) +
                       " without BO_: taken as the comment of message " +
                       std::to_string(ref.message_id));
    } else if (s_.peek_name("BU_")) {
      s_.name();
      ref.kind = ObjectKind::kNode;
      ref.name = s_.name();
    } else if (s_.peek_name("BO_")) {
      s_.name();
      ref.kind = ObjectKind::kMessage;
      ref.message_id = message_id();
    } else if (s_.peek_name("SG_")) {
      s_.name();
      ref.kind = ObjectKind::kSignal;
      ref.message_id = message_id();
      s_.skip_space();
      if (comment && s_.peek() == '"') {
        warn(ref.at, "CM_ SG_ " + std::to_string(ref.message_id) +
                         " without a signal name: comment ignored");
        return std::nullopt;
      }
      ref.name = s_.name();
    } else if (s_.peek_name("EV_")) {
      s_.name();
      ref.kind = ObjectKind::kEnvVar;
      ref.name = s_.name();
    }
    return ref;
  }

  std::uint32_t message_id() {
    s_.skip_space();
    const Position at = s_.position();
    const std::uint64_t id = s_.unsigned_integer("a message id");
    if (id > 0xFFFFFFFFu) s_.fail_at(at, "expected a message id below 2^32");
    return static_cast<std::uint32_t>(id);
  }

  void warn_missing_semicolon(Position at, std::string_view keyword) {
    warn(at, "missing ';' at the end of " + std::string(keyword) + " (taken as ended)");
  }

  // Tolerated with a warning: a missing ';' at the end of a line.
  void end_statement(std::string_view keyword) {
    const Position after = s_.position();
    if (s_.at_line_end()) {
      warn_missing_semicolon(after, keyword);
      return;
    }
    if (!s_.accept(';')) s_.fail("';'");
  }

  // For a statement with a list: true at its ';' (consumed), or, tolerated with
  // a warning at the end of the last item, where the next statement or the end
  // of the file follows without one.
  bool list_ended(std::string_view keyword) {
    const Position after = s_.position();
    if (s_.accept(';')) return true;
    if (!s_.at_end() && !is_known_keyword(s_.peek_word())) return false;
    warn_missing_semicolon(after, keyword);
    return true;
  }

  void comment() {
    auto object = object_ref("CM_");
    std::string text = s_.string();
    end_statement("CM_");
    if (object) state_.comments.push_back({std::move(*object), std::move(text)});
  }

  void attribute_definition() {
    s_.skip_space();
    ObjectKind kind = ObjectKind::kDatabase;
    if (s_.peek_name("BU_")) kind = ObjectKind::kNode;
    if (s_.peek_name("BO_")) kind = ObjectKind::kMessage;
    if (s_.peek_name("SG_")) kind = ObjectKind::kSignal;
    if (s_.peek_name("EV_")) kind = ObjectKind::kEnvVar;
    if (kind != ObjectKind::kDatabase) s_.name();
    const std::string name = s_.string();
    AttributeDefinition def;
    def.kind = kind;
    const std::string_view type = s_.name();
    if (type == "INT" || type == "HEX" || type == "FLOAT") {
      def.type = type == "INT"   ? AttributeType::kInt
                 : type == "HEX" ? AttributeType::kHex
                                 : AttributeType::kFloat;
      if (!s_.accept(';')) {
        s_.number("a minimum");
        s_.number("a maximum");
        end_statement("BA_DEF_");
      }
    } else if (type == "STRING") {
      def.type = AttributeType::kString;
      end_statement("BA_DEF_");
    } else if (type == "ENUM") {
      def.type = AttributeType::kEnum;
      while (!list_ended("BA_DEF_")) {
        if (s_.accept(',')) continue;
        def.enum_values.push_back(s_.string());
      }
    } else {
      s_.fail("an attribute type (INT, HEX, FLOAT, STRING or ENUM)");
    }
    auto& slot = state_.attribute_definitions[name];
    def.default_value = std::move(slot.default_value);  // BA_DEF_DEF_ may come first
    slot = std::move(def);
  }

  std::variant<double, std::string> attribute_value() {
    s_.skip_space();
    if (s_.peek() == '"') return s_.string();
    return s_.number("an attribute value");
  }

  void attribute_default() {
    const std::string name = s_.string();
    auto value = attribute_value();
    end_statement("BA_DEF_DEF_");
    auto& def = state_.attribute_definitions[name];
    if (auto* d = std::get_if<double>(&value)) {
      def.default_value = *d;
    } else {
      def.default_value = std::get<std::string>(std::move(value));
    }
  }

  void attribute() {
    detail::PendingAttribute a;
    a.name = s_.string();
    a.object = *object_ref("BA_");
    a.value = attribute_value();
    end_statement("BA_");
    state_.attributes.push_back(std::move(a));
  }

  std::vector<ValueDescription> value_descriptions(std::string_view keyword) {
    std::vector<ValueDescription> out;
    while (!list_ended(keyword)) {
      ValueDescription v;
      s_.skip_space();
      const Position at = s_.position();
      const double raw = s_.number("a raw value");
      if (!(std::fabs(raw) < 9.2e18) || raw != std::trunc(raw)) {
        s_.fail_at(at, "expected an integer raw value");
      }
      v.raw = static_cast<std::int64_t>(raw);
      v.text = s_.string();
      out.push_back(std::move(v));
    }
    return out;
  }

  void values() {
    s_.skip_space();
    if (std::isdigit(static_cast<unsigned char>(s_.peek())) == 0) {
      s_.skip_statement();  // VAL_ of an environment variable
      return;
    }
    detail::PendingValues v;
    v.object.at = s_.position();
    v.object.kind = ObjectKind::kSignal;
    v.object.message_id = message_id();
    v.object.name = s_.name();
    v.values = value_descriptions("VAL_");
    state_.values.push_back(std::move(v));
  }

  void value_table() {
    const std::string name(s_.name());
    db_.value_tables[name] = value_descriptions("VAL_TABLE_");
  }

  void value_type() {
    detail::PendingValueType t;
    s_.skip_space();
    t.object.at = s_.position();
    t.object.kind = ObjectKind::kSignal;
    t.object.message_id = message_id();
    t.object.name = s_.name();
    s_.accept(':');
    s_.skip_space();
    const Position type_at = s_.position();
    t.type = s_.unsigned_integer("a value type (0 integer, 1 float, 2 double)");
    if (t.type > 2)
      s_.fail_at(type_at, "expected a value type 0, 1 or 2, found " + std::to_string(t.type));
    end_statement("SIG_VALTYPE_");
    state_.value_types.push_back(std::move(t));
  }

  void transmitters() {
    detail::PendingTransmitters t;
    s_.skip_space();
    t.object.at = s_.position();
    t.object.kind = ObjectKind::kMessage;
    t.object.message_id = message_id();
    s_.accept(':');
    while (!list_ended("BO_TX_BU_")) {
      if (s_.accept(',')) continue;
      t.nodes.emplace_back(s_.name());
    }
    state_.transmitters.push_back(std::move(t));
  }

  void mux_values() {
    detail::PendingMuxValues m;
    s_.skip_space();
    m.object.at = s_.position();
    m.object.kind = ObjectKind::kSignal;
    m.object.message_id = message_id();
    m.object.name = s_.name();
    m.multiplexor = s_.name();
    while (!list_ended("SG_MUL_VAL_")) {
      if (s_.accept(',')) continue;
      MuxRange r;
      r.low = s_.unsigned_integer("a multiplexor value");
      s_.expect('-');
      s_.skip_space();
      const Position high_at = s_.position();
      r.high = s_.unsigned_integer("a multiplexor value");
      if (r.high < r.low) s_.fail_at(high_at, "expected a range low-high with low <= high");
      m.ranges.push_back(r);
    }
    state_.mux_values.push_back(std::move(m));
  }

  Scanner s_;
  Database db_;
  detail::ParseState state_;
  bool in_independent_ = false;
  std::size_t signal_total_ = 0;
};

}  // namespace

Database parse_string(std::string_view text, std::string_view file_name,
                      const ParseOptions& options) {
  if (text.size() > kMaxFileBytes) {
    throw ParseError(std::string(file_name), 1, 1,
                     "expected a DBC file of at most " + std::to_string(kMaxFileBytes >> 20) +
                         " MB, found " + std::to_string(text.size() >> 20) + " MB");
  }
  return Parser(text, file_name, options).run();
}

Database parse_file(const std::filesystem::path& path, const ParseOptions& options) {
  const std::string name = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(name, 0, 0, "cannot open file");
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxFileBytes) {
    throw ParseError(name, 1, 1,
                     "expected a DBC file of at most " + std::to_string(kMaxFileBytes >> 20) +
                         " MB, found " + std::to_string(size >> 20) + " MB");
  }
  std::string text;
  if (!ec) {
    text.resize(static_cast<std::size_t>(size));
    in.read(text.data(), static_cast<std::streamsize>(text.size()));
    text.resize(static_cast<std::size_t>(in.gcount()));
  } else {
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  if (in.bad()) throw ParseError(name, 0, 0, "read error");
  return parse_string(text, name, options);
}

}  // namespace hil::dbc
