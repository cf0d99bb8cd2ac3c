// decode, encode and the E2E checks run on the real-time thread: they must not
// allocate or lock (tests/support's CountingScope counts while armed).
#include "counting_scope.hpp"
#include "hil/dbc/e2e.hpp"
#include "test_support.hpp"

namespace hil::dbc::test {
namespace {

TEST(NoAllocation, DecodeEncodeAndE2eOfEveryMessage) {
  std::vector<const Database*> databases = {&default_interface(), &codec_cases()};
  for (const Database* db : databases) {
    for (const Message& m : db->messages) {
      const MessageCodec codec(m);
      std::vector<double> phys(codec.signal_count(), 1.0);
      std::vector<std::uint8_t> valid(codec.signal_count());
      std::vector<std::uint8_t> data(m.length, 0x5A);
      hil::test::CountingScope counting;
      for (int i = 0; i < 100; ++i) {
        codec.encode(phys, data);
        codec.decode(data, phys, valid);
        codec.decode(std::span(data).first(data.size() / 2), phys, valid);  // short frame
        (void)codec.decode_raw(data, 0);
        codec.encode_raw(1, 0, data);
      }
      EXPECT_EQ(counting.allocations(), 0) << m.name;
    }
  }
  const Message& torque = message(default_interface(), "ECU_TorqueCmd");
  const MessageCodec codec(torque);
  E2eConfig config;
  config.counter_signal = "TorqueCmd_Counter";
  config.checksum_signal = "TorqueCmd_CRC";
  config.algorithm = ChecksumAlgorithm::kAutosarProfile2;
  config.data_id_list.assign(16, 7);
  E2eTransmitter tx(codec, config);
  E2eReceiver rx(codec, config);
  std::vector<std::uint8_t> data(8);
  hil::test::CountingScope counting;
  for (int i = 0; i < 100; ++i) {
    tx.protect(data);
    (void)rx.check(data);
  }
  EXPECT_EQ(counting.allocations(), 0);
  EXPECT_EQ(counting.mutex_locks(), 0);
}

}  // namespace
}  // namespace hil::dbc::test
