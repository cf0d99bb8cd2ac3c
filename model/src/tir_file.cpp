#include "hil/model/tir_file.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <system_error>

#include "hil/model/config_error.hpp"
#include "hil/model/pac2002.hpp"

namespace hil::model {
namespace {

using P = Pac2002Parameters;

// What a value is measured in; [UNITS] gives the file's unit of each.
enum class Dimension { kNone, kLength, kForce, kAngle, kSpeed };

struct Coefficient {
  std::string_view key;
  double P::*member;
  Dimension dimension;
};

// Every key the model uses. The Magic Formula coefficients themselves are
// dimensionless by definition of the format (fitted in SI units and radians); [UNITS]
// applies to the dimensional data only.
constexpr Dimension kL = Dimension::kLength, kF = Dimension::kForce, kA = Dimension::kAngle,
                    kV = Dimension::kSpeed, k1 = Dimension::kNone;
constexpr Coefficient kCoefficients[] = {
    {"VXLOW", &P::VXLOW, kV},
    {"LONGVL", &P::LONGVL, kV},
    {"UNLOADED_RADIUS", &P::UNLOADED_RADIUS, kL},
    {"WIDTH", &P::WIDTH, kL},
    {"ASPECT_RATIO", &P::ASPECT_RATIO, k1},
    {"RIM_RADIUS", &P::RIM_RADIUS, kL},
    {"RIM_WIDTH", &P::RIM_WIDTH, kL},
    {"FNOMIN", &P::FNOMIN, kF},
    {"KPUMIN", &P::KPUMIN, k1},
    {"KPUMAX", &P::KPUMAX, k1},
    {"ALPMIN", &P::ALPMIN, kA},
    {"ALPMAX", &P::ALPMAX, kA},
    {"CAMMIN", &P::CAMMIN, kA},
    {"CAMMAX", &P::CAMMAX, kA},
    {"FZMIN", &P::FZMIN, kF},
    {"FZMAX", &P::FZMAX, kF},
    {"LFZO", &P::LFZO, k1},
    {"LCX", &P::LCX, k1},
    {"LMUX", &P::LMUX, k1},
    {"LEX", &P::LEX, k1},
    {"LKX", &P::LKX, k1},
    {"LHX", &P::LHX, k1},
    {"LVX", &P::LVX, k1},
    {"LGAX", &P::LGAX, k1},
    {"LCY", &P::LCY, k1},
    {"LMUY", &P::LMUY, k1},
    {"LEY", &P::LEY, k1},
    {"LKY", &P::LKY, k1},
    {"LHY", &P::LHY, k1},
    {"LVY", &P::LVY, k1},
    {"LGAY", &P::LGAY, k1},
    {"LTR", &P::LTR, k1},
    {"LRES", &P::LRES, k1},
    {"LGAZ", &P::LGAZ, k1},
    {"LXAL", &P::LXAL, k1},
    {"LYKA", &P::LYKA, k1},
    {"LVYKA", &P::LVYKA, k1},
    {"LS", &P::LS, k1},
    {"LMX", &P::LMX, k1},
    {"LVMX", &P::LVMX, k1},
    {"LMY", &P::LMY, k1},
    {"PCX1", &P::PCX1, k1},
    {"PDX1", &P::PDX1, k1},
    {"PDX2", &P::PDX2, k1},
    {"PDX3", &P::PDX3, k1},
    {"PEX1", &P::PEX1, k1},
    {"PEX2", &P::PEX2, k1},
    {"PEX3", &P::PEX3, k1},
    {"PEX4", &P::PEX4, k1},
    {"PKX1", &P::PKX1, k1},
    {"PKX2", &P::PKX2, k1},
    {"PKX3", &P::PKX3, k1},
    {"PHX1", &P::PHX1, k1},
    {"PHX2", &P::PHX2, k1},
    {"PVX1", &P::PVX1, k1},
    {"PVX2", &P::PVX2, k1},
    {"RBX1", &P::RBX1, k1},
    {"RBX2", &P::RBX2, k1},
    {"RCX1", &P::RCX1, k1},
    {"REX1", &P::REX1, k1},
    {"REX2", &P::REX2, k1},
    {"RHX1", &P::RHX1, k1},
    {"QSX1", &P::QSX1, k1},
    {"QSX2", &P::QSX2, k1},
    {"QSX3", &P::QSX3, k1},
    {"PCY1", &P::PCY1, k1},
    {"PDY1", &P::PDY1, k1},
    {"PDY2", &P::PDY2, k1},
    {"PDY3", &P::PDY3, k1},
    {"PEY1", &P::PEY1, k1},
    {"PEY2", &P::PEY2, k1},
    {"PEY3", &P::PEY3, k1},
    {"PEY4", &P::PEY4, k1},
    {"PKY1", &P::PKY1, k1},
    {"PKY2", &P::PKY2, k1},
    {"PKY3", &P::PKY3, k1},
    {"PHY1", &P::PHY1, k1},
    {"PHY2", &P::PHY2, k1},
    {"PHY3", &P::PHY3, k1},
    {"PVY1", &P::PVY1, k1},
    {"PVY2", &P::PVY2, k1},
    {"PVY3", &P::PVY3, k1},
    {"PVY4", &P::PVY4, k1},
    {"RBY1", &P::RBY1, k1},
    {"RBY2", &P::RBY2, k1},
    {"RBY3", &P::RBY3, k1},
    {"RCY1", &P::RCY1, k1},
    {"REY1", &P::REY1, k1},
    {"REY2", &P::REY2, k1},
    {"RHY1", &P::RHY1, k1},
    {"RHY2", &P::RHY2, k1},
    {"RVY1", &P::RVY1, k1},
    {"RVY2", &P::RVY2, k1},
    {"RVY3", &P::RVY3, k1},
    {"RVY4", &P::RVY4, k1},
    {"RVY5", &P::RVY5, k1},
    {"RVY6", &P::RVY6, k1},
    {"QSY1", &P::QSY1, k1},
    {"QSY2", &P::QSY2, k1},
    {"QSY3", &P::QSY3, k1},
    {"QSY4", &P::QSY4, k1},
    {"QBZ1", &P::QBZ1, k1},
    {"QBZ2", &P::QBZ2, k1},
    {"QBZ3", &P::QBZ3, k1},
    {"QBZ4", &P::QBZ4, k1},
    {"QBZ5", &P::QBZ5, k1},
    {"QBZ9", &P::QBZ9, k1},
    {"QBZ10", &P::QBZ10, k1},
    {"QCZ1", &P::QCZ1, k1},
    {"QDZ1", &P::QDZ1, k1},
    {"QDZ2", &P::QDZ2, k1},
    {"QDZ3", &P::QDZ3, k1},
    {"QDZ4", &P::QDZ4, k1},
    {"QDZ6", &P::QDZ6, k1},
    {"QDZ7", &P::QDZ7, k1},
    {"QDZ8", &P::QDZ8, k1},
    {"QDZ9", &P::QDZ9, k1},
    {"QEZ1", &P::QEZ1, k1},
    {"QEZ2", &P::QEZ2, k1},
    {"QEZ3", &P::QEZ3, k1},
    {"QEZ4", &P::QEZ4, k1},
    {"QEZ5", &P::QEZ5, k1},
    {"QHZ1", &P::QHZ1, k1},
    {"QHZ2", &P::QHZ2, k1},
    {"QHZ3", &P::QHZ3, k1},
    {"QHZ4", &P::QHZ4, k1},
    {"SSZ1", &P::SSZ1, k1},
    {"SSZ2", &P::SSZ2, k1},
    {"SSZ3", &P::SSZ3, k1},
    {"SSZ4", &P::SSZ4, k1},
};

// Standard numeric keys the steady-state model does not use (relaxation lengths, the
// vertical model, gyroscopic terms, solver ids): checked to be numbers, then dropped.
constexpr std::array<std::string_view, 24> kUnusedNumericKeys = {"USER_SUB_ID",
                                                                 "N_TIRE_STATES",
                                                                 "FILE_VERSION",
                                                                 "VERTICAL_STIFFNESS",
                                                                 "VERTICAL_DAMPING",
                                                                 "BREFF",
                                                                 "DREFF",
                                                                 "FREFF",
                                                                 "Q_RE0",
                                                                 "Q_V1",
                                                                 "Q_V2",
                                                                 "Q_FZ1",
                                                                 "PTX1",
                                                                 "PTX2",
                                                                 "PTX3",
                                                                 "PTY1",
                                                                 "PTY2",
                                                                 "QTZ1",
                                                                 "MBELT",
                                                                 "LSGKP",
                                                                 "LSGAL",
                                                                 "LGYR",
                                                                 "LMUV",
                                                                 "PRESMIN"};

// Sections whose keys are read. [MDI_HEADER] carries only file-format ids.
constexpr std::array<std::string_view, 14> kReadSections = {"UNITS",
                                                            "MODEL",
                                                            "DIMENSION",
                                                            "VERTICAL",
                                                            "LONGITUDINAL_COEFFICIENTS",
                                                            "LATERAL_COEFFICIENTS",
                                                            "ALIGNING_COEFFICIENTS",
                                                            "OVERTURNING_COEFFICIENTS",
                                                            "ROLLING_COEFFICIENTS",
                                                            "SCALING_COEFFICIENTS",
                                                            "LONG_SLIP_RANGE",
                                                            "SLIP_ANGLE_RANGE",
                                                            "INCLINATION_ANGLE_RANGE",
                                                            "VERTICAL_FORCE_RANGE"};

// PROPERTY_FILE_FORMAT values of files that hold an MF 5.2 coefficient set ('USER' is
// the TNO/MFeval layout, whose FITTYP says which Magic Formula it is).
constexpr std::array<std::string_view, 5> kMagicFormula52Formats = {"PAC2002", "USER", "MF_05",
                                                                    "MF-TYRE", "MFTYRE"};

template <std::size_t N>
bool contains(const std::array<std::string_view, N>& list, std::string_view s) {
  return std::find(list.begin(), list.end(), s) != list.end();
}

std::string upper(std::string_view s) {
  std::string out(s);
  for (char& ch : out) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  return out;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& ch : out) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return out;
}

std::string_view trim(std::string_view s) {
  const auto space = [](char ch) { return std::isspace(static_cast<unsigned char>(ch)) != 0; };
  while (!s.empty() && space(s.front())) s.remove_prefix(1);
  while (!s.empty() && space(s.back())) s.remove_suffix(1);
  return s;
}

bool is_key(std::string_view s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) != 0 || ch == '_';
  });
}

