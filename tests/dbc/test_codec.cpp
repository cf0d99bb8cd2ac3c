// Hand-computed frames: each expected byte below is worked out from the DBC
// bit numbering (Intel: LSB at the start bit, rising; Motorola: MSB at the
// start bit, sawtooth to bit 7 of the next byte), not taken from the codec.
#include <cmath>
#include <cstring>
#include <limits>

#include "test_support.hpp"

namespace hil::dbc::test {
namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes encode(const MessageCodec& codec, const std::vector<double>& phys,
             EncodeResult* out = nullptr) {
  Bytes data(codec.message().length, 0xA5);  // encode must overwrite everything
  const EncodeResult r = codec.encode(phys, data);
  if (out != nullptr) *out = r;
  return data;
}

TEST(Codec, IntelAndMotorolaAcrossByteBoundaries) {
  const MessageCodec codec(message(codec_cases(), "Layout"));
  // IntelCross 4|12@1+ = 0xABC: low nibble 0xC in byte0 bits 4..7, 0xAB in byte1.
  // MotoCross 23|12@0+ = 0xABC: MSB at byte2 bit7: byte2 = 0xAB, byte3 bits 7..4 = 0xC.
  // IntelSigned 32|10@1- = -3: 10-bit two's complement 0x3FD: byte4 = 0xFD, byte5 bits 0..1 = 3.
  // OneBit 42|1@1+ = 1: byte5 bit 2.  MotoSigned 55|8@0- raw -128 = 0x80 in byte6:
  // phys = -128 * 0.5 - 10 = -74.  MotoNibble 59|4@0+ = 5: byte7 bits 3..0.
  const Bytes frame = {0xC0, 0xAB, 0xAB, 0xC0, 0xFD, 0x07, 0x80, 0x05};
  const Decoded d = decode(codec, frame);
  EXPECT_EQ(d.result.decoded, 6u);
  EXPECT_EQ(d.result.missing, 0u);
  EXPECT_EQ(d.at(codec, "IntelCross"), 0xABC);
  EXPECT_EQ(d.at(codec, "MotoCross"), 0xABC);
  EXPECT_EQ(d.at(codec, "IntelSigned"), -3);
  EXPECT_EQ(d.at(codec, "OneBit"), 1);
  EXPECT_EQ(d.at(codec, "MotoSigned"), -74.0);
  EXPECT_EQ(d.at(codec, "MotoNibble"), 5);
  EXPECT_EQ(encode(codec, d.phys), frame);
}

TEST(Codec, ZeroLengthMessageEncodesAndDecodesNothingFromAnEmptySpan) {
  const Database db = parse_string("BO_ 1 Empty: 0 TX\n");
  const MessageCodec codec(db.messages.at(0));
  std::vector<double> phys(codec.signal_count());
  std::vector<std::uint8_t> valid(codec.signal_count());
  const EncodeResult encoded = codec.encode(phys, std::span<std::uint8_t>{});
  EXPECT_FALSE(encoded.short_buffer);
  EXPECT_EQ(codec.decode(std::span<const std::uint8_t>{}, phys, valid).decoded, 0U);
}

TEST(Codec, MotorolaStartingMidByte) {
  // MotoTen 3|10@0+ = 0x2AB = 0b10'1010'1011: the 4 MSBs 0xA in byte0 bits 3..0,
  // the 6 LSBs 0b101011 in byte1 bits 7..2 = 0xAC.
  const MessageCodec codec(message(codec_cases(), "MotoShort"));
  const Decoded d = decode(codec, {0x0A, 0xAC});
  EXPECT_EQ(d.at(codec, "MotoTen"), 0x2AB);
  EXPECT_EQ(encode(codec, {0x2AB}), (Bytes{0x0A, 0xAC}));
}

TEST(Codec, SixtyFourBitSignals) {
  const MessageCodec intel(message(codec_cases(), "WideIntel"));
  const MessageCodec moto(message(codec_cases(), "WideMoto"));
  const Bytes le = {0xEF, 0xCD, 0xAB, 0x89, 0x67, 0x45, 0x23, 0x01};
  const Bytes be = {0x01, 0x23, 0x45, 0x67, 0x89, 0xAB, 0xCD, 0xEF};
  EXPECT_EQ(intel.decode_raw(le, 0), 0x0123456789ABCDEFull);
  EXPECT_EQ(moto.decode_raw(be, 0), 0x0123456789ABCDEFull);
  Bytes out(8, 0);
  intel.encode_raw(0x0123456789ABCDEFull, 0, out);
  EXPECT_EQ(out, le);
  moto.encode_raw(0x0123456789ABCDEFull, 0, out);
  EXPECT_EQ(out, be);

  const MessageCodec s64(message(codec_cases(), "WideSigned"));
  const Bytes all_ones(8, 0xFF);
  EXPECT_EQ(decode(s64, all_ones).phys[0], -1.0);
  EXPECT_EQ(encode(s64, {-1.0}), all_ones);
  // 2^63 does not fit a signed 64-bit raw value: saturated to INT64_MAX, not wrapped.
  EncodeResult r;
  EXPECT_EQ(encode(s64, {9.3e18}, &r), (Bytes{0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0x7F}));
  EXPECT_EQ(r.saturated, 1u);
  EXPECT_EQ(encode(s64, {-9.3e18}, &r), (Bytes{0, 0, 0, 0, 0, 0, 0, 0x80}));
  EXPECT_EQ(r.saturated, 1u);
}

TEST(Codec, IeeeFloatAndDouble) {
  const MessageCodec floats(message(codec_cases(), "Floats"));
  // 1.5f = 0x3FC00000 (sign 0, exponent 127, mantissa 0x400000).
  // F32M has factor 2, offset 1: raw 1.5f -> phys 4.
  const Bytes frame = {0x00, 0x00, 0xC0, 0x3F, 0x3F, 0xC0, 0x00, 0x00};
  const Decoded d = decode(floats, frame);
  EXPECT_EQ(d.at(floats, "F32I"), 1.5);
  EXPECT_EQ(d.at(floats, "F32M"), 4.0);
  EXPECT_EQ(encode(floats, {1.5, 4.0}), frame);

  const MessageCodec dbl(message(codec_cases(), "Double"));
  // -2.5 = 0xC004000000000000 (sign 1, exponent 1024, mantissa 0x4000000000000).
  const Bytes dframe = {0, 0, 0, 0, 0, 0, 0x04, 0xC0};
  EXPECT_EQ(decode(dbl, dframe).phys[0], -2.5);
  EXPECT_EQ(encode(dbl, {-2.5}), dframe);
}

TEST(Codec, SimpleMultiplexing) {
  const MessageCodec codec(message(codec_cases(), "Mux"));
  const Decoded d = decode(codec, {0x01, 0x11, 0x22, 0, 0, 0, 0, 0x77});
  EXPECT_EQ(d.at(codec, "Mode"), 1);
  EXPECT_FALSE(d.is_valid(codec, "A"));
  EXPECT_TRUE(d.is_valid(codec, "B"));
  EXPECT_EQ(d.at(codec, "B"), 0x11);
  EXPECT_EQ(d.at(codec, "C"), 0x22);
  EXPECT_EQ(d.at(codec, "Always"), 0x77);
  EXPECT_EQ(d.result.decoded, 4u);
  EXPECT_EQ(d.result.missing, 0u);

  // Mode 0 selects A (16 bits over bytes 1..2); B and C are not written.
  const auto a = *codec.signal_index("A");
  std::vector<double> phys(codec.signal_count(), 0.0);
  phys[*codec.signal_index("Mode")] = 0;
  phys[a] = 0x1234;
  phys[*codec.signal_index("B")] = 0xFF;
  phys[*codec.signal_index("Always")] = 9;
  EXPECT_EQ(encode(codec, phys), (Bytes{0x00, 0x34, 0x12, 0, 0, 0, 0, 0x09}));
}

TEST(Codec, ExtendedMultiplexingCascadedAndRanges) {
  const MessageCodec codec(message(codec_cases(), "ExtMux"));
  // Sw = 1 selects Sub; Sub = 2 (range 2-3) selects X.
  Decoded d = decode(codec, {0x21, 0xAA, 0, 0, 0, 0, 0, 0});
  EXPECT_TRUE(d.is_valid(codec, "Sub"));
  EXPECT_TRUE(d.is_valid(codec, "X"));
  EXPECT_EQ(d.at(codec, "X"), 0xAA);
  EXPECT_FALSE(d.is_valid(codec, "Y"));
  EXPECT_FALSE(d.is_valid(codec, "Z"));
  // Sw = 1, Sub = 5 selects Y.
  d = decode(codec, {0x51, 0x99, 0, 0, 0, 0, 0, 0});
  EXPECT_TRUE(d.is_valid(codec, "Y"));
  EXPECT_EQ(d.at(codec, "Y"), 0x99);
  EXPECT_FALSE(d.is_valid(codec, "X"));
  // Sw = 3 (range 3-4) selects Z; Sub is inactive, and so is everything under it,
  // although its bits happen to read 3.
  d = decode(codec, {0x33, 0x34, 0x12, 0, 0, 0, 0, 0});
  EXPECT_FALSE(d.is_valid(codec, "Sub"));
  EXPECT_FALSE(d.is_valid(codec, "X"));
  EXPECT_TRUE(d.is_valid(codec, "Z"));
  EXPECT_EQ(d.at(codec, "Z"), 0x1234);
  // Sw = 6 (second range) selects Z as well; Sw = 5 selects nothing but Sw.
  d = decode(codec, {0x06, 0x01, 0x00, 0, 0, 0, 0, 0});
  EXPECT_TRUE(d.is_valid(codec, "Z"));
  d = decode(codec, {0x05, 0x01, 0x00, 0, 0, 0, 0, 0});
  EXPECT_EQ(d.result.decoded, 1u);

  std::vector<double> phys(codec.signal_count(), 0.0);
  phys[*codec.signal_index("Sw")] = 1;
  phys[*codec.signal_index("Sub")] = 3;
  phys[*codec.signal_index("X")] = 0x42;
  phys[*codec.signal_index("Z")] = 0xFFFF;  // inactive: must not be written
  EXPECT_EQ(encode(codec, phys), (Bytes{0x31, 0x42, 0, 0, 0, 0, 0, 0}));
}

TEST(Codec, SwitchValuesAboveTheTableAndShortMessages) {
  // A 16-bit switch whose ranges reach above 255, in a 3-byte message; A is
  // selected by 1 and by 300..400, B by 2, a Motorola C (byte 2 bits 7..4) by
  // 1000 only. The switch is little-endian in bytes 0..1, A/B/C in byte 2.
  const Database db = parse_string(
      "BO_ 1 M: 3 X\n SG_ Sw M : 0|16@1+ (1,0) [0|0] \"\" X\n"
      " SG_ A m1 : 16|8@1+ (1,0) [0|0] \"\" X\n SG_ B m2 : 16|8@1- (2,0) [0|0] \"\" X\n"
      " SG_ C m3 : 23|4@0+ (1,0) [0|0] \"\" X\n"
      "SG_MUL_VAL_ 1 A Sw 1-1, 300-400;\nSG_MUL_VAL_ 1 C Sw 1000-1000;\n");
  const MessageCodec codec(db.messages[0]);
  const auto a = decode(codec, {0x2C, 0x01, 0x7B});  // Sw = 0x12C = 300
  EXPECT_EQ(a.result.decoded, 2u);
  EXPECT_EQ(a.at(codec, "A"), 0x7B);
  EXPECT_FALSE(a.is_valid(codec, "B"));
  const auto b = decode(codec, {0x02, 0x00, 0xFF});  // Sw = 2, B = -1 * 2
  EXPECT_EQ(b.at(codec, "B"), -2.0);
  EXPECT_FALSE(b.is_valid(codec, "A"));
  const auto c = decode(codec, {0xE8, 0x03, 0xA0});  // Sw = 1000, C = byte2 bits 7..4 = 0xA
  EXPECT_EQ(c.result.decoded, 2u);
  EXPECT_EQ(c.at(codec, "C"), 0xA);
  const auto none = decode(codec, {0x01, 0x02, 0xFF});  // Sw = 513: nothing selected
  EXPECT_EQ(none.result.decoded, 1u);
  EXPECT_EQ(encode(codec, {401, 5, 0, 0}), (Bytes{0x91, 0x01, 0x00}));  // 401 selects nothing
  EXPECT_EQ(encode(codec, {400, 5, 0, 0}), (Bytes{0x90, 0x01, 0x05}));
  EXPECT_EQ(encode(codec, {1000, 5, 0, 9}), (Bytes{0xE8, 0x03, 0x90}));
}

TEST(Codec, SaturatedSignalsAreFlaggedOnBothPaths) {
  // 8 bytes: the word path; 12 bytes: the general one. A is clamped to its
  // [0|100], B's 300 does not fit 8 bits; C's 7 is fine.
  const Database db = parse_string(
      "BO_ 1 Word: 8 X\n SG_ A : 0|8@1+ (1,0) [0|100] \"\" X\n"
      " SG_ B : 8|8@1+ (1,0) [0|0] \"\" X\n SG_ C : 16|8@1+ (1,0) [0|0] \"\" X\n"
      "BO_ 2 Long: 12 X\n SG_ A : 0|8@1+ (1,0) [0|100] \"\" X\n"
      " SG_ B : 8|8@1+ (1,0) [0|0] \"\" X\n SG_ C : 16|8@1+ (1,0) [0|0] \"\" X\n");
  for (const Message& m : db.messages) {
    SCOPED_TRACE(m.name);
    const MessageCodec codec(m);
    Bytes data(m.length);
    std::vector<std::uint8_t> flags(3, 0xEE);
    const EncodeResult r = codec.encode(std::vector<double>{150, 300, 7}, data, flags);
    EXPECT_EQ(r.saturated, 2u);
    EXPECT_EQ(flags, (std::vector<std::uint8_t>{1, 1, 0}));
    EXPECT_EQ(data[0], 100);
    EXPECT_EQ(data[1], 0xFF);
    EXPECT_EQ(data[2], 7);
    codec.encode(std::vector<double>{1, 2, 3}, data, flags);
    EXPECT_EQ(flags, (std::vector<std::uint8_t>{0, 0, 0}));
  }
}

TEST(Codec, CanFd64ByteFrame) {
  const Message& m = message(codec_cases(), "FdBig");
  EXPECT_TRUE(m.fd);
  EXPECT_EQ(m.length, 64u);
  const MessageCodec codec(m);
  Bytes frame(64, 0);
  frame[0] = 0xFE;   // First 0|8@1- = -2 -> -0.5
  frame[31] = 0x12;  // Mid 255|16@0+: MSB byte 31, LSB byte 32
  frame[32] = 0x34;
  frame[63] = 0x5A;  // Last 504|8@1+
  const Decoded d = decode(codec, frame);
  EXPECT_EQ(d.at(codec, "First"), -0.5);
  EXPECT_EQ(d.at(codec, "Mid"), 0x1234);
  EXPECT_EQ(d.at(codec, "Last"), 0x5A);
  EXPECT_EQ(encode(codec, d.phys), frame);
}

TEST(Codec, ExtendedIdentifier) {
  // 2566844926 = 0x98FEF1FE: bit 31 set, 29-bit id 0x18FEF1FE.
  const Message* m = codec_cases().find(0x18FEF1FEu, true);
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->name, "J1939Speed");
  EXPECT_EQ(codec_cases().find(0x18FEF1FEu, false), nullptr);
  const MessageCodec codec(*m);
  // Speed 8|16@1+ raw 0x4000 = 16384 * 1/256 = 64 km/h.
  const Decoded d = decode(codec, {0x02, 0x00, 0x40, 0, 0, 0, 0, 0});
  EXPECT_EQ(d.at(codec, "Speed"), 64.0);
  const Signal& selector = m->signals[*codec.signal_index("Selector")];
  EXPECT_EQ(selector.value_text(static_cast<std::int64_t>(d.at(codec, "Selector"))), "High");
}

