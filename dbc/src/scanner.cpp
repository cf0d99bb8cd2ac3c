#include "scanner.hpp"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace hil::dbc::detail {
namespace {

// ASCII letters, digits and '_' (a table: std::isalnum is a library call per character).
constexpr std::array<bool, 256> kNameChars = [] {
  std::array<bool, 256> table{};
  for (int c = 0; c < 256; ++c) {
    table[static_cast<std::size_t>(c)] = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                                         (c >= '0' && c <= '9') || c == '_';
  }
  return table;
}();
bool is_name_char(char c) { return kNameChars[static_cast<unsigned char>(c)]; }
bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

}  // namespace

std::string quoted(std::string_view text) {
  std::string out(1, '\'');
  out.append(text);
  out.push_back('\'');
  return out;
}

Scanner::Scanner(std::string_view text, std::string_view file_name)
    : text_(text), file_name_(file_name) {
  // A UTF-8 byte order mark is common in files saved by Windows editors.
  if (text_.starts_with("\xEF\xBB\xBF")) {
    pos_ = line_start_ = 3;
  }
}

void Scanner::advance() {
  if (text_[pos_] == '\n') {
    ++line_;
    line_start_ = pos_ + 1;
  }
  ++pos_;
}

void Scanner::skip_space() {
  while (!at_end()) {
    const char c = text_[pos_];
    if (is_blank(c) || c == '\n') {
      advance();
    } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '/') {
      skip_line();
    } else {
      return;
    }
  }
}

bool Scanner::at_line_end() {
  while (!at_end() && is_blank(text_[pos_])) advance();
  return at_end() || text_[pos_] == '\n';
}

bool Scanner::at_line_start_unindented() const { return pos_ == line_start_; }

bool Scanner::accept(char c) {
  skip_space();
  if (peek() != c) return false;
  advance();
  return true;
}

void Scanner::expect(char c) {
  if (!accept(c)) fail(std::string("'") + c + "'");
}

bool Scanner::peek_name(std::string_view name_text) {
  skip_space();
  if (text_.substr(pos_, name_text.size()) != name_text) return false;
  const std::size_t end = pos_ + name_text.size();
  return end >= text_.size() || !is_name_char(text_[end]);
}

std::string_view Scanner::peek_word() {
  skip_space();
  std::size_t end = pos_;
  while (end < text_.size() && is_name_char(text_[end])) ++end;
  return text_.substr(pos_, end - pos_);
}

std::string_view Scanner::name() {
  skip_space();
  const std::size_t begin = pos_;
  while (!at_end() && is_name_char(text_[pos_])) advance();
  if (pos_ == begin) fail("a name");
  return text_.substr(begin, pos_ - begin);
}

std::string_view Scanner::optional_name() {
  if (at_line_end()) return {};
  if (!is_name_char(peek())) return {};
  return name();
}

std::string Scanner::string() {
  skip_space();
  if (peek() != '"') fail("a string in double quotes");
  const Position open = position();
  advance();
  std::string out;
  while (true) {
    if (at_end()) fail_at(open, "unterminated string (expected closing '\"')");
    const char c = text_[pos_];
    if (c == '"') {
      advance();
      return out;
    }
    if (c == '\\' && pos_ + 1 < text_.size() &&
        (text_[pos_ + 1] == '"' || text_[pos_ + 1] == '\\')) {
      advance();
    }
    out.push_back(text_[pos_]);
    advance();
  }
}

std::string_view Scanner::number_text() {
  skip_space();
  const std::size_t begin = pos_;
  auto digit_at = [&](std::size_t i) {
    return i < text_.size() && std::isdigit(static_cast<unsigned char>(text_[i])) != 0;
  };
  std::size_t i = pos_;
  if (i < text_.size() && (text_[i] == '-' || text_[i] == '+')) ++i;
  if (i + 1 < text_.size() && text_[i] == '0' && (text_[i + 1] == 'x' || text_[i + 1] == 'X')) {
    i += 2;
    while (i < text_.size() && std::isxdigit(static_cast<unsigned char>(text_[i])) != 0) ++i;
  } else {
    while (digit_at(i)) ++i;
    if (i < text_.size() && text_[i] == '.') {
      ++i;
      while (digit_at(i)) ++i;
    }
    if (i < text_.size() && (text_[i] == 'e' || text_[i] == 'E')) {
      std::size_t j = i + 1;
      if (j < text_.size() && (text_[j] == '-' || text_[j] == '+')) ++j;
      if (digit_at(j)) {
        i = j;
        while (digit_at(i)) ++i;
      }
    }
  }
  while (pos_ < i) advance();
  return text_.substr(begin, pos_ - begin);
}