// The line up to a `$` or `!` comment outside quotes.
std::string_view strip_comment(std::string_view line) {
  char quote = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char ch = line[i];
    if (quote != 0) {
      if (ch == quote) quote = 0;
    } else if (ch == '\'' || ch == '"') {
      quote = ch;
    } else if (ch == '$' || ch == '!') {
      return line.substr(0, i);
    }
  }
  return line;
}

struct Value {
  bool is_string = false;
  std::string text;  // the string, or the number as written
  double number = 0.0;
};

class Parser {
 public:
  Parser(const std::string& file_name) : file_(file_name) {}

  TirFile parse(std::string_view text);

 private:
  [[noreturn]] void fail(int line, std::string_view key, const std::string& what) const {
    std::string message = file_ + ":" + std::to_string(line) + ": ";
    if (!key.empty()) message += "key '" + std::string(key) + "': ";
    throw ConfigError(message + what);
  }
  void parse_line(std::string_view raw, int line);
  Value parse_value(std::string_view text, int line, const std::string& key) const;
  void assign(const std::string& key, const Value& value, int line);
  double number_of(const std::string& key, const Value& value, int line) const;
  double unit_factor(Dimension dimension) const;
  void finish();

  std::string file_;
  std::string section_;
  bool read_section_ = false;
  TirFile result_;
  std::map<std::string, int> key_lines_;
  std::map<std::string, std::string> units_;  // LENGTH, FORCE, ANGLE, MASS, TIME
  std::map<std::string, double> numbers_;     // as written, before unit conversion
  std::string property_file_format_;
  double fittyp_ = 0.0;
  bool has_fittyp_ = false;
};

