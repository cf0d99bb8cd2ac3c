// EcuLink on a VirtualBus: schedule, frame contents, faults and feedback, checked
// against bit layouts and a CRC-8 SAE J1850 written here from config/hil.dbc and
// the CRC's definition (poly 0x1D, init 0xFF, xorout 0xFF), not from the codec.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "e2e_settings.hpp"
#include "ecu_link.hpp"
#include "hil/can/virtual_bus.hpp"
#include "hil/dbc/database.hpp"
#include "silence_tracker.hpp"

namespace hil::ecu {
namespace {

std::uint8_t crc8_j1850(const std::uint8_t* data, std::size_t n) {
  std::uint8_t crc = 0xFF;
  for (std::size_t i = 0; i < n; ++i) {
    crc ^= data[i];
    for (int bit = 0; bit < 8; ++bit) {
      crc = static_cast<std::uint8_t>((crc & 0x80) ? (crc << 1) ^ 0x1D : crc << 1);
    }
  }
  return static_cast<std::uint8_t>(crc ^ 0xFF);
}

// Intel (little-endian) bit field of an 8-byte payload.
std::uint64_t bits(const can::Frame& frame, unsigned start, unsigned length) {
  std::uint64_t word = 0;
  for (int b = 7; b >= 0; --b) word = (word << 8) | frame.data[static_cast<std::size_t>(b)];
  return (word >> start) & ((std::uint64_t{1} << length) - 1);
}
void set_bits(can::Frame& frame, unsigned start, unsigned length, std::uint64_t value) {
  std::uint64_t word = 0;
  for (int b = 7; b >= 0; --b) word = (word << 8) | frame.data[static_cast<std::size_t>(b)];
  const std::uint64_t mask = ((std::uint64_t{1} << length) - 1) << start;
  word = (word & ~mask) | ((value << start) & mask);
  for (std::size_t b = 0; b < 8; ++b) frame.data[b] = static_cast<std::uint8_t>(word >> (8 * b));
}

bool crc_ok(const can::Frame& frame) { return crc8_j1850(frame.data.data(), 7) == frame.data[7]; }

class EcuLinkTest : public ::testing::Test {
 protected:
  EcuLinkTest()
      : database_(dbc::parse_file("config/hil.dbc")),
        link_(database_, load_e2e_settings("config/hil.yaml")),
        ecu_side_(medium_),
        sim_side_(medium_) {}

  // Runs the link's 1 ms schedule over [from_ms, to_ms) and collects what the simulator receives.
  std::vector<can::Frame> run(std::int64_t from_ms, std::int64_t to_ms) {
    std::vector<can::Frame> received;
    for (std::int64_t ms = from_ms; ms < to_ms; ++ms) {
      link_.transmit_due(ecu_side_, ms, ms * 1'000'000);
      std::array<can::Frame, 256> buffer{};
      const std::size_t n = sim_side_.receive(buffer);
      for (std::size_t i = 0; i < n; ++i) {
        buffer[i].timestamp_ns = ms;  // when it was sent, in ms, for the tests below
        received.push_back(buffer[i]);
      }
    }
    return received;
  }
  static std::vector<can::Frame> with_id(const std::vector<can::Frame>& frames, std::uint32_t id) {
    std::vector<can::Frame> out;
    for (const auto& f : frames) {
      if (f.id == id) out.push_back(f);
    }
    return out;
  }

