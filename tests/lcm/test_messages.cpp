// Snapshot -> LCM message -> bytes -> hil-log's columns, without a network: every
// HIL_STATE column carries the snapshot field docs/lcm.md says it does, bit-exact.
#include <gtest/gtest.h>

#include <limits>
#include <sstream>
#include <vector>

#include "csv_table.hpp"
#include "hil/monitor/can_frame_message.hpp"
#include "hil/monitor/state_message.hpp"
#include "hil/monitor/stats_message.hpp"
#include "message_columns.hpp"
#include "test_snapshots.hpp"

namespace {

template <typename Message>
std::vector<std::uint8_t> encode(const Message& message) {
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(message.getEncodedSize()));
  EXPECT_EQ(message.encode(bytes.data(), 0, static_cast<int>(bytes.size())),
            static_cast<int>(bytes.size()));
  return bytes;
}

std::string column_text(const hil::log::MessageColumns& columns, const std::string& name) {
  const auto& names = columns.names();
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) return "<no column " + name + ">";
  std::ostringstream out;
  columns.write(out, static_cast<std::size_t>(it - names.begin()));
  return out.str();
}

}  // namespace

TEST(StateMessage, EveryColumnCarriesItsSnapshotFieldExactly) {
  const hil::rt::Snapshot snapshot = hil::test::make_snapshot(12345);
  hil::hil_state_t message{};
  hil::monitor::fill_state_message(snapshot, message);
  const std::vector<std::uint8_t> bytes = encode(message);

  auto columns = hil::log::columns_for_message(bytes);
  ASSERT_NE(columns, nullptr);
  EXPECT_EQ(columns->type_name(), "hil_state_t");
  ASSERT_TRUE(columns->decode(bytes));
  const auto expected = hil::test::expected_state_columns();
  EXPECT_EQ(columns->names().size(), expected.size()) << "a column is not documented or missing";
  for (const auto& [name, field] : expected) {
    EXPECT_EQ(hil::test::parse_cell(column_text(*columns, name)), field(snapshot)) << name;
  }
}

TEST(StateMessage, DecodeRejectsTruncatedAndForeignBytes) {
  hil::hil_state_t message{};
  hil::monitor::fill_state_message(hil::test::make_snapshot(1), message);
  std::vector<std::uint8_t> bytes = encode(message);
  auto columns = hil::log::columns_for_message(bytes);
  ASSERT_NE(columns, nullptr);
  bytes.pop_back();
  EXPECT_FALSE(columns->decode(bytes));
  bytes.push_back(0);
  bytes.push_back(0);  // one byte too many is not one message either
  EXPECT_FALSE(columns->decode(bytes));
  const std::vector<std::uint8_t> foreign(64, 0x5A);
  EXPECT_EQ(hil::log::columns_for_message(foreign), nullptr);
}