TirFile Parser::parse(std::string_view text) {
  int line = 0;
  while (!text.empty()) {
    ++line;
    const std::size_t end = text.find('\n');
    std::string_view raw = text.substr(0, end);
    text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
    if (!raw.empty() && raw.back() == '\r') raw.remove_suffix(1);  // CRLF files
    parse_line(raw, line);
  }
  finish();
  return std::move(result_);
}

void Parser::parse_line(std::string_view raw, int line) {
  const std::string_view content = trim(strip_comment(raw));
  if (content.empty()) return;
  if (content.front() == '[') {
    if (content.back() != ']')
      fail(line, "", "unterminated section header '" + std::string(content) + "'");
    section_ = upper(trim(content.substr(1, content.size() - 2)));
    read_section_ = contains(kReadSections, section_);
    if (!read_section_ && section_ != "MDI_HEADER") {
      result_.warnings.push_back(file_ + ":" + std::to_string(line) + ": section [" + section_ +
                                 "] skipped (not used by the steady-state PAC2002 model)");
    }
    return;
  }
  if (section_.empty()) fail(line, "", "'" + std::string(content) + "' before the first [SECTION]");
  if (!read_section_) return;  // tables such as [SHAPE] are not key = value lines
  const std::size_t equals = content.find('=');
  if (equals == std::string_view::npos) {
    const std::string_view first = content.substr(0, content.find_first_of(" \t"));
    fail(line, first, "expected '=' between the key and its value");
  }
  const std::string key = upper(trim(content.substr(0, equals)));
  if (!is_key(key)) fail(line, "", "'" + key + "' is not a key name");
  if (const auto seen = key_lines_.find(key); seen != key_lines_.end()) {
    fail(line, key, "given twice (first at line " + std::to_string(seen->second) + ")");
  }
  key_lines_[key] = line;
  assign(key, parse_value(trim(content.substr(equals + 1)), line, key), line);
}