  dbc::Database database_;
  EcuLink link_;
  can::VirtualMedium medium_;
  can::VirtualBus ecu_side_;
  can::VirtualBus sim_side_;
};

constexpr std::uint32_t kTorqueId = 256, kBrakeId = 257, kSteerId = 258;

TEST_F(EcuLinkTest, SendsEachCommandOnItsCycleTimeStaggered) {
  const auto frames = run(0, 100);
  const auto torque = with_id(frames, kTorqueId);
  const auto brake = with_id(frames, kBrakeId);
  const auto steer = with_id(frames, kSteerId);
  ASSERT_EQ(torque.size(), 10u);  // GenMsgCycleTime 10 ms
  ASSERT_EQ(brake.size(), 10u);
  ASSERT_EQ(steer.size(), 10u);
  for (std::size_t k = 0; k < 10; ++k) {
    EXPECT_EQ(torque[k].timestamp_ns, static_cast<std::int64_t>(10 * k));
    EXPECT_EQ(brake[k].timestamp_ns, static_cast<std::int64_t>(10 * k + 1));
    EXPECT_EQ(steer[k].timestamp_ns, static_cast<std::int64_t>(10 * k + 2));
  }
  EXPECT_EQ(link_.counters().tx_frames, 30u);
}

TEST_F(EcuLinkTest, LateTickSendsOverdueMessagesOnceWithoutBurst) {
  run(0, 5);  // torque at 0, brake at 1, steer at 2
  // The next call comes 33 ms late: each message was due (10, 11, 12, 20, ...) and is
  // sent exactly once now, then resumes on its own grid (torque next at 40).
  link_.transmit_due(ecu_side_, 38, 0);
  std::array<can::Frame, 16> buffer{};
  EXPECT_EQ(sim_side_.receive(buffer), 3u);
  link_.transmit_due(ecu_side_, 39, 0);
  EXPECT_EQ(sim_side_.receive(buffer), 0u);
  link_.transmit_due(ecu_side_, 40, 0);
  ASSERT_EQ(sim_side_.receive(buffer), 1u);
  EXPECT_EQ(buffer[0].id, kTorqueId);
}

TEST_F(EcuLinkTest, TorqueFrameCarriesValuesCounterAndCrc) {
  EcuCommand command;
  command.drive_torque_Nm = {-10.5, 0.0, 100.0, 2000.0};
  link_.set_command(command);
  const auto torque = with_id(run(0, 50), kTorqueId);
  ASSERT_EQ(torque.size(), 5u);
  for (std::size_t k = 0; k < torque.size(); ++k) {
    const auto& f = torque[k];
    EXPECT_EQ(f.len, 8);
    EXPECT_EQ(bits(f, 0, 13), (1u << 13) - 21u);  // -10.5 Nm / 0.5 = -21, 13-bit two's complement
    EXPECT_EQ(bits(f, 13, 13), 0u);
    EXPECT_EQ(bits(f, 26, 13), 200u);   // 100 Nm
    EXPECT_EQ(bits(f, 39, 13), 4000u);  // 2000 Nm, the top of the range
    EXPECT_EQ(bits(f, 52, 4), k % 16);  // rolling counter from 0
    EXPECT_TRUE(crc_ok(f)) << "frame " << k;
  }
}

TEST_F(EcuLinkTest, WrongCrcCorruptsExactlyTheAskedFrames) {
  run(0, 20);
  link_.faults().start(parse_fault("wrong-crc frames=2"), 20);
  const auto torque = with_id(run(20, 60), kTorqueId);
  ASSERT_EQ(torque.size(), 4u);
  EXPECT_FALSE(crc_ok(torque[0]));
  EXPECT_FALSE(crc_ok(torque[1]));
  EXPECT_TRUE(crc_ok(torque[2]));
  EXPECT_TRUE(crc_ok(torque[3]));
  EXPECT_EQ(link_.faults().affected()[static_cast<std::size_t>(FaultKind::kWrongCrc)], 2u);
}

TEST_F(EcuLinkTest, StuckAndSkippedCounters) {
  run(0, 10);  // counter 0 sent
  link_.faults().start(parse_fault("stuck-counter frames=3"), 10);
  auto torque = with_id(run(10, 50), kTorqueId);
  ASSERT_EQ(torque.size(), 4u);
  EXPECT_EQ(bits(torque[0], 52, 4), 0u);  // repeats the previous counter three times
  EXPECT_EQ(bits(torque[1], 52, 4), 0u);
  EXPECT_EQ(bits(torque[2], 52, 4), 0u);
  EXPECT_EQ(bits(torque[3], 52, 4), 1u);  // then carries on
  EXPECT_TRUE(crc_ok(torque[0]));         // a stuck counter still has a valid CRC
  link_.faults().start(parse_fault("skip-counter steps=5"), 50);
  torque = with_id(run(50, 70), kTorqueId);
  ASSERT_EQ(torque.size(), 2u);
  EXPECT_EQ(bits(torque[0], 52, 4), 7u);  // 1 + 1 + 5
  EXPECT_EQ(bits(torque[1], 52, 4), 8u);
}

TEST_F(EcuLinkTest, SilenceStopsOnlyTheSilencedMessageForItsDuration) {
  run(0, 10);
  link_.faults().start(parse_fault("silence ms=35"), 10);
  const auto frames = run(10, 80);
  const auto torque = with_id(frames, kTorqueId);
  ASSERT_FALSE(torque.empty());
  EXPECT_EQ(torque.front().timestamp_ns, 50);  // 10, 20, 30, 40 silent; 45 is off-cycle
  EXPECT_EQ(with_id(frames, kBrakeId).size(), 7u);
  EXPECT_EQ(link_.faults().affected()[static_cast<std::size_t>(FaultKind::kSilence)], 4u);
}

TEST_F(EcuLinkTest, WrongDlcAndUnknownIdBurst) {
  link_.faults().start(parse_fault("wrong-dlc dlc=5"), 0);
  link_.faults().start(parse_fault("unknown-ids count=5 id=0x600"), 0);
  const auto frames = run(0, 20);
  const auto torque = with_id(frames, kTorqueId);
  ASSERT_EQ(torque.size(), 2u);
  EXPECT_EQ(torque[0].len, 5);
  EXPECT_EQ(torque[1].len, 8);
  for (std::uint32_t id = 0x600; id < 0x605; ++id) EXPECT_EQ(with_id(frames, id).size(), 1u);
  EXPECT_EQ(with_id(frames, 0x605).size(), 0u);
  EXPECT_THROW(link_.check_fault(parse_fault("unknown-ids count=2 id=0x0FF")),
               std::invalid_argument);  // 0x100 is ECU_TorqueCmd
  EXPECT_THROW(link_.faults().start(parse_fault("silence message=ECU_Nothing"), 0),
               std::invalid_argument);
}

// A SIM_WheelSpeeds frame built by hand: 13-bit speeds at 0.05 km/h, counter at 52, CRC in byte 7.
can::Frame wheel_speeds(double fl_kph, double rr_kph, unsigned counter) {
  can::Frame f;
  f.id = 512;
  f.len = 8;
  set_bits(f, 0, 13, static_cast<std::uint64_t>(fl_kph / 0.05 + 0.5));
  set_bits(f, 39, 13, static_cast<std::uint64_t>(rr_kph / 0.05 + 0.5));
  set_bits(f, 52, 4, counter);
  f.data[7] = crc8_j1850(f.data.data(), 7);
  return f;
}

TEST_F(EcuLinkTest, DecodesWheelSpeedsAndRejectsBadFrames) {
  sim_side_.send(wheel_speeds(72.0, 36.0, 0));  // synchronises the counter check: held back
  link_.receive(ecu_side_, 500);
  EXPECT_EQ(link_.feedback().wheel_speeds_ns, -1);
  EXPECT_EQ(link_.counters().rx_sync_held, 1u);
  sim_side_.send(wheel_speeds(72.0, 36.0, 1));
  link_.receive(ecu_side_, 1000);
  EXPECT_NEAR(link_.feedback().wheel_speed_mps[kFL], 20.0, 1e-9);
  EXPECT_NEAR(link_.feedback().wheel_speed_mps[kRR], 10.0, 1e-9);
  EXPECT_EQ(link_.feedback().wheel_speeds_ns, 1000);
  can::Frame bad = wheel_speeds(90.0, 90.0, 2);
  bad.data[7] ^= 0x01;
  sim_side_.send(bad);
  can::Frame short_frame = wheel_speeds(90.0, 90.0, 2);
  short_frame.len = 6;
  sim_side_.send(short_frame);
  link_.receive(ecu_side_, 2000);
  EXPECT_EQ(link_.counters().rx_rejected, 2u);
  EXPECT_NEAR(link_.feedback().wheel_speed_mps[kFL], 20.0, 1e-9);  // kept, not the bad value
  EXPECT_EQ(link_.feedback().wheel_speeds_ns, 1000);
}

TEST_F(EcuLinkTest, RecordsInputTimeoutEdgesFromSimStatus) {
  const auto status = [](unsigned timed_out, unsigned counter) {
    can::Frame f;
    f.id = 528;
    f.len = 8;
    set_bits(f, 4, 4, 1);  // Running
    set_bits(f, 40, 8, 17);
    set_bits(f, 56, 4, counter);
    set_bits(f, 60, 4, timed_out);
    return f;
  };
  sim_side_.send(status(0, 15));  // the counter check synchronises on it: held back
  link_.receive(ecu_side_, 50);
  sim_side_.send(status(0, 0));
  link_.receive(ecu_side_, 100);
  sim_side_.send(status(1, 1));
  link_.receive(ecu_side_, 200);
  sim_side_.send(status(0, 2));
  link_.receive(ecu_side_, 300);
  ASSERT_EQ(link_.timeout_edges().size(), 2u);
  EXPECT_EQ(link_.timeout_edges()[0].at_ns, 200);
  EXPECT_EQ(link_.timeout_edges()[0].inputs_timed_out, 1);
  EXPECT_EQ(link_.timeout_edges()[1].at_ns, 300);
  EXPECT_EQ(link_.feedback().rx_rejected, 17);
  EXPECT_EQ(link_.feedback().sim_state, 1);
}

TEST(SilenceRecord, ReactionTicksCountAcrossTheTickCountersWrap) {
  SilenceRecord r;
  EXPECT_EQ(r.reaction_ticks(), -1);
  r.last_accepted_tick = 1000;
  EXPECT_EQ(r.reaction_ticks(), -1);
  r.timed_out_tick = 1036;
  EXPECT_EQ(r.reaction_ticks(), 36);
  r.last_accepted_tick = 65530;  // TickCounter wrapped between the two
  r.timed_out_tick = 30;
  EXPECT_EQ(r.reaction_ticks(), 36);
  EXPECT_EQ(r.detect_ms(), -1.0);
  r.last_frame_before_ns = 2'000'000;
  r.timed_out_seen_ns = 38'500'000;
  EXPECT_DOUBLE_EQ(r.detect_ms(), 36.5);
}

// SIM_Status as hil-sim sends it: EchoCounter 0..3, SimState 4..7, TickCounter 8..23,
// its own counter 56..59, InputsTimedOut 60..63.
can::Frame sim_status(unsigned echo, unsigned tick, unsigned timed_out, unsigned counter) {
  can::Frame f;
  f.id = 528;
  f.len = 8;
  set_bits(f, 0, 4, echo);
  set_bits(f, 4, 4, timed_out ? 4 : 1);
  set_bits(f, 8, 16, tick);
  set_bits(f, 56, 4, counter);
  set_bits(f, 60, 4, timed_out);
  return f;
}

TEST_F(EcuLinkTest, SilenceTrackerMeasuresTheReactionInTheSimulatorsTicks) {
  SilenceTracker silences(1);
  unsigned counter = 0;
  std::int64_t now = 0;
  const auto status = [&](unsigned echo, unsigned tick, unsigned timed_out) {
    sim_side_.send(sim_status(echo, tick, timed_out, counter++ & 0x0F));
    now += 1'000'000;
    link_.receive(ecu_side_, now);
    silences.update(link_);
  };
  status(4, 65500, 0);  // synchronises the counter check: held back
  status(4, 65501, 0);
  status(5, 65502, 0);  // hil-sim accepted TorqueCmd counter 5 in tick 65502
  silences.start(now, now - 500'000, 5);
  silences.start(now, now, 6);  // beyond the capacity: not recorded
  for (unsigned t = 65503; t < 65502 + 36; ++t) status(5, t & 0xFFFF, 0);
  EXPECT_EQ(silences.records()[0].timed_out_seen_ns, -1);
  status(5, (65502 + 36) & 0xFFFF, 1);  // in timeout 36 ticks later, past the wrap
  ASSERT_EQ(silences.records().size(), 1U);
  const SilenceRecord& r = silences.records()[0];
  EXPECT_EQ(r.last_accepted_tick, 65502);
  EXPECT_EQ(r.reaction_ticks(), 36);
  EXPECT_FALSE(r.recovered());
  status(6, (65502 + 40) & 0xFFFF, 1);
  EXPECT_FALSE(r.recovered());
  status(7, (65502 + 41) & 0xFFFF, 0);
  EXPECT_TRUE(r.recovered());
}

}  // namespace
}  // namespace hil::ecu
