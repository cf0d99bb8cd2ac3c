// Checksums and counters against published test vectors:
// - CRC check values ("123456789") from the CRC catalogue (reveng, CRC-8/SAE-J1850
//   check 0x4B, CRC-8/AUTOSAR check 0xDF) and the magic-check tables of the AUTOSAR
//   SWS CRC Library (Crc_CalculateCRC8 and Crc_CalculateCRC8H2F test data).
// - E2E profile 1 and 2 frames from the AUTOSAR E2E protocol specification's
//   examples (PRS_E2EProtocol, profile 1: DataID 0x123, 8 zero bytes, CRC in byte 0,
//   counter in the low nibble of byte 1), as also used by the open autosar-e2e package.
#include <gtest/gtest.h>

#include <optional>
#include <string_view>

#include "hil/dbc/checksum.hpp"
#include "hil/dbc/e2e.hpp"
#include "test_support.hpp"

namespace hil::dbc::test {
namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes ascii(std::string_view s) { return Bytes(s.begin(), s.end()); }

TEST(Checksum, Crc8SaeJ1850CheckValues) {
  EXPECT_EQ(crc8_sae_j1850(ascii("123456789")), 0x4B);
  // AUTOSAR SWS CRC Library, CRC8 SAE J1850 magic check table.
  EXPECT_EQ(crc8_sae_j1850(Bytes{0x00, 0x00, 0x00, 0x00}), 0x59);
  EXPECT_EQ(crc8_sae_j1850(Bytes{0xF2, 0x01, 0x83}), 0x37);
  EXPECT_EQ(crc8_sae_j1850(Bytes{0x0F, 0xAA, 0x00, 0x55}), 0x79);
  EXPECT_EQ(crc8_sae_j1850(Bytes{0x00, 0xFF, 0x55, 0x11}), 0xB8);
  EXPECT_EQ(crc8_sae_j1850(Bytes{0x33, 0x22, 0x55, 0xAA, 0xBB, 0xCC, 0xDD, 0xEE, 0xFF}), 0xCB);
  EXPECT_EQ(crc8_sae_j1850(Bytes{0x92, 0x6B, 0x55}), 0x8C);
  EXPECT_EQ(crc8_sae_j1850(Bytes{0xFF, 0xFF, 0xFF, 0xFF}), 0x74);
}

TEST(Checksum, Crc8H2FCheckValues) {
  EXPECT_EQ(crc8_h2f(ascii("123456789")), 0xDF);
  // AUTOSAR SWS CRC Library, CRC8H2F magic check table.
  EXPECT_EQ(crc8_h2f(Bytes{0x00, 0x00, 0x00, 0x00}), 0x12);
  EXPECT_EQ(crc8_h2f(Bytes{0xF2, 0x01, 0x83}), 0xC2);
  EXPECT_EQ(crc8_h2f(Bytes{0x0F, 0xAA, 0x00, 0x55}), 0xC6);
  EXPECT_EQ(crc8_h2f(Bytes{0x00, 0xFF, 0x55, 0x11}), 0x77);
  EXPECT_EQ(crc8_h2f(Bytes{0x33, 0x22, 0x55, 0xAA, 0xBB, 0xCC, 0xDD, 0xEE, 0xFF}), 0x11);
  EXPECT_EQ(crc8_h2f(Bytes{0x92, 0x6B, 0x55}), 0x33);
  EXPECT_EQ(crc8_h2f(Bytes{0xFF, 0xFF, 0xFF, 0xFF}), 0x6C);
}

// An AUTOSAR-style frame: CRC in byte 0, counter in bits 8..11, data-ID nibble in 12..15.
const Database& autosar_db() {
  static const Database db = parse_string(R"(
BO_ 100 P: 8 TX
 SG_ Crc : 0|8@1+ (1,0) [0|255] "" RX
 SG_ Counter : 8|4@1+ (1,0) [0|15] "" RX
 SG_ IdNibble : 12|4@1+ (1,0) [0|15] "" RX
 SG_ Payload : 16|48@1+ (1,0) [0|0] "" RX
)",
                                          "autosar.dbc");
  return db;
}