TEST(StatsMessage, PercentilesHistogramAndCountersFromTheSnapshot) {
  hil::rt::Snapshot snapshot = hil::test::make_snapshot(999);
  snapshot.loop.latency_histogram_us = {};
  snapshot.loop.latency_histogram_us[12] = 980;  // 12..13 us
  snapshot.loop.latency_histogram_us[30] = 19;
  snapshot.loop.latency_histogram_us[hil::rt::kLatencyBins - 1] = 1;  // overflow
  snapshot.loop.latency_min_ns = 12'100;
  snapshot.loop.latency_max_ns = 1'500'000;
  snapshot.rx.checksum_errors = 3;
  snapshot.rx.out_of_range = 9;
  snapshot.rx.fault_dropped = 10;
  snapshot.commands_applied = 11;
  snapshot.commands_rejected = 12;
  snapshot.model_rejected_steps = 13;
  snapshot.frames_mirror_dropped = 14;
  snapshot.sim_state = hil::rt::SimState::kEcuTimeout;
  snapshot.rx.counter_errors = 4;
  snapshot.rx.wrong_length = 5;
  snapshot.rx.unknown_id = 6;
  snapshot.rx.timeouts = 7;
  snapshot.bus_state = hil::can::BusState::kBusOff;
  snapshot.bus.rx_dropped_by_kernel = 8;
  hil::monitor::MonitorCounters monitor;
  monitor.states_published = 41;
  monitor.states_not_seen = 2;

  hil::hil_stats_t message{};
  hil::monitor::fill_stats_message(snapshot, monitor, message);
  EXPECT_EQ(message.latency_p50_ns, 13'000);   // rank 500 of 1000
  EXPECT_EQ(message.latency_p90_ns, 13'000);   // rank 900
  EXPECT_EQ(message.latency_p99_ns, 31'000);   // rank 990: the 19 in bin 30
  EXPECT_EQ(message.latency_p999_ns, 31'000);  // rank 999: the last one in bin 30
  EXPECT_EQ(message.latency_bin_count, 1000);
  ASSERT_EQ(message.latency_histogram_us.size(), 1000u);
  EXPECT_EQ(message.latency_histogram_us[12], 980);
  EXPECT_EQ(message.latency_histogram_us[999], 1);
  EXPECT_EQ(message.rejected_checksum, 3);
  EXPECT_EQ(message.rejected_counter, 4);
  EXPECT_EQ(message.rejected_wrong_length, 5);
  EXPECT_EQ(message.rejected_unknown_id, 6);
  EXPECT_EQ(message.timeouts, 7);
  EXPECT_EQ(message.bus_state, hil::hil_stats_t::BUS_BUS_OFF);
  EXPECT_EQ(message.bus_rx_dropped_by_kernel, 8);
  EXPECT_EQ(message.rejected_out_of_range, 9);
  EXPECT_EQ(message.fault_dropped, 10);
  EXPECT_EQ(message.commands_applied, 11);
  EXPECT_EQ(message.commands_rejected, 12);
  EXPECT_EQ(message.model_rejected_steps, 13);
  EXPECT_EQ(message.frames_mirror_dropped, 14);
  EXPECT_EQ(message.sim_state, hil::hil_state_t::SIM_ECU_TIMEOUT);
  EXPECT_EQ(message.monitor_states_published, 41);
  EXPECT_EQ(message.monitor_states_not_seen, 2);
  // The histogram survives the wire.
  const std::vector<std::uint8_t> bytes = encode(message);
  hil::hil_stats_t decoded;
  ASSERT_EQ(decoded.decode(bytes.data(), 0, static_cast<int>(bytes.size())),
            static_cast<int>(bytes.size()));
  EXPECT_EQ(decoded.latency_histogram_us, message.latency_histogram_us);
}

TEST(StatsMessage, CarriesTheCommandModeAndEveryRefusalCause) {
  hil::monitor::MonitorCounters monitor;
  monitor.commands_enabled = true;
  monitor.commands_authenticated = true;
  monitor.commands_received = 100;
  monitor.commands_rejected = 1 + 2 + 3 + 4 + 5 + 6 + 7;
  monitor.commands_rejected_by = {1, 2, 3, 4, 5, 6, 7};
  hil::hil_stats_t message{};
  hil::monitor::fill_stats_message(hil::rt::Snapshot{}, monitor, message);
  EXPECT_EQ(message.commands_enabled, 1);
  EXPECT_EQ(message.commands_authenticated, 1);
  EXPECT_EQ(message.monitor_commands_received, 100);
  EXPECT_EQ(message.monitor_commands_rejected, 28);
  EXPECT_EQ(message.monitor_commands_rejected_disabled, 1);
  EXPECT_EQ(message.monitor_commands_rejected_invalid, 2);
  EXPECT_EQ(message.monitor_commands_rejected_unsigned, 3);
  EXPECT_EQ(message.monitor_commands_rejected_bad_tag, 4);
  EXPECT_EQ(message.monitor_commands_rejected_replayed, 5);
  EXPECT_EQ(message.monitor_commands_rejected_clock, 6);
  EXPECT_EQ(message.monitor_commands_rejected_queue_full, 7);
  hil::hil_stats_t off{};
  hil::monitor::fill_stats_message(hil::rt::Snapshot{}, {}, off);
  EXPECT_EQ(off.commands_enabled, 0);  // the default
  EXPECT_EQ(off.commands_authenticated, 0);
}

TEST(StatsMessage, HistogramBinsSaturateInsteadOfWrapping) {
  hil::rt::Snapshot snapshot;
  snapshot.loop.latency_histogram_us[5] = std::numeric_limits<std::uint32_t>::max();
  hil::hil_stats_t message{};
  hil::monitor::fill_stats_message(snapshot, {}, message);
  EXPECT_EQ(message.latency_histogram_us[5], std::numeric_limits<std::int32_t>::max());
}

TEST(CanFrameMessage, CarriesDirectionTimestampAndPayload) {
  hil::rt::FrameRecord record;
  record.direction = hil::rt::FrameDirection::kSent;
  record.timestamp_ns = 1'700'000'000'123'456'789;
  hil::can::Frame& frame = record.frame;
  frame.id = 0x18DAF110;
  frame.extended = true;
  frame.fd = true;
  frame.brs = true;
  frame.len = 12;
  for (std::uint8_t i = 0; i < 12; ++i) frame.data[i] = static_cast<std::uint8_t>(0xA0 + i);
  frame.data[12] = 0xFF;   // beyond len: must not appear
  frame.timestamp_ns = 5;  // the record's time stamp is the one that counts
  hil::hil_can_frame_t message{};
  hil::monitor::fill_can_frame_message(record, 77, message);
  EXPECT_EQ(message.direction, hil::hil_can_frame_t::TX);
  EXPECT_EQ(message.id, 0x18DAF110);
  EXPECT_EQ(message.timestamp_ns, 1'700'000'000'123'456'789);
  EXPECT_EQ(message.tick, 77);
  EXPECT_EQ(message.len, 12);
  EXPECT_EQ(message.data[12], 0);

  const std::vector<std::uint8_t> bytes = encode(message);
  auto columns = hil::log::columns_for_message(bytes);
  ASSERT_NE(columns, nullptr);
  ASSERT_TRUE(columns->decode(bytes));
  EXPECT_EQ(column_text(*columns, "data"), "A0A1A2A3A4A5A6A7A8A9AAAB");
  EXPECT_EQ(column_text(*columns, "direction"), "1");
  EXPECT_EQ(column_text(*columns, "extended"), "1");
}