Value Parser::parse_value(std::string_view text, int line, const std::string& key) const {
  Value v;
  if (text.empty()) fail(line, key, "missing value after '='");
  if (text.front() == '\'' || text.front() == '"') {
    const std::size_t close = text.find(text.front(), 1);
    if (close == std::string_view::npos) fail(line, key, "unterminated quoted string");
    if (!trim(text.substr(close + 1)).empty()) {
      fail(line, key, "unexpected text after the quoted string");
    }
    v.is_string = true;
    v.text = std::string(text.substr(1, close - 1));
    return v;
  }
  v.text = std::string(text);
  std::string_view digits = text;
  if (digits.front() == '+') digits.remove_prefix(1);  // from_chars takes no '+'
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v.number);
  if (ec != std::errc() || end != digits.data() + digits.size() || !std::isfinite(v.number)) {
    fail(line, key, "expected a number, found '" + v.text + "'");
  }
  return v;
}

double Parser::number_of(const std::string& key, const Value& value, int line) const {
  if (value.is_string) fail(line, key, "expected a number, found the string '" + value.text + "'");
  return value.number;
}

void Parser::assign(const std::string& key, const Value& value, int line) {
  if (section_ == "UNITS") {
    if (!value.is_string) fail(line, key, "expected a quoted unit name");
    units_[key] = lower(value.text);
    return;
  }
  if (key == "PROPERTY_FILE_FORMAT" || key == "TYRESIDE" || key == "FILE_TYPE" ||
      key == "FILE_FORMAT" || key == "FUNCTION_NAME" || key == "CONTACT_MODEL") {
    if (!value.is_string) fail(line, key, "expected a quoted string");
    if (key == "TYRESIDE") {
      const std::string side = upper(value.text);
      if (side == "LEFT") {
        result_.parameters.TYRESIDE = TireSide::kLeft;
      } else if (side == "RIGHT") {
        result_.parameters.TYRESIDE = TireSide::kRight;
      } else if (side == "SYMMETRIC") {
        result_.parameters.TYRESIDE = TireSide::kSymmetric;
      } else {
        fail(line, key, "expected 'LEFT', 'RIGHT' or 'SYMMETRIC', found '" + value.text + "'");
      }
    }
    if (key == "PROPERTY_FILE_FORMAT") {
      property_file_format_ = upper(value.text);
      if (!contains(kMagicFormula52Formats, property_file_format_)) {
        fail(line, key,
             "'" + value.text + "' is not a PAC2002 / MF-Tyre 5.2 file (expected 'PAC2002', " +
                 "'USER' with FITTYP 6, or 'MF_05')");
      }
    }
    return;
  }
  const double number = number_of(key, value, line);
  if (key == "FITTYP") {
    fittyp_ = number;
    has_fittyp_ = true;
    if (number != 6.0 && number != 21.0) {
      fail(line, key,
           "FITTYP " + value.text + " is not a PAC2002 / MF-Tyre 5.2 file (expected 6 or 21)");
    }
    return;
  }
  if (key == "USE_MODE") {
    if (number < 0.0) {
      fail(line, key, "negative USE_MODE (mirrored characteristics) is not supported");
    }
    const double mode = std::fmod(number, 10.0);
    if (number >= 10.0 || mode != 4.0) {
      result_.warnings.push_back(file_ + ":" + std::to_string(line) + ": USE_MODE " + value.text +
                                 ": computed as 4 (combined slip, steady state; no relaxation)");
    }
    return;
  }
  const auto coefficient = std::find_if(std::begin(kCoefficients), std::end(kCoefficients),
                                        [&](const Coefficient& c) { return c.key == key; });
  if (coefficient != std::end(kCoefficients)) {
    numbers_[key] = number;
    return;
  }
  if (!contains(kUnusedNumericKeys, key)) {
    result_.warnings.push_back(file_ + ":" + std::to_string(line) + ": key '" + key + "' in [" +
                               section_ + "] is not known to the PAC2002 model, ignored");
  }
}

