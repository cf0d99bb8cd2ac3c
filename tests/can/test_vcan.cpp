// SocketCanBus against a real vcan interface and can-utils as the independent peer.
// Needs root and vcan (natively, or in the guest of tests/vm/run-in-vm); skips otherwise.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <thread>
#include <vector>

#include "hil/can/socketcan_bus.hpp"
#include "vcan_support.hpp"

namespace hil::can {
namespace {

using testing::BackgroundProcess;
using testing::eventually;
using testing::run_shell;
using testing::VcanInterface;

class Vcan : public ::testing::Test {
 protected:
  void SetUp() override {
    vcan_ = VcanInterface::create();
    if (!vcan_) GTEST_SKIP() << testing::kNoVcan;
  }

  SocketCanOptions options() const {
    SocketCanOptions o;
    o.interface = vcan_->name();
    return o;
  }

  void cansend(const std::string& frame) const {
    ASSERT_EQ(run_shell("cansend " + vcan_->name() + " " + frame), 0) << frame;
  }

  // Receives (and polls) until `count` frames are in or the hang guard expires.
  static std::vector<Frame> collect(Bus& bus, std::size_t count) {
    std::vector<Frame> got;
    std::array<Frame, 16> batch;
    eventually([&] {
      bus.poll();
      const std::size_t n = bus.receive(batch);
      got.insert(got.end(), batch.begin(), batch.begin() + static_cast<long>(n));
      return got.size() >= count;
    });
    return got;
  }

  static bool reaches(Bus& bus, BusState wanted) {
    std::array<Frame, 16> batch;
    return eventually([&] {
      bus.receive(batch);
      bus.poll();
      return bus.state() == wanted;
    });
  }

