#pragma once
// Character-level scanner of DBC text with line/column tracking. The parser
// asks for what it expects next (a name, a number, a string, a character), so
// context decides how "1-" or "12abc" is read; that is what makes sloppy real
// files (names starting with digits, ".25") parse without a token grammar.
#include <cstdint>
#include <string>
#include <string_view>

#include "hil/dbc/database.hpp"

namespace hil::dbc::detail {

// 'text', for error messages.
std::string quoted(std::string_view text);

struct Position {
  int line = 1;
  int column = 1;
};

class Scanner {
 public:
  Scanner(std::string_view text, std::string_view file_name);

  // Skips blanks, newlines and // comments.
  void skip_space();
  // Skips blanks only; returns true if the next character ends the line (or input).
  bool at_line_end();
  bool at_end() const { return pos_ >= text_.size(); }
  char peek() const { return at_end() ? '\0' : text_[pos_]; }
  Position position() const { return {line_, column()}; }
  // Column of the first non-blank character of the current line is 1 (not indented).
  bool at_line_start_unindented() const;

  bool accept(char c);                    // skips space, consumes c if it is next
  void expect(char c);                    // skips space, consumes c or throws
  bool peek_name(std::string_view name);  // next name equals name (not consumed)
  std::string_view peek_word();           // the name that follows (not consumed), or empty
  std::string_view name();                // [A-Za-z0-9_]+
  std::string_view optional_name();       // empty if no name follows on this line
  std::string string();                   // "...", with \" and \\ escapes, may span lines
  std::uint64_t unsigned_integer(std::string_view what);
  double number(std::string_view what);  // DBC real: -1, .25, 1e-3, +2.

  void skip_statement();  // up to and including the next ';' outside strings
  void skip_line();

  [[noreturn]] void fail(std::string_view expected) const;  // "expected X, found Y" here
  [[noreturn]] void fail_at(Position at, const std::string& message) const;
  std::string_view file_name() const { return file_name_; }

 private:
  int column() const { return static_cast<int>(pos_ - line_start_) + 1; }
  void advance();  // one character, tracking lines
  std::string_view number_text();
  std::string describe_next() const;
  std::string describe_next_at(std::size_t pos) const;
  [[noreturn]] void fail_token(Position at, std::size_t begin, std::string_view expected) const;

  std::string_view text_;
  std::string file_name_;
  std::size_t pos_ = 0;
  std::size_t line_start_ = 0;
  int line_ = 1;
};

}  // namespace hil::dbc::detail