E2eConfig config_of(std::string counter, std::string checksum, ChecksumAlgorithm algorithm,
                    std::uint16_t data_id = 0) {
  E2eConfig c;
  c.counter_signal = std::move(counter);
  c.checksum_signal = std::move(checksum);
  c.algorithm = algorithm;
  c.data_id = data_id;
  return c;
}

Bytes protect_once(E2eTransmitter& tx, Bytes data) {
  tx.protect(data);
  return data;
}

struct P01Case {
  E2eDataIdMode mode;
  Bytes counter0;
  Bytes counter1;
};

TEST(E2e, AutosarProfile1SpecificationExamples) {
  const MessageCodec codec(autosar_db().messages[0]);
  const std::vector<P01Case> cases = {
      {E2eDataIdMode::kBoth, {0xCC, 0x00, 0, 0, 0, 0, 0, 0}, {0x91, 0x01, 0, 0, 0, 0, 0, 0}},
      {E2eDataIdMode::kAlternating, {0xCE, 0x00, 0, 0, 0, 0, 0, 0}, {0x02, 0x01, 0, 0, 0, 0, 0, 0}},
      {E2eDataIdMode::kLow, {0xCE, 0x00, 0, 0, 0, 0, 0, 0}, {0x93, 0x01, 0, 0, 0, 0, 0, 0}},
      {E2eDataIdMode::kNibble, {0x2A, 0x10, 0, 0, 0, 0, 0, 0}, {0x77, 0x11, 0, 0, 0, 0, 0, 0}},
  };
  for (const P01Case& c : cases) {
    E2eConfig config;
    config.counter_signal = "Counter";
    config.checksum_signal = "Crc";
    config.algorithm = ChecksumAlgorithm::kAutosarProfile1;
    config.data_id = 0x123;
    config.data_id_mode = c.mode;
    if (c.mode == E2eDataIdMode::kNibble) config.data_id_nibble_signal = "IdNibble";
    E2eTransmitter tx(codec, config);
    E2eReceiver rx(codec, config);
    const Bytes first = protect_once(tx, Bytes(8, 0));
    EXPECT_EQ(first, c.counter0) << static_cast<int>(c.mode);
    const Bytes second = protect_once(tx, Bytes(8, 0));
    EXPECT_EQ(second, c.counter1) << static_cast<int>(c.mode);
    EXPECT_EQ(rx.check(c.counter0), E2eStatus::kSyncing);
    EXPECT_EQ(rx.check(c.counter1), E2eStatus::kOk);
  }
}

TEST(E2e, AutosarProfile1CounterWrapsAtFourteen) {
  const MessageCodec codec(autosar_db().messages[0]);
  E2eConfig config = config_of("Counter", "Crc", ChecksumAlgorithm::kAutosarProfile1, 0x123);
  E2eTransmitter tx(codec, config);
  E2eReceiver rx(codec, config);
  for (int i = 0; i < 40; ++i) {
    Bytes data(8, 0);
    tx.protect(data);
    EXPECT_EQ(codec.decode_raw(data, 1), static_cast<std::uint64_t>(i % 15));
    EXPECT_EQ(rx.check(data), i == 0 ? E2eStatus::kSyncing : E2eStatus::kOk) << i;
  }
}

TEST(E2e, AutosarProfile2Examples) {
  const MessageCodec codec(autosar_db().messages[0]);
  E2eConfig config;
  config.counter_signal = "Counter";
  config.checksum_signal = "Crc";
  config.algorithm = ChecksumAlgorithm::kAutosarProfile2;
  // Counter 1, all data and data IDs zero: CRC-8H2F over 01 00 00 00 00 00 00, then ID 0x00.
  config.data_id_list.assign(16, 0);
  {
    E2eTransmitter tx(codec, config);
    Bytes data(8, 0);
    tx.protect(data);  // counter 0
    tx.protect(data);  // counter 1
    EXPECT_EQ(data, (Bytes{0x45, 0x01, 0, 0, 0, 0, 0, 0}));
  }
  // Data 0..7 with counter 2 and the data ID list 0..15: ID 2 appended, CRC 0xBC.
  for (std::uint8_t i = 0; i < 16; ++i) config.data_id_list[i] = i;
  E2eTransmitter tx(codec, config);
  E2eReceiver rx(codec, config);
  Bytes data = {0, 1, 2, 3, 4, 5, 6, 7};
  tx.protect(data);
  tx.skip_counter(1);
  data = {0, 1, 2, 3, 4, 5, 6, 7};
  tx.protect(data);
  EXPECT_EQ(data, (Bytes{0xBC, 0x02, 0x02, 0x03, 0x04, 0x05, 0x06, 0x07}));
  EXPECT_EQ(rx.check(data), E2eStatus::kSyncing);
  // The same frame claiming counter 1 fails: wrong data ID and wrong CRC.
  Bytes forged = data;
  forged[1] = 0x01;
  EXPECT_EQ(rx.check(forged), E2eStatus::kChecksumError);
}

