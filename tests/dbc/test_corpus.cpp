// The corpus of awkward DBC layouts (data/corpus): every file loads with the
// messages, signals and warnings that data/corpus/expected.txt lists for it
// (written from reading the files), and a few values that only a correct
// reading of the odd syntax yields.
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "test_support.hpp"

namespace hil::dbc::test {
namespace {

const std::filesystem::path kCorpus = std::filesystem::path(HIL_DBC_TEST_DATA) / "corpus";

struct Expected {
  std::size_t messages = 0;
  std::size_t signals = 0;
  std::vector<std::string> warnings;
};

std::map<std::string, Expected> expected_files() {
  std::ifstream in(kCorpus / "expected.txt");
  std::map<std::string, Expected> out;
  Expected* current = nullptr;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (line.starts_with("  ")) {
      if (current != nullptr) current->warnings.push_back(line.substr(2));
      continue;
    }
    std::istringstream fields(line);
    std::string name;
    Expected e;
    fields >> name >> e.messages >> e.signals;
    current = &(out[name] = e);
  }
  return out;
}

Database load(std::string_view name) { return parse_file(kCorpus / std::string(name)); }

TEST(Corpus, EveryFileLoadsWithItsExpectedWarnings) {
  const auto expected = expected_files();
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kCorpus)) {
    if (entry.path().extension() != ".dbc") continue;
    ++files;
    const std::string name = entry.path().filename().string();
    SCOPED_TRACE(name);
    const auto it = expected.find(name);
    ASSERT_NE(it, expected.end()) << "not listed in expected.txt";
    const Database db = parse_file(entry.path());
    std::size_t signals = 0;
    for (const Message& m : db.messages) signals += m.signals.size();
    EXPECT_EQ(db.messages.size(), it->second.messages);
    EXPECT_EQ(signals, it->second.signals);
    std::vector<std::string> warnings;
    for (const std::string& w : db.warnings) warnings.push_back(w.substr(w.rfind('/') + 1));
    EXPECT_EQ(warnings, it->second.warnings);
  }
  EXPECT_EQ(files, expected.size());
}

TEST(Corpus, OddWhitespaceBomAndCrlf) {
  const Database db = load("bom_crlf_whitespace.dbc");
  EXPECT_EQ(db.version, "1.2");
  EXPECT_EQ(db.nodes, (std::vector<std::string>{"Engine", "Brake", "Dash"}));
  const Message& engine = message(db, "EngineData");
  EXPECT_EQ(engine.id, 291u);
  EXPECT_EQ(engine.transmitter, "Engine");
  EXPECT_EQ(engine.cycle_time_ms, 10u);
  EXPECT_EQ(engine.comment, "Engine data, sent every 10 ms");
  const Signal& speed = engine.signals[0];
  EXPECT_EQ(speed.factor, 0.125);
  EXPECT_EQ(speed.maximum, 8191.875);
  EXPECT_EQ(speed.unit, "rpm");
  EXPECT_EQ(speed.receivers, (std::vector<std::string>{"Dash", "Brake"}));
  const Signal& temp = engine.signals[1];
  EXPECT_EQ(temp.value_type, ValueType::kSigned);
  EXPECT_EQ(temp.offset, -40.0);
  EXPECT_EQ(temp.unit, "degC");
  EXPECT_EQ(engine.signals[2].value_text(250), "Open");
  EXPECT_TRUE(engine.signals[2].receivers.empty());
  const Message& j1939 = message(db, "J1939Like");
  EXPECT_TRUE(j1939.extended);
  EXPECT_EQ(j1939.id, 0x18FEF1FEu);
}

TEST(Corpus, Latin1BytesInStringsAreKeptAsWritten) {
  const Database db = load("latin1_comments.dbc");
  EXPECT_EQ(db.comment, "Datenbank f\xfcr den Pr\xfc"
                        "fstand");
  const Message& m = message(db, "Motor");
  EXPECT_EQ(m.comment, "Nachricht des Motorsteuerger\xe4ts (\xa9 2019)");
  EXPECT_EQ(m.signals[1].unit, "\xb0"
                               "C");
  EXPECT_EQ(m.signals[1].comment, "\xd6ltemperatur in \xb0"
                                  "C,\ngemessen am Sumpf");
  EXPECT_EQ(m.signals[0].value_text(0), "Motor aus \xbb Stillstand");
}