std::uint64_t Scanner::unsigned_integer(std::string_view what) {
  skip_space();
  const Position at = position();
  const std::size_t begin = pos_;
  std::string_view t = number_text();
  std::uint64_t value = 0;
  int base = 10;
  if (t.starts_with("0x") || t.starts_with("0X")) {
    t.remove_prefix(2);
    base = 16;
  }
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value, base);
  if (t.empty() || ec != std::errc() || end != t.data() + t.size() ||
      (!at_end() && is_name_char(peek()))) {
    fail_token(at, begin, what);
  }
  return value;
}

double Scanner::number(std::string_view what) {
  skip_space();
  const Position at = position();
  const std::size_t begin = pos_;
  std::string_view t = number_text();
  if (t.starts_with('+')) t.remove_prefix(1);
  double value = 0.0;
  std::from_chars_result r{};
  if (t.starts_with("0x") || t.starts_with("0X") || t.starts_with("-0x") || t.starts_with("-0X")) {
    const bool negative = t.starts_with('-');
    std::string_view digits = t.substr(negative ? 3 : 2);
    std::uint64_t v = 0;
    r = std::from_chars(digits.data(), digits.data() + digits.size(), v, 16);
    if (digits.empty() || r.ec != std::errc() || r.ptr != digits.data() + digits.size()) {
      fail_token(at, begin, what);
    }
    value = negative ? -static_cast<double>(v) : static_cast<double>(v);
  } else {
    r = std::from_chars(t.data(), t.data() + t.size(), value);
    if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size()) {
      fail_token(at, begin, what);
    }
  }
  if (!std::isfinite(value) || (!at_end() && is_name_char(peek()))) fail_token(at, begin, what);
  return value;
}

void Scanner::skip_statement() {
  while (!at_end()) {
    const char c = text_[pos_];
    if (c == '"') {
      string();
      continue;
    }
    advance();
    if (c == ';') return;
  }
}

void Scanner::skip_line() {
  while (!at_end() && text_[pos_] != '\n') advance();
}

std::string Scanner::describe_next() const { return describe_next_at(pos_); }

std::string Scanner::describe_next_at(std::size_t pos) const {
  if (pos >= text_.size()) return "end of file";
  const char c = text_[pos];
  if (c == '\n' || c == '\r') return "end of line";
  const auto uc = static_cast<unsigned char>(c);
  if (uc < 0x20 || uc >= 0x7F) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "byte 0x%02X", uc);
    return buf;
  }
  if (is_name_char(c) || c == '-' || c == '+' || c == '.') {
    std::size_t end = pos + 1;
    while (end < text_.size() && end - pos < 32 &&
           (is_name_char(text_[end]) || text_[end] == '.')) {
      ++end;
    }
    return quoted(text_.substr(pos, end - pos));
  }
  return quoted(std::string_view(&c, 1));
}

void Scanner::fail(std::string_view expected) const {
  throw ParseError(file_name_, line_, column(),
                   "expected " + std::string(expected) + ", found " + describe_next());
}

void Scanner::fail_token(Position at, std::size_t begin, std::string_view expected) const {
  // The token runs from begin over number and name characters.
  std::size_t end = begin;
  while (end < text_.size() && end - begin < 32 &&
         (is_name_char(text_[end]) || text_[end] == '.' ||
          ((text_[end] == '-' || text_[end] == '+') && end == begin))) {
    ++end;
  }
  const std::string found =
      end == begin ? describe_next_at(begin) : quoted(text_.substr(begin, end - begin));
  throw ParseError(file_name_, at.line, at.column,
                   "expected " + std::string(expected) + ", found " + found);
}

void Scanner::fail_at(Position at, const std::string& message) const {
  throw ParseError(file_name_, at.line, at.column, message);
}

}  // namespace hil::dbc::detail