double Parser::unit_factor(Dimension dimension) const {
  struct Unit {
    std::string_view name;
    double to_si;
  };
  static constexpr std::array<Unit, 11> kLength = {{{"meter", 1.0},
                                                    {"metre", 1.0},
                                                    {"m", 1.0},
                                                    {"millimeter", 1e-3},
                                                    {"mm", 1e-3},
                                                    {"centimeter", 1e-2},
                                                    {"cm", 1e-2},
                                                    {"kilometer", 1e3},
                                                    {"km", 1e3},
                                                    {"inch", 0.0254},
                                                    {"foot", 0.3048}}};
  static constexpr std::array<Unit, 7> kForce = {{{"newton", 1.0},
                                                  {"n", 1.0},
                                                  {"kilonewton", 1e3},
                                                  {"kn", 1e3},
                                                  {"pound_force", 4.4482216152605},
                                                  {"lbf", 4.4482216152605},
                                                  {"kilogram_force", 9.80665}}};
  static constexpr std::array<Unit, 6> kAngle = {{{"radian", 1.0},
                                                  {"radians", 1.0},
                                                  {"rad", 1.0},
                                                  {"degree", std::numbers::pi / 180.0},
                                                  {"degrees", std::numbers::pi / 180.0},
                                                  {"deg", std::numbers::pi / 180.0}}};
  static constexpr std::array<Unit, 6> kTime = {{{"second", 1.0},
                                                 {"sec", 1.0},
                                                 {"s", 1.0},
                                                 {"millisecond", 1e-3},
                                                 {"minute", 60.0},
                                                 {"hour", 3600.0}}};
  const auto lookup = [&](const auto& table, const std::string& unit_key) {
    const auto it = units_.find(unit_key);
    if (it == units_.end()) return 1.0;  // absent [UNITS] entry: SI (reported in finish())
    for (const Unit& u : table) {
      if (u.name == it->second) return u.to_si;
    }
    fail(key_lines_.at(unit_key), unit_key, "unknown unit '" + it->second + "'");
  };
  switch (dimension) {
    case Dimension::kNone:
      return 1.0;
    case Dimension::kLength:
      return lookup(kLength, "LENGTH");
    case Dimension::kForce:
      return lookup(kForce, "FORCE");
    case Dimension::kAngle:
      return lookup(kAngle, "ANGLE");
    case Dimension::kSpeed:
      return lookup(kLength, "LENGTH") / lookup(kTime, "TIME");
  }
  return 1.0;
}

