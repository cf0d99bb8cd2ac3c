// What the parser makes of well-formed and of sloppy but legitimate files.
#include <variant>

#include "test_support.hpp"

namespace hil::dbc::test {
namespace {

TEST(Parser, DefaultInterface) {
  const Database& db = default_interface();
  EXPECT_EQ(db.version, "hil-sim default interface 1.0");
  EXPECT_EQ(db.nodes, (std::vector<std::string>{"ECU", "SIM", "GW"}));
  ASSERT_EQ(db.messages.size(), 9u);
  const Message& torque = message(db, "ECU_TorqueCmd");
  EXPECT_EQ(torque.id, 256u);
  EXPECT_FALSE(torque.extended);
  EXPECT_FALSE(torque.fd);
  EXPECT_EQ(torque.length, 8u);
  EXPECT_EQ(torque.transmitter, "ECU");
  EXPECT_EQ(torque.cycle_time_ms, 10u);
  ASSERT_EQ(torque.signals.size(), 6u);
  const Signal& fl = torque.signals[0];
  EXPECT_EQ(fl.name, "TorqueCmd_FL");
  EXPECT_EQ(fl.start_bit, 0u);
  EXPECT_EQ(fl.length, 13u);
  EXPECT_EQ(fl.byte_order, ByteOrder::kIntel);
  EXPECT_EQ(fl.value_type, ValueType::kSigned);
  EXPECT_EQ(fl.factor, 0.5);
  EXPECT_EQ(fl.offset, 0.0);
  EXPECT_EQ(fl.minimum, -2000.0);
  EXPECT_EQ(fl.maximum, 2000.0);
  EXPECT_EQ(fl.unit, "Nm");
  EXPECT_EQ(fl.receivers, (std::vector<std::string>{"SIM"}));
  EXPECT_EQ(fl.comment, "Motor torque command at the front-left wheel; positive drives forward.");
  EXPECT_EQ(fl.line, 17);

  const Message& brake = message(db, "ECU_BrakeCmd");
  EXPECT_EQ(brake.signals[0].byte_order, ByteOrder::kMotorola);
  EXPECT_EQ(brake.signals[0].start_bit, 7u);
  EXPECT_EQ(message(db, "SIM_Status").cycle_time_ms, 1u);
  EXPECT_EQ(message(db, "GW_VehicleInfo").cycle_time_ms, 100u);

  const Signal* mode = message(db, "ECU_SteerCmd").find_signal("SteerCmd_Mode");
  ASSERT_NE(mode, nullptr);
  ASSERT_EQ(mode->values.size(), 3u);
  EXPECT_EQ(mode->value_text(2), "Hold");
  EXPECT_EQ(mode->value_text(3), "");
  const Signal* ambient = message(db, "GW_VehicleInfo").find_signal("AmbientTemp");
  EXPECT_EQ(ambient->start_value_raw, 120.0);
  EXPECT_EQ(std::get<std::string>(db.database_attributes.at("BusType")), "CAN");
  EXPECT_EQ(std::get<std::int64_t>(message(db, "SIM_Imu1").attributes.at("GenMsgCycleTime")), 10);
  EXPECT_NE(db.comment.find("Default interface"), std::string::npos);
  EXPECT_TRUE(db.warnings.empty());
}

TEST(Parser, SloppyRealWorldFile) {
  const Database db = parse_file(std::string(HIL_DBC_TEST_DATA) + "/sloppy.dbc");
  ASSERT_EQ(db.messages.size(), 1u);  // the independent-signals pseudo message is dropped
  const Message& m = db.messages[0];
  EXPECT_EQ(m.name, "3Speed");
  EXPECT_EQ(m.transmitter, "1stNode");
  EXPECT_EQ(m.extra_transmitters, (std::vector<std::string>{"1stNode", "Other"}));
  EXPECT_EQ(m.cycle_time_ms, 50u);  // from a BA_ without ';'
  ASSERT_EQ(m.signals.size(), 3u);
  const Signal& gear = m.signals[0];
  EXPECT_EQ(gear.name, "2ndGear");
  EXPECT_EQ(gear.comment, "comment before the message it belongs to");
  EXPECT_EQ(gear.value_text(1), "Yes");
  EXPECT_TRUE(gear.receivers.empty());  // Vector__XXX means none
  const Signal& fraction = m.signals[1];
  EXPECT_EQ(fraction.factor, 0.25);
  EXPECT_EQ(fraction.offset, -0.5);
  EXPECT_EQ(fraction.minimum, -0.5);
  EXPECT_EQ(fraction.maximum, 63.25);
  EXPECT_EQ(fraction.unit, "%");
  EXPECT_EQ(fraction.receivers, (std::vector<std::string>{"1stNode"}));
  EXPECT_EQ(m.signals[2].factor, 0.01);
  EXPECT_EQ(db.value_tables.at("OnOff").size(), 2u);
  // The BA_ without ';' and the vendor statement: each a warning naming its position.
  ASSERT_EQ(db.warnings.size(), 2u);
  EXPECT_NE(db.warnings[0].find("sloppy.dbc:25:33: missing ';' at the end of BA_"),
            std::string::npos)
      << db.warnings[0];
  EXPECT_NE(db.warnings[1].find("sloppy.dbc:26:1: unknown keyword 'FOO_BAR_'"), std::string::npos)
      << db.warnings[1];
}

TEST(Parser, MultiplexingIsResolved) {
  const Message& m = message(codec_cases(), "ExtMux");
  const Signal* sub = m.find_signal("Sub");
  EXPECT_TRUE(sub->mux.is_multiplexor);
  EXPECT_TRUE(sub->mux.is_multiplexed);
  EXPECT_EQ(sub->mux.multiplexor, "Sw");
  const Signal* z = m.find_signal("Z");
  EXPECT_EQ(z->mux.multiplexor, "Sw");
  ASSERT_EQ(z->mux.ranges.size(), 2u);
  EXPECT_EQ(z->mux.ranges[0].low, 3u);
  EXPECT_EQ(z->mux.ranges[0].high, 4u);
  EXPECT_EQ(z->mux.ranges[1].low, 6u);
  const Message& simple = message(codec_cases(), "Mux");
  EXPECT_EQ(simple.find_signal("B")->mux.multiplexor, "Mode");
  EXPECT_EQ(simple.find_signal("B")->mux.ranges[0].low, 1u);
  EXPECT_FALSE(simple.find_signal("Always")->mux.is_multiplexed);
}

TEST(Parser, ValueTypesAndFrameFormat) {
  const Message& floats = message(codec_cases(), "Floats");
  EXPECT_EQ(floats.signals[0].value_type, ValueType::kFloat32);
  EXPECT_EQ(message(codec_cases(), "Double").signals[0].value_type, ValueType::kFloat64);
  EXPECT_TRUE(message(codec_cases(), "FdBig").fd);
  EXPECT_FALSE(message(codec_cases(), "Mux").fd);
}

TEST(Parser, EmptyAndMinimalInputs) {
  EXPECT_TRUE(parse_string("").messages.empty());
  EXPECT_TRUE(parse_string("VERSION \"\"\n").messages.empty());
  const Database db = parse_string("BO_ 1 M: 0 X\n");
  ASSERT_EQ(db.messages.size(), 1u);
  EXPECT_EQ(db.messages[0].length, 0u);
}

}  // namespace
}  // namespace hil::dbc::test