  std::unique_ptr<VcanInterface> vcan_;
};

TEST_F(Vcan, CansendFramesArriveWithIdFlagsLengthDataAndKernelTimestamps) {
  SocketCanBus bus(options());
  const std::int64_t before = testing::realtime_ns();
  cansend("123#DEADBEEF");
  cansend("1ABCDEF0#0102");  // 8 digits: 29-bit identifier
  cansend("321#R");
  cansend("7FF#");
  cansend("000#0001020304050607");
  const std::int64_t after = testing::realtime_ns();
  const std::vector<Frame> got = collect(bus, 5);
  ASSERT_EQ(got.size(), 5u);

  EXPECT_EQ(got[0].id, 0x123u);
  EXPECT_FALSE(got[0].extended);
  EXPECT_FALSE(got[0].rtr);
  EXPECT_FALSE(got[0].fd);
  EXPECT_EQ(got[0].len, 4);
  EXPECT_EQ(got[0].data[0], 0xDE);
  EXPECT_EQ(got[0].data[3], 0xEF);
  EXPECT_EQ(got[0].data[4], 0);

  EXPECT_EQ(got[1].id, 0x1ABCDEF0u);
  EXPECT_TRUE(got[1].extended);
  EXPECT_EQ(got[1].len, 2);
  EXPECT_EQ(got[1].data[1], 0x02);

  EXPECT_EQ(got[2].id, 0x321u);
  EXPECT_TRUE(got[2].rtr);
  EXPECT_EQ(got[2].len, 0);

  EXPECT_EQ(got[3].id, 0x7FFu);
  EXPECT_EQ(got[3].len, 0);

  EXPECT_EQ(got[4].len, 8);
  for (std::uint8_t i = 0; i < 8; ++i) EXPECT_EQ(got[4].data[i], i);

  // Kernel receive stamps (CLOCK_REALTIME) fall inside the window the frames were sent
  // in and are in arrival order.
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_GE(got[i].timestamp_ns, before) << i;
    EXPECT_LE(got[i].timestamp_ns, after) << i;
    if (i > 0) {
      EXPECT_GE(got[i].timestamp_ns, got[i - 1].timestamp_ns) << i;
    }
  }
  EXPECT_EQ(bus.counters().rx_frames, 5u);
  EXPECT_EQ(bus.counters().rx_invalid, 0u);
}

TEST_F(Vcan, FramesWeSendShowUpInCandumpAndNotBackAtUs) {
  const std::string dump = testing::temp_path("candump");
  BackgroundProcess candump({"candump", "-L", vcan_->name()}, dump);
  ASSERT_TRUE(candump.running());
  SocketCanBus bus(options());
  // candump is listening once it has printed a probe frame.
  Frame probe;
  probe.id = 0x7AB;
  ASSERT_TRUE(eventually([&] {
    bus.send(probe);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    return testing::read_file(dump).find("7AB#") != std::string::npos;
  }));

  Frame standard;
  standard.id = 0x123;
  standard.len = 3;
  standard.data = {0x11, 0x22, 0x33};
  Frame extended;
  extended.id = 0x18DAF110;
  extended.extended = true;
  extended.len = 8;
  for (std::uint8_t i = 0; i < 8; ++i) extended.data[i] = static_cast<std::uint8_t>(0xA0 + i);
  Frame remote;
  remote.id = 0x456;
  remote.rtr = true;
  ASSERT_EQ(bus.send(standard), SendResult::kSent);
  ASSERT_EQ(bus.send(extended), SendResult::kSent);
  ASSERT_EQ(bus.send(remote), SendResult::kSent);
  ASSERT_TRUE(eventually([&] {
    return testing::read_file(dump).find(" 456#R") != std::string::npos;
  })) << testing::read_file(dump);
  const std::string lines = testing::read_file(dump);
  EXPECT_NE(lines.find(" 123#112233\n"), std::string::npos) << lines;
  EXPECT_NE(lines.find(" 18DAF110#A0A1A2A3A4A5A6A7\n"), std::string::npos) << lines;

  std::array<Frame, 8> own;
  EXPECT_EQ(bus.receive(own), 0u);  // CAN_RAW_RECV_OWN_MSGS off
  std::remove(dump.c_str());
}

TEST_F(Vcan, FdFramesBothWaysWithBitRateSwitch) {
  SocketCanOptions fd_options = options();
  fd_options.fd = true;
  SocketCanBus fd_bus(fd_options);
  SocketCanBus classic_bus(options());
  // 24 bytes, flags 1 = BRS.
  cansend("0F1##1000102030405060708090A0B0C0D0E0F1011121314151617");
  cansend("0F2#AA");  // a classic frame still reaches an FD socket
  const std::vector<Frame> got = collect(fd_bus, 2);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_TRUE(got[0].fd);
  EXPECT_TRUE(got[0].brs);
  EXPECT_EQ(got[0].len, 24);
  for (std::uint8_t i = 0; i < 24; ++i) EXPECT_EQ(got[0].data[i], i);
  EXPECT_FALSE(got[1].fd);
  EXPECT_EQ(got[1].len, 1);
  // The classic socket sees only the classic frame.
  const std::vector<Frame> classic_got = collect(classic_bus, 1);
  ASSERT_EQ(classic_got.size(), 1u);
  EXPECT_EQ(classic_got[0].id, 0x0F2u);

  const std::string dump = testing::temp_path("candump-fd");
  BackgroundProcess candump({"candump", "-L", vcan_->name()}, dump);
  Frame fd = {};
  fd.id = 0x0F3;
  fd.fd = true;
  fd.len = 64;
  fd.data.fill(0x5A);
  ASSERT_TRUE(eventually([&] {
    fd_bus.send(fd);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    return testing::read_file(dump).find(" 0F3##") != std::string::npos;
  }));
  // candump -L: "<id>##<flags nibble><payload>"; newer kernels add CANFD_FDF (4) to the
  // flags, so only the BRS bit (1) is checked.
  const std::string lines = testing::read_file(dump);
  const std::size_t at = lines.find(" 0F3##");
  ASSERT_NE(at, std::string::npos);
  const std::string flags_and_payload = lines.substr(at + 6, lines.find('\n', at) - at - 6);
  ASSERT_EQ(flags_and_payload.size(), 1u + 128u) << flags_and_payload;
  EXPECT_EQ(std::stoi(flags_and_payload.substr(0, 1), nullptr, 16) & 1, 0);  // no BRS asked
  std::string payload;
  for (int i = 0; i < 64; ++i) payload += "5A";
  EXPECT_EQ(flags_and_payload.substr(1), payload);
  EXPECT_EQ(classic_bus.send(fd), SendResult::kInvalid);
  std::remove(dump.c_str());
}

TEST_F(Vcan, FdOnAClassicOnlyInterfaceIsAClearError) {
  std::unique_ptr<VcanInterface> classic = VcanInterface::create(/*fd_mtu=*/false);
  ASSERT_TRUE(classic);
  SocketCanOptions fd_options;
  fd_options.interface = classic->name();
  fd_options.fd = true;
  try {
    SocketCanBus bus(fd_options);
    FAIL() << "opened CAN FD on a classic interface";
  } catch (const SocketCanError& e) {
    EXPECT_NE(std::string(e.what()).find("not FD-capable"), std::string::npos) << e.what();
  }
}

TEST_F(Vcan, ExactIdFiltersDropUnwantedIdentifiers) {
  SocketCanOptions filtered = options();
  filtered.receive_ids = {{0x100, false}, {0x18FF0001, true}};
  SocketCanBus bus(filtered);
  cansend("101#01");
  cansend("00000100#02");  // 0x100 but 29-bit: not the one configured
  cansend("100#R");        // remote request for 0x100: not a data frame
  cansend("100#03");
  cansend("18FF0002#04");
  cansend("18FF0001#05");  // the last frame: everything before it has been filtered by now
  const std::vector<Frame> got = collect(bus, 2);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].id, 0x100u);
  EXPECT_FALSE(got[0].extended);
  EXPECT_EQ(got[0].data[0], 0x03);
  EXPECT_EQ(got[1].id, 0x18FF0001u);
  EXPECT_TRUE(got[1].extended);
  std::array<Frame, 8> rest;
  EXPECT_EQ(bus.receive(rest), 0u);
}