TEST(Codec, EncodeRoundsHalfToEven) {
  // Layout.MotoSigned: factor 0.5, offset -10: raw = (phys + 10) / 0.5.
  // phys -9.75 -> raw 0.5 -> 0; -9.25 -> 1.5 -> 2; -8.75 -> 2.5 -> 2; -10.25 -> -0.5 -> -0.
  const MessageCodec codec(message(codec_cases(), "Layout"));
  const auto i = *codec.signal_index("MotoSigned");
  auto raw_of = [&](double phys) {
    std::vector<double> values(codec.signal_count(), 0.0);
    values[i] = phys;
    const Bytes data = encode(codec, values);
    return sign_extend(codec.decode_raw(data, i), 8);
  };
  EXPECT_EQ(raw_of(-9.75), 0);
  EXPECT_EQ(raw_of(-9.25), 2);
  EXPECT_EQ(raw_of(-8.75), 2);
  EXPECT_EQ(raw_of(-10.25), 0);
  EXPECT_EQ(raw_of(-10.75), -2);
  EXPECT_EQ(raw_of(-9.7), 1);  // 0.6 -> 1
}

TEST(Codec, EncodeSaturatesToRangeAndBitsNeverWraps) {
  const Message& m = message(default_interface(), "ECU_TorqueCmd");
  const MessageCodec codec(m);
  // TorqueCmd_FL 0|13@1- (0.5,0) [-2000|2000]: 2500 Nm is clamped to 2000 Nm
  // (raw 4000), although raw 5000 would fit neither; 13-bit signed would wrap 5000.
  std::vector<double> phys(codec.signal_count(), 0.0);
  phys[0] = 2500.0;
  phys[1] = -1e9;
  EncodeResult r;
  const Bytes data = encode(codec, phys, &r);
  EXPECT_EQ(r.saturated, 2u);
  EXPECT_EQ(sign_extend(codec.decode_raw(data, 0), 13), 4000);
  EXPECT_EQ(sign_extend(codec.decode_raw(data, 1), 13), -4000);

  // A signal without a range ([0|0]) saturates to its raw bit range:
  // IntelCross (12 bits unsigned) 5000 -> 4095, -1 -> 0.
  const MessageCodec layout(message(codec_cases(), "Layout"));
  std::vector<double> values(layout.signal_count(), 0.0);
  values[0] = 5000;
  Bytes out = encode(layout, values, &r);
  EXPECT_EQ(layout.decode_raw(out, 0), 4095u);
  EXPECT_EQ(r.saturated, 1u);
  values[0] = -1;
  out = encode(layout, values, &r);
  EXPECT_EQ(layout.decode_raw(out, 0), 0u);
  EXPECT_EQ(r.saturated, 1u);
  // IntelSigned (10 bits signed, no range): 600 -> 511, -600 -> -512.
  values[0] = 0;
  values[2] = 600;
  out = encode(layout, values, &r);
  EXPECT_EQ(sign_extend(layout.decode_raw(out, 2), 10), 511);
  values[2] = -600;
  out = encode(layout, values, &r);
  EXPECT_EQ(sign_extend(layout.decode_raw(out, 2), 10), -512);
}