void Parser::finish() {
  for (const char* unit : {"LENGTH", "FORCE", "ANGLE", "TIME"}) {
    if (!units_.contains(unit)) {
      result_.warnings.push_back(file_ + ": [UNITS] " + unit + " absent: SI assumed");
    }
  }
  if (!has_fittyp_) {
    const bool pac2002 = property_file_format_ == "PAC2002";
    result_.warnings.push_back(
        file_ + ": FITTYP absent: PAC2002 / MF-Tyre 5.2 (6) assumed" +
        (pac2002 ? " (PROPERTY_FILE_FORMAT='PAC2002')"
                 : "; PROPERTY_FILE_FORMAT '" + property_file_format_ + "' does not say so"));
  }
  P& p = result_.parameters;
  for (const Coefficient& c : kCoefficients) {
    const auto it = numbers_.find(std::string(c.key));
    if (it == numbers_.end()) {
      std::ostringstream note;
      note << file_ << ": key '" << c.key << "' absent: default " << p.*c.member << " taken";
      result_.warnings.push_back(note.str());
      continue;
    }
    p.*c.member = it->second * unit_factor(c.dimension);
  }
  // MF-Tyre limits the curvature factors Ey, Et, Eyk to E <= 1 at run time but uses Ex and
  // Exa as they are; say which where the file asks for more at the nominal load.
  const std::array<std::pair<std::string_view, double>, 5> curvatures = {{{"PEX1", p.PEX1 * p.LEX},
                                                                          {"PEY1", p.PEY1 * p.LEY},
                                                                          {"QEZ1", p.QEZ1},
                                                                          {"REX1", p.REX1},
                                                                          {"REY1", p.REY1}}};
  for (const auto& [key, E] : curvatures) {
    if (E > 1.0) {
      std::ostringstream note;
      note << file_ << ": key '" << key << "' = " << E
           << " gives a curvature factor > 1 at FNOMIN; "
           << (key == "PEX1" || key == "REX1" ? "used as it is, as MF-Tyre does"
                                              : "clamped to 1 as MF-Tyre does");
      result_.warnings.push_back(note.str());
    }
  }
  if (const auto error = find_parameter_error(p)) {
    const std::string key(error->key);
    const auto it = key_lines_.find(key);
    if (it == key_lines_.end()) {
      throw ConfigError(file_ + ": key '" + key +
                        "' (absent or default): " + std::string(error->reason));
    }
    fail(it->second, key, std::string(error->reason));
  }
}

}  // namespace

TirFile parse_tir_text(std::string_view text, const std::string& file_name) {
  return Parser(file_name).parse(text);
}

TirFile read_tir_file(const std::filesystem::path& tir_file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(tir_file, ec)) {
    throw ConfigError(tir_file.string() + ": not a readable tire property file");
  }
  std::ifstream in(tir_file, std::ios::binary);
  if (!in) throw ConfigError(tir_file.string() + ": cannot open the tire property file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ConfigError(tir_file.string() + ": read error");
  return parse_tir_text(text.str(), tir_file.string());
}

}  // namespace hil::model