TEST_F(Vcan, InterfaceDownThenUpIsReportedAndResumed) {
  SocketCanBus bus(options());
  cansend("010#01");
  ASSERT_EQ(collect(bus, 1).size(), 1u);
  ASSERT_TRUE(vcan_->set_up(false));
  ASSERT_TRUE(reaches(bus, BusState::kDown)) << to_string(bus.state());
  Frame frame;
  frame.id = 0x20;
  EXPECT_EQ(bus.send(frame), SendResult::kDropped);
  EXPECT_GE(bus.counters().tx_dropped, 1u);
  ASSERT_TRUE(vcan_->set_up(true));
  ASSERT_TRUE(reaches(bus, BusState::kUp)) << to_string(bus.state());
  EXPECT_EQ(bus.counters().reconnects, 1u);
  cansend("011#02");
  const std::vector<Frame> got = collect(bus, 1);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].id, 0x011u);
  EXPECT_EQ(bus.send(frame), SendResult::kSent);
}

TEST_F(Vcan, InterfaceDeletedAndReAddedIsReopened) {
  SocketCanOptions filtered = options();
  filtered.receive_ids = {{0x0A1, false}};
  filtered.reopen_backoff_min = std::chrono::milliseconds(10);
  filtered.reopen_backoff_max = std::chrono::milliseconds(100);
  SocketCanBus bus(filtered);
  ASSERT_TRUE(vcan_->remove());
  ASSERT_TRUE(reaches(bus, BusState::kGone)) << to_string(bus.state());
  std::array<Frame, 4> none;
  for (int i = 0; i < 20; ++i) {  // polling while gone must neither block nor crash
    bus.poll();
    bus.receive(none);
  }
  ASSERT_TRUE(vcan_->add_again());
  ASSERT_TRUE(reaches(bus, BusState::kUp)) << to_string(bus.state());
  EXPECT_EQ(bus.counters().reconnects, 1u);
  EXPECT_GE(bus.counters().reopen_attempts, 1u);
  cansend("0A2#01");  // the reopened socket keeps the configured filter
  cansend("0A1#02");
  const std::vector<Frame> got = collect(bus, 1);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].id, 0x0A1u);
}

TEST_F(Vcan, WaitingForAnInterfaceOpensItWhenItAppears) {
  std::unique_ptr<VcanInterface> later = VcanInterface::create();
  ASSERT_TRUE(later);
  ASSERT_TRUE(later->remove());
  SocketCanOptions waiting;
  waiting.interface = later->name();
  waiting.wait_for_interface = true;
  waiting.reopen_backoff_min = std::chrono::milliseconds(10);
  SocketCanBus bus(waiting);
  EXPECT_EQ(bus.state(), BusState::kGone);
  ASSERT_TRUE(later->add_again());
  EXPECT_TRUE(reaches(bus, BusState::kUp));
}