TEST(E2e, Crc8SaeJ1850OverOtherBytesOfDefaultInterface) {
  const Message& m = message(default_interface(), "ECU_TorqueCmd");
  const MessageCodec codec(m);
  E2eConfig config =
      config_of("TorqueCmd_Counter", "TorqueCmd_CRC", ChecksumAlgorithm::kCrc8SaeJ1850);
  E2eTransmitter tx(codec, config);
  Bytes data = {'1', '2', '3', '4', '5', '6', '7', 0};
  tx.protect(data);
  // The counter (bits 52..55) is 0 in the first frame and byte 6 is '7' = 0x37,
  // whose high nibble is overwritten: 0x07. CRC over "123456" 0x07 in byte 7.
  Bytes expected_input = {'1', '2', '3', '4', '5', '6', 0x07};
  EXPECT_EQ(data[7], crc8_sae_j1850(expected_input));
  EXPECT_EQ(data[6], 0x07);
}

TEST(E2e, SumsAndXor) {
  const Database db = parse_string(R"(
BO_ 1 S: 4 TX
 SG_ Check : 24|8@1+ (1,0) [0|255] "" RX
)");
  const MessageCodec codec(db.messages[0]);
  Bytes data = {0x0F, 0xF0, 0x81, 0x00};
  E2eConfig sum = config_of("", "Check", ChecksumAlgorithm::kByteSum);
  E2eTransmitter(codec, sum).protect(data);
  EXPECT_EQ(data[3], (0x0F + 0xF0 + 0x81) & 0xFF);  // 0x180 -> 0x80
  EXPECT_EQ(data[3], 0x80);
  E2eConfig x = config_of("", "Check", ChecksumAlgorithm::kXor);
  E2eTransmitter(codec, x).protect(data);
  EXPECT_EQ(data[3], 0x0F ^ 0xF0 ^ 0x81);  // 0x7E
  // Nibble sum: every nibble but the checksum's own (byte 3, high nibble).
  const Database nib_db = parse_string(R"(
BO_ 1 S: 4 TX
 SG_ Nib : 28|4@1+ (1,0) [0|15] "" RX
)");
  const MessageCodec nib_codec(nib_db.messages[0]);
  Bytes nd = {0x0F, 0xF0, 0x81, 0x0E};
  E2eConfig ns = config_of("", "Nib", ChecksumAlgorithm::kNibbleSum);
  E2eTransmitter(nib_codec, ns).protect(nd);
  EXPECT_EQ(nd[3], 0x5E);  // 0xF + 0x0 + 0x0 + 0xF + 0x1 + 0x8 + 0xE = 0x35 -> 5
}

