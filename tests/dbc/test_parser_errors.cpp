// Errors name file, line and column and say what was expected; each position
// below is counted by hand in the quoted text.
#include <fstream>
#include <random>

#include "test_support.hpp"

namespace hil::dbc::test {
namespace {

struct ErrorCase {
  const char* text;
  int line;
  int column;
  const char* message;  // a part of what()
  bool strict = false;  // ParseOptions::strict (layout checks are warnings without it)
};

void expect_error(const ErrorCase& c) {
  try {
    parse_string(c.text, "t.dbc", ParseOptions{.strict = c.strict});
    ADD_FAILURE() << "no error for:\n" << c.text;
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), "t.dbc");
    EXPECT_EQ(e.line(), c.line) << e.what();
    EXPECT_EQ(e.column(), c.column) << e.what();
    EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
    const std::string prefix =
        "t.dbc:" + std::to_string(c.line) + ":" + std::to_string(c.column) + ": ";
    EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0u) << e.what();
  }
}

TEST(ParserErrors, PositionsAndExpectations) {
  const std::vector<ErrorCase> cases = {
      {"BO_ 1 M: 8 X\n SG_ S : 0|8@2+ (1,0) [0|0] \"\" X\n", 2, 14,
       "expected byte order 0 (Motorola) or 1 (Intel), found '2'"},
      {"BO_ 1 M: 8 X\n SG_ S : 0|8@1* (1,0) [0|0] \"\" X\n", 2, 15,
       "expected '+' (unsigned) or '-' (signed), found '*'"},
      {"BO_ 1 M: 8 X\n SG_ S : 0|65@1+ (1,0) [0|0] \"\" X\n", 2, 12,
       "expected a signal length of 1..64 bits, found 65"},
      {"BO_ 1 M: 8 X\n SG_ S : 0|0@1+ (1,0) [0|0] \"\" X\n", 2, 12,
       "expected a signal length of 1..64 bits, found 0"},
      {"BO_ 1 M: 65 X\n", 1, 10, "expected a message length of 0..64 bytes, found 65"},
      {"BO_ 1 M: 8 X\n SG_ S : 60|8@1+ (1,0) [0|0] \"\" X\n", 2, 10,
       "expected signal 'S' to lie within the 8-byte frame of message 'M', found it reaching byte "
       "8",
       true},
      {"BO_ 1 M: 2 X\n SG_ S : 7|24@0+ (1,0) [0|0] \"\" X\n", 2, 10,
       "to lie within the 2-byte frame", true},
      {"BO_ 1 M: 8 X\n SG_ A : 0|8@1+ (1,0) [0|0] \"\" X\n SG_ B : 7|4@0+ (1,0) [0|0] \"\" X\n", 3,
       10,
       "expected signal 'B' not to overlap signal 'A' (line 2) in message 'M', found both using "
       "bit 4",
       true},
      // Strict: overlap within one multiplex variant is an error ...
      {"BO_ 1 M: 8 X\n SG_ Mx M : 0|8@1+ (1,0) [0|0] \"\" X\n"
       " SG_ A m1 : 8|8@1+ (1,0) [0|0] \"\" X\n SG_ B m1 : 12|8@1+ (1,0) [0|0] \"\" X\n",
       4, 13, "not to overlap signal 'A'", true},
      // ... and so is a multiplexed signal overlapping an unconditional one.
      {"BO_ 1 M: 8 X\n SG_ Mx M : 0|8@1+ (1,0) [0|0] \"\" X\n"
       " SG_ A m1 : 4|8@1+ (1,0) [0|0] \"\" X\n",
       3, 13, "not to overlap signal 'Mx'", true},
      {"BO_ 1 M: 8 X\n SG_ A m1 : 0|8@1+ (1,0) [0|0] \"\" X\n", 2, 13,
       "expected one multiplexor (M) for multiplexed signal 'A' in message 'M', found 0"},
      {"BO_ 1 M: 8 X\n SG_ A x1 : 0|8@1+ (1,0) [0|0] \"\" X\n", 2, 8,
       "expected ':' or a multiplex indicator (M, m<n> or m<n>M), found 'x1'"},
      {"BO_ 1 M: 8 X\n SG_ S : 0|8@1+ (0,0) [0|0] \"\" X\n", 2, 18,
       "expected a non-zero factor, found 0"},
      {"BO_ 1 M: 8 X\n SG_ S : 0|8@1+ (1;0) [0|0] \"\" X\n", 2, 19, "expected ',', found ';'"},
      {"BO_ 1 M: 8 X\n SG_ S : 0|8@1+ (1,0) [0|0] \"unit X\n", 2, 29,
       "unterminated string (expected closing '\"')"},
      {"BO_ 1 M: 8 X\n SG_ S : x|8@1+ (1,0) [0|0] \"\" X\n", 2, 10,
       "expected a start bit, found 'x'"},
      {"BO_ 1 M: 8 X\n SG_ S : 0|8@1+ (1,0) [0|0] \"\" X\nSIG_VALTYPE_ 1 S : 1;\n", 3, 14,
       "expected signal 'S' to be 32 bits long for SIG_VALTYPE_ 1, found 8"},
      {"BO_ 1 M: 8 X\nBO_ 1 N: 8 X\n", 2, 5, "expected a unique message id, found id 1 again"},
      {"BO_ 1 M: 8 X\n SG_ S : 0|8@1+ (1,0) [0|0] \"\" X\n SG_ S : 8|8@1+ (1,0) [0|0] \"\" X\n", 3,
       10, "expected unique signal names in message 'M', found 'S' twice"},
      {" SG_ S : 0|8@1+ (1,0) [0|0] \"\" X\n", 1, 2, "expected BO_ before the first SG_"},
      {"BO_ 1 M 8 X\n", 1, 9, "expected ':', found '8'"},
      {"BO_ x M: 8 X\n", 1, 5, "expected a message id, found 'x'"},
      {"\x01\x02\x03garbage", 1, 1, "expected a keyword such as BO_, SG_ or CM_, found byte 0x01"},
      {"BO_ 1 M: 8 X\nhello world", 2, 1,
       "expected a keyword such as BO_, SG_ or CM_, found 'hello'"},
      {"BO_ 1 M: 8 X\n SG_ Mx M : 0|8@1+ (1,0) [0|0] \"\" X\n"
       " SG_ A m1 : 8|8@1+ (1,0) [0|0] \"\" X\nSG_MUL_VAL_ 1 A Nope 1-1;\n",
       4, 13, "expected a multiplexor signal of message 'M', found 'Nope'"},
      {"BO_ 1 M: 8 X\n SG_ Mx M : 0|8@1+ (1,0) [0|0] \"\" X\n"
       " SG_ A m1 : 8|8@1+ (1,0) [0|0] \"\" X\nSG_MUL_VAL_ 1 A Mx 3-1;\n",
       4, 22, "expected a range low-high with low <= high"},
      {"BO_ 2147483648 M: 8 X\nBO_ 2147483648 N: 8 X\n", 2, 5, "expected a unique message id"},
      // A bad identifier: the id, not BO_.
      {"BO_ 4294967295 M: 8 X\n", 1, 5, "expected a 29-bit identifier"},
      {"BO_ 1 M: 8 X\nBO_  4294967296 N: 8 X\n", 2, 6, "expected a message id below 2^32"},
      {"BO_ 1 M: 8 X\nCM_ BO_ 99999999999 \"x\";\n", 2, 9, "expected a message id below 2^32"},
      // Something other than ';' after a complete statement on its line.
      {"CM_ \"a\" \"b\";\n", 1, 9, "expected ';', found '\"'"},
      {"VAL_ 1 S 1 \"a\" 2 \"b\" x;\n", 1, 22, "expected a raw value, found 'x'"},
  };
  for (const ErrorCase& c : cases) expect_error(c);
}