TEST(Corpus, AttributesOnEveryObjectType) {
  const Database db = load("attributes_everywhere.dbc");
  EXPECT_EQ(std::get<std::string>(db.database_attributes.at("DBName")), "Corpus");
  EXPECT_EQ(std::get<std::int64_t>(db.database_attributes.at("Baudrate")), 1000000000);
  const Message& status = message(db, "Status");
  const Message& other = message(db, "Other");
  EXPECT_EQ(status.cycle_time_ms, 20u);
  EXPECT_EQ(other.cycle_time_ms, 100u);  // the BA_DEF_DEF_ default
  EXPECT_EQ(std::get<std::int64_t>(status.attributes.at("GenMsgDelayTime")), 0x20);
  EXPECT_EQ(std::get<std::string>(other.attributes.at("GenMsgSendType")), "IfActive");
  EXPECT_TRUE(other.fd);  // VFrameFormat index 4: StandardCAN_FD
  EXPECT_FALSE(status.fd);
  const Signal& level = *status.find_signal("Level");
  EXPECT_EQ(level.start_value_raw, 100.0);
  EXPECT_EQ(std::get<double>(level.attributes.at("GenSigScale")), 0.25);
  EXPECT_EQ(status.find_signal("Mode")->start_value_raw, 0.0);  // default
}

TEST(Corpus, ExtendedMultiplexingWithRangesOverSeveralLines) {
  const Database db = load("multiplexing.dbc");
  const Message& m = message(db, "Diag");
  const Signal* temp = m.find_signal("Temp");
  EXPECT_EQ(temp->mux.multiplexor, "Sub");
  ASSERT_EQ(temp->mux.ranges.size(), 2u);
  EXPECT_EQ(temp->mux.ranges[1].low, 40u);
  EXPECT_EQ(temp->mux.ranges[1].high, 49u);
  const MessageCodec codec(m);
  // Service 1, Sub 45: Temp (raw 100 -> 60 degC) only.
  const Decoded d = decode(codec, {1, 45, 0x10, 0x27, 100, 0, 0, 0});
  EXPECT_TRUE(d.is_valid(codec, "Temp"));
  EXPECT_EQ(d.at(codec, "Temp"), 60.0);
  EXPECT_FALSE(d.is_valid(codec, "Voltage"));
  EXPECT_FALSE(d.is_valid(codec, "Serial"));
  // Service 1, Sub 21: Voltage 0x2710 = 10000 mV.
  const Decoded v = decode(codec, {1, 21, 0x10, 0x27, 100, 0, 0, 0});
  EXPECT_DOUBLE_EQ(v.at(codec, "Voltage"), 10.0);
  EXPECT_FALSE(v.is_valid(codec, "Temp"));
  // Service 3: the 56-bit serial over bytes 1..7.
  const Decoded s = decode(codec, {3, 1, 0, 0, 0, 0, 0, 0});
  EXPECT_TRUE(s.is_valid(codec, "Serial"));
  EXPECT_FALSE(s.is_valid(codec, "Sub"));
  EXPECT_EQ(s.at(codec, "Serial"), 1.0);
}

TEST(Corpus, NamesStartingWithDigitsAndShortNumbers) {
  const Database db = load("names_and_numbers.dbc");
  EXPECT_EQ(db.nodes, (std::vector<std::string>{"1stEcu", "2ndEcu"}));
  const Message& m = message(db, "4WheelDrive");
  const Signal& load_signal = *m.find_signal("3rd_Axle_Load");
  EXPECT_EQ(load_signal.factor, 0.25);
  EXPECT_EQ(load_signal.offset, -0.5);
  const Signal& ratio = *m.find_signal("Ratio");
  EXPECT_EQ(ratio.factor, 1e-3);
  EXPECT_EQ(ratio.offset, 1.0);
  EXPECT_EQ(m.find_signal("Big")->maximum, 16777215.0);
  const Signal& neg = *m.find_signal("Neg");
  EXPECT_EQ(neg.factor, -0.5);
  EXPECT_EQ(neg.value_text(-128), "Lowest");
  EXPECT_EQ(m.find_signal("1stGear")->value_text(1), "on");
  const Message& j = message(db, "1939Frame");
  EXPECT_TRUE(j.extended);
  EXPECT_EQ(j.id, 0x300u);
  EXPECT_EQ(j.signals[0].maximum, 18446744073709551616.0);
}

TEST(Corpus, SectionsOverSeveralLines) {
  const Database db = load("multiline_sections.dbc");
  EXPECT_EQ(db.nodes, (std::vector<std::string>{"Body", "Chassis", "Powertrain"}));
  EXPECT_EQ(db.value_tables.at("Gears").size(), 4u);
  const Message& m = message(db, "Gearbox");
  EXPECT_EQ(m.extra_transmitters, (std::vector<std::string>{"Powertrain", "Chassis"}));
  EXPECT_EQ(m.comment, "First line of the comment,\nsecond line,\nthird line");
  EXPECT_EQ(m.signals[0].value_text(3), "Drive");
  EXPECT_EQ(m.signals[1].receivers, (std::vector<std::string>{"Body", "Chassis"}));
}

}  // namespace
}  // namespace hil::dbc::test