TEST(E2e, ReceiverOrderLengthThenChecksumThenCounter) {
  const Message& m = message(default_interface(), "ECU_BrakeCmd");  // counter wraps at 14
  const MessageCodec codec(m);
  E2eConfig config =
      config_of("BrakeCmd_Counter", "BrakeCmd_CRC", ChecksumAlgorithm::kCrc8SaeJ1850);
  config.max_counter_jump = 2;
  E2eTransmitter tx(codec, config);
  E2eReceiver rx(codec, config);
  auto next = [&] {
    Bytes d(8, 0x3C);
    tx.protect(d);
    return d;
  };
  Bytes f = next();
  EXPECT_EQ(rx.check(Bytes(f.begin(), f.begin() + 7)), E2eStatus::kWrongLength);
  EXPECT_EQ(rx.check(f), E2eStatus::kSyncing);
  EXPECT_EQ(rx.check(f), E2eStatus::kCounterRepeated);
  // Corrupt checksum is found before the (also repeated) counter.
  tx.hold_counter(true);
  tx.corrupt_next_checksum();
  f = next();
  EXPECT_EQ(rx.check(f), E2eStatus::kChecksumError);
  tx.hold_counter(false);
  EXPECT_EQ(rx.check(next()), E2eStatus::kOk);  // counter 1
  tx.skip_counter(1);
  EXPECT_EQ(rx.check(next()), E2eStatus::kOk);  // counter 3: jump 2 allowed
  tx.skip_counter(2);
  EXPECT_EQ(rx.check(next()), E2eStatus::kCounterJump);  // counter 6: jump 3
  EXPECT_EQ(rx.check(next()), E2eStatus::kOk);           // resynchronised at 7
  // Wrap at the signal's maximum, 14: ... 13, 14, 0, 1.
  for (int i = 8; i <= 14; ++i) EXPECT_EQ(rx.check(next()), E2eStatus::kOk) << i;
  EXPECT_EQ(tx.counter(), 14u);
  EXPECT_EQ(rx.check(next()), E2eStatus::kOk);
  EXPECT_EQ(tx.counter(), 0u);
  rx.resynchronise();
  EXPECT_EQ(rx.check(next()), E2eStatus::kSyncing);
  EXPECT_EQ(rx.check(next()), E2eStatus::kOk);
  // A counter above the wrap value (15) cannot come from a correct sender.
  Bytes bad = next();
  codec.encode_raw(15, *codec.signal_index("BrakeCmd_Counter"), bad);
  E2eConfig counter_only = config_of("BrakeCmd_Counter", "", ChecksumAlgorithm::kNone);
  E2eReceiver rx2(codec, counter_only);
  EXPECT_EQ(rx2.check(bad), E2eStatus::kCounterJump);
}

// The receiver's state machine, frame by frame, for a sender that is stuck, one
// that returns after a timeout, and the run of sync_frames after each
// synchronisation point (hand-worked sequences; counter wraps at 14).
struct SyncRig {
  explicit SyncRig(std::uint32_t sync_frames, std::uint32_t max_jump = 3)
      : codec(message(default_interface(), "ECU_BrakeCmd")),
        config(config_of("BrakeCmd_Counter", "BrakeCmd_CRC", ChecksumAlgorithm::kCrc8SaeJ1850)) {
    config.sync_frames = sync_frames;
    config.max_counter_jump = max_jump;
    tx.emplace(codec, config);
    rx.emplace(codec, config);
  }
  Bytes next() {
    Bytes d(8, 0x11);
    tx->protect(d);
    return d;
  }
  MessageCodec codec;
  E2eConfig config;
  std::optional<E2eTransmitter> tx;
  std::optional<E2eReceiver> rx;
};

TEST(E2eSync, StuckSenderIsNeverAcceptedNotEvenAfterTimeouts) {
  for (std::uint32_t sync : {0u, 1u, 3u}) {
    SyncRig r(sync);
    const Bytes stuck = r.next();
    const E2eStatus first = r.rx->check(stuck);
    EXPECT_EQ(first, sync == 0 ? E2eStatus::kFirstFrame : E2eStatus::kSyncing) << sync;
    for (int i = 0; i < 200; ++i) {
      if (i % 4 == 3) r.rx->resynchronise();  // the caller's timeout, again and again
      EXPECT_EQ(r.rx->check(stuck), E2eStatus::kCounterRepeated) << sync << " " << i;
    }
  }
}

TEST(E2eSync, FirstFrameIsHeldBackUntilTheRunIsComplete) {
  SyncRig r(3);
  EXPECT_EQ(r.rx->check(r.next()), E2eStatus::kSyncing);  // 0: synchronisation point
  EXPECT_EQ(r.rx->check(r.next()), E2eStatus::kSyncing);  // 1: one in a row
  EXPECT_EQ(r.rx->check(r.next()), E2eStatus::kSyncing);  // 2: two
  EXPECT_EQ(r.rx->check(r.next()), E2eStatus::kOk);       // 3: three: accepted
  EXPECT_EQ(r.rx->check(r.next()), E2eStatus::kOk);
}