TEST(Codec, NonFiniteInputsUseStartValueAndAreCounted) {
  const Message& m = message(default_interface(), "GW_VehicleInfo");
  const MessageCodec codec(m);
  std::vector<double> phys(codec.signal_count(), 0.0);
  const auto ignition = *codec.signal_index("Ignition");    // GenSigStartValue 2
  const auto ambient = *codec.signal_index("AmbientTemp");  // GenSigStartValue 120 (raw)
  const auto odometer = *codec.signal_index("Odometer");    // no start value: phys 0
  phys[ignition] = std::numeric_limits<double>::quiet_NaN();
  phys[ambient] = std::numeric_limits<double>::infinity();
  phys[odometer] = -std::numeric_limits<double>::infinity();
  EncodeResult r;
  const Bytes data = encode(codec, phys, &r);
  EXPECT_EQ(r.non_finite, 3u);
  EXPECT_EQ(codec.decode_raw(data, ignition), 2u);
  EXPECT_EQ(codec.decode_raw(data, ambient), 120u);  // 120 * 0.5 - 40 = 20 degC
  EXPECT_EQ(codec.decode_raw(data, odometer), 0u);
}

TEST(Codec, ShortFrameDecodesWhatIsInsideAndReportsTheRestMissing) {
  const MessageCodec codec(message(default_interface(), "SIM_VehicleState"));
  // VehicleSpeed 0..15, Heading 16..31, RollAngle 32..43, PitchAngle 44..55, Counter 56..59.
  const Decoded d = decode(codec, {0x10, 0x27, 0x00, 0x00, 0x00});
  EXPECT_EQ(d.result.decoded, 2u);
  EXPECT_EQ(d.result.missing, 3u);
  EXPECT_TRUE(d.is_valid(codec, "VehicleSpeed"));
  EXPECT_DOUBLE_EQ(d.at(codec, "VehicleSpeed"), 100.0);  // 0x2710 = 10000 * 0.01
  EXPECT_TRUE(d.is_valid(codec, "Heading"));
  EXPECT_FALSE(d.is_valid(codec, "RollAngle"));  // bits 32..43 reach byte 5
  EXPECT_FALSE(d.is_valid(codec, "VehicleState_Counter"));
  // An empty payload: everything missing, nothing read.
  const Decoded empty = decode(codec, {});
  EXPECT_EQ(empty.result.decoded, 0u);
  EXPECT_EQ(empty.result.missing, codec.signal_count());
}