TEST_F(Vcan, LargerReceiveBufferHoldsABurstTheDefaultDrops) {
  constexpr std::uint64_t kBurst = 2000;
  SocketCanBus default_buffer(options());
  SocketCanOptions large = options();
  large.receive_buffer_bytes = 8 << 20;
  SocketCanBus large_buffer(large);
  SocketCanBus sender(options());
  Frame frame;
  frame.id = 0x55;
  frame.len = 8;
  for (std::uint64_t i = 0; i < kBurst; ++i) sender.send(frame);
  ASSERT_EQ(sender.counters().tx_frames, kBurst);
  EXPECT_EQ(collect(large_buffer, kBurst).size(), kBurst);
  const std::size_t default_got = collect(default_buffer, 1).size();
  std::array<Frame, 64> batch;
  std::size_t more = 0;
  while (const std::size_t n = default_buffer.receive(batch)) more += n;
  default_buffer.poll();
  EXPECT_LT(default_got + more, kBurst);
  EXPECT_EQ(default_got + more + default_buffer.counters().rx_dropped_by_kernel, kBurst);
  EXPECT_EQ(large_buffer.counters().rx_dropped_by_kernel, 0u);
}

TEST_F(Vcan, ErrorFramesAreCountedByClassAndSetTheState) {
  SocketCanBus bus(options());
  cansend("20000004#0020000000000000");  // controller: TX error passive
  ASSERT_TRUE(reaches(bus, BusState::kErrorPassive));
  cansend("20000040#0000000000000000");  // bus-off
  ASSERT_TRUE(reaches(bus, BusState::kBusOff));
  cansend("20000100#0000000000000000");  // controller restarted
  ASSERT_TRUE(reaches(bus, BusState::kUp));
  cansend("20000002#0000000000000000");  // lost arbitration
  cansend("123#00");
  ASSERT_EQ(collect(bus, 1).size(), 1u);  // error frames are counted, not returned as data
  const BusCounters& c = bus.counters();
  EXPECT_EQ(c.rx_error_frames, 4u);
  EXPECT_EQ(c.err_passive, 1u);
  EXPECT_EQ(c.err_controller, 1u);
  EXPECT_EQ(c.err_bus_off, 1u);
  EXPECT_EQ(c.err_restarted, 1u);
  EXPECT_EQ(c.err_lost_arbitration, 1u);
  EXPECT_EQ(c.rx_frames, 1u);
}

TEST_F(Vcan, FloodOfHundredThousandFramesIsSurvivedAndEveryDropCounted) {
  constexpr std::uint64_t kFlood = 100'000;
  SocketCanBus receiver(options());
  SocketCanBus sender(options());
  const std::uint64_t device_dropped_before = vcan_->device_rx_dropped();
  Frame frame;
  frame.id = 0x3FF;
  frame.len = 8;
  // The receiver does not read during the flood: its socket queue must overflow.
  for (std::uint64_t i = 0; i < kFlood; ++i) {
    for (std::size_t b = 0; b < 8; ++b) frame.data[b] = static_cast<std::uint8_t>(i >> (8 * b));
    sender.send(frame);
  }
  const BusCounters& sent = sender.counters();
  EXPECT_EQ(sent.tx_frames + sent.tx_dropped, kFlood);
  std::vector<Frame> got = collect(receiver, 1);
  std::array<Frame, 64> batch;
  while (const std::size_t n = receiver.receive(batch)) {
    got.insert(got.end(), batch.begin(), batch.begin() + static_cast<long>(n));
  }
  receiver.poll();  // reconciles drops that no later frame carried

  const BusCounters& c = receiver.counters();
  const std::uint64_t device_dropped = vcan_->device_rx_dropped() - device_dropped_before;
  std::printf("flood: sent %llu, received %llu, socket drops %llu, device drops %llu\n",
              static_cast<unsigned long long>(sent.tx_frames),
              static_cast<unsigned long long>(c.rx_frames),
              static_cast<unsigned long long>(c.rx_dropped_by_kernel),
              static_cast<unsigned long long>(device_dropped));
  EXPECT_EQ(c.rx_frames, got.size());
  EXPECT_GT(c.rx_dropped_by_kernel, 0u);
  EXPECT_LT(c.rx_frames, sent.tx_frames);
  // Not hidden: every frame sent was received or counted as dropped somewhere.
  EXPECT_EQ(c.rx_frames + c.rx_dropped_by_kernel + device_dropped, sent.tx_frames);
  // What arrived is intact and in order (the payload is the sequence number).
  std::uint64_t previous = 0;
  for (std::size_t k = 0; k < got.size(); ++k) {
    std::uint64_t sequence = 0;
    for (std::size_t b = 0; b < 8; ++b) sequence |= std::uint64_t{got[k].data[b]} << (8 * b);
    if (k > 0) {
      EXPECT_GT(sequence, previous);
    }
    previous = sequence;
  }
  EXPECT_EQ(receiver.state(), BusState::kUp);
}

}  // namespace
}  // namespace hil::can