TEST(E2eSync, ARepeatRestartsARunInProgress) {
  SyncRig r(2);
  EXPECT_EQ(r.rx->check(r.next()), E2eStatus::kSyncing);  // 0
  const Bytes one = r.next();
  EXPECT_EQ(r.rx->check(one), E2eStatus::kSyncing);  // 1: one of two
  EXPECT_EQ(r.rx->check(one), E2eStatus::kCounterRepeated);
  EXPECT_EQ(r.rx->check(r.next()), E2eStatus::kSyncing);  // 2: one of two again
  EXPECT_EQ(r.rx->check(r.next()), E2eStatus::kOk);       // 3
  // Once synchronised, a single repeat is rejected but does not resynchronise.
  const Bytes four = r.next();
  EXPECT_EQ(r.rx->check(four), E2eStatus::kOk);
  EXPECT_EQ(r.rx->check(four), E2eStatus::kCounterRepeated);
  EXPECT_EQ(r.rx->check(r.next()), E2eStatus::kOk);  // 5
}

TEST(E2eSync, AfterATimeoutAnyMovedCounterStartsARun) {
  SyncRig r(1);
  EXPECT_EQ(r.rx->check(r.next()), E2eStatus::kSyncing);  // 0
  const Bytes one = r.next();
  EXPECT_EQ(r.rx->check(one), E2eStatus::kOk);  // 1
  r.rx->resynchronise();
  EXPECT_EQ(r.rx->check(one), E2eStatus::kCounterRepeated);  // the last one again
  r.tx->skip_counter(8);                                     // frames lost in the timeout
  EXPECT_EQ(r.rx->check(r.next()), E2eStatus::kSyncing);     // 11: jump 10, new point
  EXPECT_EQ(r.rx->check(r.next()), E2eStatus::kOk);          // 12
}

TEST(E2eSync, ACounterJumpIsASynchronisationPoint) {
  SyncRig r(2, 1);
  EXPECT_EQ(r.rx->check(r.next()), E2eStatus::kSyncing);  // 0
  EXPECT_EQ(r.rx->check(r.next()), E2eStatus::kSyncing);  // 1
  EXPECT_EQ(r.rx->check(r.next()), E2eStatus::kOk);       // 2
  r.tx->skip_counter(1);
  EXPECT_EQ(r.rx->check(r.next()), E2eStatus::kCounterJump);  // 4
  EXPECT_EQ(r.rx->check(r.next()), E2eStatus::kSyncing);      // 5
  EXPECT_EQ(r.rx->check(r.next()), E2eStatus::kOk);           // 6
}

TEST(E2eSync, ChecksumErrorsDoNotMoveTheCounterState) {
  SyncRig r(1);
  EXPECT_EQ(r.rx->check(r.next()), E2eStatus::kSyncing);  // 0
  r.tx->corrupt_next_checksum();
  EXPECT_EQ(r.rx->check(r.next()), E2eStatus::kChecksumError);  // 1, corrupt
  EXPECT_EQ(r.rx->check(r.next()), E2eStatus::kOk);             // 2: jump 2 <= 3
}

TEST(E2e, BadConfigurationsAreRejected) {
  const MessageCodec codec(message(default_interface(), "ECU_TorqueCmd"));
  EXPECT_THROW(E2eReceiver(codec, config_of("NoSuch", "", ChecksumAlgorithm::kNone)),
               std::invalid_argument);
  // Checksum not a whole byte (13-bit torque signal).
  EXPECT_THROW(E2eReceiver(codec, config_of("", "TorqueCmd_FL", ChecksumAlgorithm::kXor)),
               std::invalid_argument);
  EXPECT_THROW(E2eReceiver(codec, config_of("", "TorqueCmd_CRC", ChecksumAlgorithm::kNone)),
               std::invalid_argument);
  // Profile 2 without its 16-entry data ID list.
  EXPECT_THROW(E2eReceiver(codec, config_of("TorqueCmd_Counter", "TorqueCmd_CRC",
                                            ChecksumAlgorithm::kAutosarProfile2)),
               std::invalid_argument);
}

}  // namespace
}  // namespace hil::dbc::test