TEST(Codec, ShortBuffersAreRefusedNotOverrun) {
  const MessageCodec codec(message(default_interface(), "ECU_TorqueCmd"));
  std::vector<double> phys(codec.signal_count(), 1.0);
  Bytes small(4, 0x11);
  const EncodeResult r = codec.encode(phys, small);
  EXPECT_TRUE(r.short_buffer);
  EXPECT_EQ(small, Bytes(4, 0x11));
  std::vector<double> too_few(2);
  Bytes data(8);
  EXPECT_TRUE(codec.encode(too_few, data).short_buffer);
  std::vector<std::uint8_t> valid(2);
  EXPECT_EQ(codec.decode(data, too_few, valid).decoded, 0u);
  EXPECT_EQ(codec.decode_raw(small, 5), 0u);  // CRC in byte 7, not inside 4 bytes
}

TEST(Codec, DefaultInterfaceMotorolaBrakeFrame) {
  // ECU_BrakeCmd, hand-packed: BrakeCmd_FL 7|12@0+ = 0x123 -> byte0 = 0x12, byte1 bits 7..4 = 3.
  // BrakeCmd_FR 11|12@0+ = 0x456 -> byte1 bits 3..0 = 4, byte2 = 0x56.
  // BrakeCmd_RL 31|12@0+ = 0x789 -> byte3 = 0x78, byte4 bits 7..4 = 9.
  // BrakeCmd_RR 35|12@0+ = 0xABC -> byte4 bits 3..0 = 0xA, byte5 = 0xBC.
  // BrakeCmd_Counter 51|4@0+ = 0xE -> byte6 bits 3..0. BrakeCmd_CRC 63|8@0+ = 0x5D -> byte7.
  const MessageCodec codec(message(default_interface(), "ECU_BrakeCmd"));
  const Bytes frame = {0x12, 0x34, 0x56, 0x78, 0x9A, 0xBC, 0x0E, 0x5D};
  const Decoded d = decode(codec, frame);
  EXPECT_EQ(d.phys, (std::vector<double>{0x123, 0x456, 0x789, 0xABC, 14, 0x5D}));
  // All values lie inside [0|4000] and [0|14]: nothing saturates.
  EncodeResult r;
  EXPECT_EQ(encode(codec, d.phys, &r), frame);
  EXPECT_EQ(r.saturated, 0u);
}

}  // namespace
}  // namespace hil::dbc::test

namespace hil::dbc::test {
namespace {

TEST(Codec, LongerPayloadDecodesTheSameAndUnknownIdsAreNotFound) {
  const Database& db = default_interface();
  EXPECT_EQ(db.find(0x7FF, false), nullptr);
  EXPECT_EQ(db.find(0x100, true), nullptr);  // 0x100 exists only as a standard id
  EXPECT_EQ(db.find("NoSuchMessage"), nullptr);
  const MessageCodec codec(message(db, "ECU_BrakeCmd"));
  std::vector<std::uint8_t> frame = {0x12, 0x34, 0x56, 0x78, 0x9A, 0xBC, 0x0E, 0x5D};
  const Decoded exact = decode(codec, frame);
  frame.resize(64, 0xFF);  // a padded CAN FD frame carrying the classic message
  const Decoded padded = decode(codec, frame);
  EXPECT_EQ(padded.phys, exact.phys);
  EXPECT_EQ(padded.result.decoded, codec.signal_count());
}

}  // namespace
}  // namespace hil::dbc::test
