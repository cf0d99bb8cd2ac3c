// Layouts that real DBC files have and that must load: node lists over several
// lines, Vector's pseudo message under any id, aliased (overlapping) signals,
// and sloppiness that is tolerated with a warning. Expected warnings and
// positions are counted by hand in the files under data/real_world.
#include "test_support.hpp"

namespace hil::dbc::test {
namespace {

std::string real_world(std::string_view name) {
  return std::string(HIL_DBC_TEST_DATA) + "/real_world/" + std::string(name);
}

// The warnings with the directory stripped: "file.dbc:line:column: text".
std::vector<std::string> warnings_of(const Database& db) {
  std::vector<std::string> out;
  for (const std::string& w : db.warnings) out.push_back(w.substr(w.rfind('/') + 1));
  return out;
}

TEST(RealWorld, NodeListOverSeveralLines) {
  const Database db = parse_file(real_world("multiline_nodes.dbc"));
  EXPECT_EQ(db.nodes, (std::vector<std::string>{"A", "B"}));
  ASSERT_EQ(db.messages.size(), 1u);
  EXPECT_EQ(db.messages[0].name, "M");
  ASSERT_EQ(db.messages[0].signals.size(), 1u);
  EXPECT_EQ(db.messages[0].signals[0].receivers, (std::vector<std::string>{"B"}));
  ASSERT_EQ(db.value_tables.count("OnOff"), 1u);
  EXPECT_EQ(db.value_tables.at("OnOff").size(), 2u);
  EXPECT_TRUE(db.warnings.empty());
  // The exact text: nodes on indented lines, then the message.
  const Database inline_db =
      parse_string("BU_:\n\tA\n\tB\n\nBO_ 1 M: 8 A\n SG_ S : 0|8@1+ (1,0) [0|0] \"\" B");
  EXPECT_EQ(inline_db.nodes, (std::vector<std::string>{"A", "B"}));
  ASSERT_EQ(inline_db.messages.size(), 1u);
  // Commas, an empty list, and a list running into an unindented keyword.
  EXPECT_EQ(parse_string("BU_: A, B ,C\n").nodes, (std::vector<std::string>{"A", "B", "C"}));
  const Database empty = parse_string("BU_:\nBO_ 1 M: 1 X\n");
  EXPECT_TRUE(empty.nodes.empty());
  EXPECT_EQ(empty.messages.size(), 1u);
}

TEST(RealWorld, IndependentSignalsMessageByNameWhateverItsId) {
  const Database db = parse_file(real_world("independent_signals.dbc"));
  ASSERT_EQ(db.messages.size(), 1u);
  EXPECT_EQ(db.messages[0].name, "Real");
  // Its CM_, BA_ and VAL_ are dropped with it, silently, as the message itself.
  EXPECT_TRUE(db.warnings.empty()) << db.warnings.front();
  for (const char* id : {"3221225472", "1073741824", "2147483648", "5"}) {
    const Database other = parse_string(std::string("BO_ ") + id +
                                        " VECTOR__INDEPENDENT_SIG_MSG: 0 Vector__XXX\n"
                                        " SG_ Orphan : 0|8@1+ (1,0) [0|0] \"\" Vector__XXX\n");
    EXPECT_TRUE(other.messages.empty()) << id;
    EXPECT_TRUE(other.warnings.empty()) << id;
  }
}

TEST(RealWorld, OverlappingSignalsWarnAndDecodeBoth) {
  const Database db = parse_file(real_world("overlapping_signals.dbc"));
  EXPECT_EQ(warnings_of(db),
            (std::vector<std::string>{
                "overlapping_signals.dbc:7:14: signal 'Speed' overlaps signal 'SpeedRaw' (line 6) "
                "in message 'Speed' at bit 0: both are decoded",
                "overlapping_signals.dbc:8:18: signal 'SpeedHigh' overlaps signal 'SpeedRaw' "
                "(line 6) in message 'Speed' at bit 8: both are decoded",
                "overlapping_signals.dbc:8:18: signal 'SpeedHigh' overlaps signal 'Speed' (line 7) "
                "in message 'Speed' at bit 8: both are decoded"}));
  const MessageCodec codec(message(db, "Speed"));
  const Decoded d = decode(codec, {0x34, 0x12, 0, 0, 0x5A, 0, 0, 0});
  EXPECT_EQ(d.result.decoded, 4u);
  EXPECT_EQ(d.at(codec, "SpeedRaw"), 0x1234);
  EXPECT_DOUBLE_EQ(d.at(codec, "Speed"), 46.60);
  EXPECT_EQ(d.at(codec, "SpeedHigh"), 0x12);
  EXPECT_EQ(d.at(codec, "Flags"), 0x5A);
  // Encode writes the signals in file order: on shared bits the later one wins
  // (not an OR of both).
  std::vector<std::uint8_t> data(8);
  const std::vector<double> phys = {1.0, 2.0, 0x12, 0x5A};  // raw 1, raw 200, raw 0x12
  codec.encode(phys, data);
  EXPECT_EQ(data, (std::vector<std::uint8_t>{0xC8, 0x12, 0, 0, 0x5A, 0, 0, 0}));
}

void expect_strict_error(std::string_view file, int line, int column, std::string_view text) {
  try {
    parse_file(real_world(file), ParseOptions{.strict = true});
    ADD_FAILURE() << file;
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), line);
    EXPECT_EQ(e.column(), column);
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

TEST(RealWorld, StrictMakesOverlapAndSignalsPastTheFrameErrors) {
  const ParseOptions strict{.strict = true};
  expect_strict_error("overlapping_signals.dbc", 7, 14,
                      "expected signal 'Speed' not to overlap signal 'SpeedRaw' (line 6) in "
                      "message 'Speed', found both using bit 0");
  expect_strict_error("sloppy_statements.dbc", 8, 13,
                      "expected signal 'Past' to lie within the 8-byte frame");
  // Signals of different multiplex variants share bits legitimately, strict or not.
  const Database mux = parse_string(
      "BO_ 1 M: 8 X\n SG_ Mx M : 0|8@1+ (1,0) [0|0] \"\" X\n"
      " SG_ A m1 : 8|8@1+ (1,0) [0|0] \"\" X\n SG_ B m2 : 8|8@1+ (1,0) [0|0] \"\" X\n",
      "mux.dbc", strict);
  EXPECT_TRUE(mux.warnings.empty());
}

TEST(RealWorld, EveryToleratedSloppinessIsAWarningAtItsPosition) {
  const Database db = parse_file(real_world("sloppy_statements.dbc"));
  EXPECT_EQ(warnings_of(db),
            (std::vector<std::string>{
                "sloppy_statements.dbc:10:42: missing ';' at the end of CM_ (taken as ended)",
                "sloppy_statements.dbc:11:5: CM_ SG_ 100 without a signal name: comment ignored",
                "sloppy_statements.dbc:12:5: CM_ 100 without BO_: taken as the comment of message "
                "100",
                "sloppy_statements.dbc:13:28: missing ';' at the end of VAL_ (taken as ended)",
                "sloppy_statements.dbc:15:19: missing ';' at the end of VAL_ (taken as ended)",
                "sloppy_statements.dbc:8:13: signal 'Past' reaches byte 8, past the 8-byte frame "
                "of message 'M': never decoded nor encoded"}));
  const Message& m = message(db, "M");
  EXPECT_EQ(m.comment, "comment without BO_");
  EXPECT_EQ(m.find_signal("S")->comment, "comment without semicolon");
  EXPECT_EQ(m.find_signal("S")->value_text(1), "One");
  EXPECT_EQ(m.find_signal("T")->value_text(2), "Two");
  EXPECT_EQ(m.cycle_time_ms, std::nullopt);  // the BA_DEF_ after the open VAL_ was read
  // The signal past the frame is absent from every decode and never written.
  const MessageCodec codec(m);
  const Decoded d = decode(codec, {1, 2, 3, 4, 5, 6, 7, 8});
  EXPECT_EQ(d.result.decoded, 2u);
  EXPECT_EQ(d.result.missing, 1u);
  EXPECT_FALSE(d.is_valid(codec, "Past"));
  std::vector<std::uint8_t> long_frame(64, 0xFF);
  EXPECT_FALSE(decode(codec, long_frame).is_valid(codec, "Past"));
  std::vector<std::uint8_t> data(8, 0xEE);
  codec.encode(std::vector<double>{1, 2, 0xFFFF}, data);
  EXPECT_EQ(data, (std::vector<std::uint8_t>{1, 2, 0, 0, 0, 0, 0, 0}));
}

TEST(RealWorld, MissingSemicolonIsReportedOnItsOwnLine) {
  // Each list statement without ';' ends at the next keyword; the warning
  // points just past its last item, not at the statement that follows.
  const Database db = parse_string(
      "BO_ 1 M: 8 X\n SG_ Mx M : 0|8@1+ (1,0) [0|0] \"\" X\n"
      " SG_ A m1 : 8|8@1+ (1,0) [0|0] \"\" X\n"
      "BO_TX_BU_ 1 : X,Y\n"
      "SG_MUL_VAL_ 1 A Mx 1-2\n"
      "BA_DEF_ BO_ \"Kind\" ENUM \"a\",\"b\"\n"
      "BA_ \"Kind\" BO_ 1 1",
      "t.dbc");
  EXPECT_EQ(db.warnings,
            (std::vector<std::string>{"t.dbc:4:18: missing ';' at the end of BO_TX_BU_ (taken as ended)",
                                      "t.dbc:5:23: missing ';' at the end of SG_MUL_VAL_ (taken as "
                                      "ended)",
                                      "t.dbc:6:32: missing ';' at the end of BA_DEF_ (taken as ended)",
                                      "t.dbc:7:19: missing ';' at the end of BA_ (taken as ended)"}));
  const Message& m = db.messages[0];
  EXPECT_EQ(m.extra_transmitters, (std::vector<std::string>{"X", "Y"}));
  EXPECT_EQ(m.find_signal("A")->mux.ranges[0].high, 2u);
  EXPECT_EQ(std::get<std::string>(m.attributes.at("Kind")), "b");
}

}  // namespace
}  // namespace hil::dbc::test