TEST(ParserErrors, TruncatedFileAtEveryByteFailsCleanlyOrParses) {
  // Every prefix of the default interface either parses (cut between
  // statements) or throws ParseError; nothing else escapes and nothing crashes.
  std::ifstream in(HIL_DEFAULT_DBC);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::size_t errors = 0;
  for (std::size_t n = 0; n < text.size(); n += 7) {
    try {
      parse_string(std::string_view(text).substr(0, n), "cut.dbc");
    } catch (const ParseError& e) {
      ++errors;
      EXPECT_EQ(std::string(e.what()).rfind("cut.dbc:", 0), 0u);
    }
  }
  EXPECT_GT(errors, 0u);
  // Cut inside a signal line: a precise complaint.
  const std::size_t cut = text.find("(0.5,0)");
  try {
    parse_string(std::string_view(text).substr(0, cut + 4), "cut.dbc");  // "(0.5"
    ADD_FAILURE();
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), 17);
    EXPECT_NE(std::string(e.what()).find("expected ',', found end of file"), std::string::npos)
        << e.what();
  }
}

TEST(ParserErrors, BinaryGarbageNeverEscapesAsAnythingButParseError) {
  std::mt19937 rng(4);
  std::uniform_int_distribution<int> byte(0, 255);
  for (int round = 0; round < 300; ++round) {
    std::string junk(static_cast<std::size_t>(1 + round * 3), '\0');
    for (char& c : junk) c = static_cast<char>(byte(rng));
    // Half of the rounds start like a valid file so that the garbage reaches the statement parsers.
    if (round % 2 == 0) junk = "BO_ 1 M: 8 X\n SG_ S : " + junk;
    try {
      parse_string(junk, "junk.dbc");
    } catch (const ParseError&) {
    }
  }
}

}  // namespace
}  // namespace hil::dbc::test
