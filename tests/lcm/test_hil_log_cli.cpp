// The hil-log executable on logs written with LCM's eventlog writer: CSV export
// field by field, summary numbers, plots, and damaged logs.
#include <gtest/gtest.h>
#include <lcm/eventlog.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "csv_table.hpp"
#include "hil/monitor/state_message.hpp"
#include "hil/monitor/stats_message.hpp"
#include "subprocess.hpp"
#include "test_snapshots.hpp"

namespace fs = std::filesystem;

namespace {

constexpr int kStates = 300;

class HilLogCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hil_log_cli_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    log_ = (dir_ / "run.lcmlog").string();
    lcm_eventlog_t* log = lcm_eventlog_create(log_.c_str(), "w");
    ASSERT_NE(log, nullptr);
    for (int tick = 0; tick < kStates; ++tick) {
      hil::hil_state_t state{};
      hil::monitor::fill_state_message(hil::test::make_snapshot(static_cast<std::uint64_t>(tick)),
                                       state);
      write(log, "HIL_STATE", state, tick);
      if (tick == kStates - 1) write_stats(log, tick);
    }
    lcm_eventlog_destroy(log);
  }
  void TearDown() override { fs::remove_all(dir_); }

  template <typename Message>
  void write(lcm_eventlog_t* log, const std::string& channel, const Message& message, int tick) {
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(message.getEncodedSize()));
    message.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
    lcm_eventlog_event_t event{};
    event.timestamp = 1'700'000'000'000'000 + tick * 1000;
    event.channellen = static_cast<std::int32_t>(channel.size());
    event.datalen = static_cast<std::int32_t>(bytes.size());
    event.channel = const_cast<char*>(channel.c_str());
    event.data = bytes.data();
    ASSERT_EQ(lcm_eventlog_write_event(log, &event), 0);
    offsets_.push_back(next_offset_);
    next_offset_ += 28 + channel.size() + bytes.size();
  }

  // 1000 ticks: 900 at 20 us, 95 at 35 us, 5 at 80 us: p50 21 us, p99 36 us, p99.9 80.5 us (max).
  void write_stats(lcm_eventlog_t* log, int tick) {
    hil::rt::Snapshot snapshot = hil::test::make_snapshot(static_cast<std::uint64_t>(tick));
    snapshot.loop.ticks = 1000;
    snapshot.loop.latency_histogram_us = {};
    snapshot.loop.latency_histogram_us[20] = 900;
    snapshot.loop.latency_histogram_us[35] = 95;
    snapshot.loop.latency_histogram_us[80] = 5;
    snapshot.loop.latency_min_ns = 20'100;
    snapshot.loop.latency_max_ns = 80'500;
    snapshot.loop.missed_ticks = 2;
    snapshot.rx.checksum_errors = 4;
    hil::hil_stats_t stats{};
    hil::monitor::fill_stats_message(snapshot, {}, stats);
    write(log, "HIL_STATS", stats, tick);
  }

  int hil_log(const std::vector<std::string>& arguments, const std::string& output_name) {
    std::vector<std::string> argv = {HIL_LOG_EXE};
    argv.insert(argv.end(), arguments.begin(), arguments.end());
    return hil::test::run_command(argv, (dir_ / output_name).string());
  }
  std::string text(const std::string& name) const {
    return hil::test::read_text((dir_ / name).string());
  }

  fs::path dir_;
  std::string log_;
  std::vector<std::uint64_t> offsets_;  // of every event, by the format
  std::uint64_t next_offset_ = 0;
};

TEST_F(HilLogCli, CsvHasEveryStateWithEveryFieldBitExact) {
  const std::string csv = (dir_ / "state.csv").string();
  ASSERT_EQ(hil_log({"csv", log_, "--channel", "HIL_STATE", "-o", csv}, "out.txt"), 0)
      << text("out.txt");
  const hil::test::CsvTable table = hil::test::read_csv(csv);
  ASSERT_EQ(table.rows.size(), static_cast<std::size_t>(kStates));
  const auto expected = hil::test::expected_state_columns();
  for (int tick = 0; tick < kStates; ++tick) {
    const hil::rt::Snapshot snapshot = hil::test::make_snapshot(static_cast<std::uint64_t>(tick));
    const auto& row = table.rows[static_cast<std::size_t>(tick)];
    for (const auto& [name, field] : expected) {
      const std::size_t column = table.column(name);
      ASSERT_LT(column, row.size()) << name;
      ASSERT_EQ(hil::test::parse_cell(row[column]), field(snapshot)) << name << " tick " << tick;
    }
  }
}

TEST_F(HilLogCli, CsvFieldsAreChosenAndOrdered) {
  const std::string csv = (dir_ / "some.csv").string();
  ASSERT_EQ(hil_log({"csv", log_, "--fields", "wheel_Fz_N_rl,tick", "-o", csv}, "out.txt"), 0);
  const hil::test::CsvTable table = hil::test::read_csv(csv);
  EXPECT_EQ(table.header, (std::vector<std::string>{"wheel_Fz_N_rl", "tick"}));
  ASSERT_EQ(table.rows.size(), static_cast<std::size_t>(kStates));
  EXPECT_EQ(hil::test::parse_cell(table.rows[7][0]),
            static_cast<long double>(hil::test::make_snapshot(7).outputs.wheel[2].Fz_N));

  EXPECT_EQ(hil_log({"csv", log_, "--fields", "no_such_field"}, "bad.txt"), 1);
  EXPECT_NE(text("bad.txt").find("no field 'no_such_field'"), std::string::npos);
  EXPECT_EQ(hil_log({"csv", log_, "--channel", "NOPE"}, "nope.txt"), 1);
  EXPECT_NE(text("nope.txt").find("HIL_STATE"), std::string::npos) << "lists the channels";
}

TEST_F(HilLogCli, SummaryReportsCountsPercentilesAndMisses) {
  ASSERT_EQ(hil_log({"summary", log_}, "summary.txt"), 0) << text("summary.txt");
  const std::string summary = text("summary.txt");
  EXPECT_NE(summary.find("file intact"), std::string::npos) << summary;
  EXPECT_NE(summary.find("300 states, 0 missing, 0 out of order"), std::string::npos) << summary;
  EXPECT_NE(summary.find("min 20.1 us, p50 21.0, p90 21.0, p99 36.0, p99.9 80.5, max 80.5 us"),
            std::string::npos)
      << summary;
  EXPECT_NE(summary.find("missed 2"), std::string::npos) << summary;
  EXPECT_NE(summary.find("checksum 4"), std::string::npos) << summary;
}

TEST_F(HilLogCli, SummaryFindsMissingStatesAndTheGap) {
  // 100 ticks at 1 ms with ticks 40..49 never published: one 11 ms interval.
  const std::string gappy = (dir_ / "gappy.lcmlog").string();
  lcm_eventlog_t* log = lcm_eventlog_create(gappy.c_str(), "w");
  ASSERT_NE(log, nullptr);
  for (int tick = 0; tick < 100; ++tick) {
    if (tick >= 40 && tick < 50) continue;
    hil::hil_state_t state{};
    hil::monitor::fill_state_message(hil::test::make_snapshot(static_cast<std::uint64_t>(tick)),
                                     state);
    write(log, "HIL_STATE", state, tick);
  }
  lcm_eventlog_destroy(log);
  ASSERT_EQ(hil_log({"summary", gappy}, "gappy.txt"), 0) << text("gappy.txt");
  const std::string summary = text("gappy.txt");
  EXPECT_NE(summary.find("90 states, 10 missing, 0 out of order"), std::string::npos) << summary;
  EXPECT_NE(summary.find("1 gap(s) > 3x median"), std::string::npos) << summary;
  EXPECT_NE(summary.find("gap of 11.000 ms ending at t = 0.050000 s"), std::string::npos)
      << summary;
}

TEST_F(HilLogCli, TruncatedLogReportsTheOffsetAndExportsTheValidStates) {
  const std::uint64_t cut = offsets_[150] + 40;  // inside state 150
  fs::resize_file(log_, cut);
  const std::string csv = (dir_ / "valid.csv").string();
  EXPECT_EQ(hil_log({"csv", log_, "-o", csv}, "csv.txt"), 2);
  const std::string report = text("csv.txt");
  EXPECT_NE(report.find("byte offset " + std::to_string(offsets_[150])), std::string::npos)
      << report;
  EXPECT_NE(report.find("after event 149"), std::string::npos) << report;
  EXPECT_EQ(hil::test::read_csv(csv).rows.size(), 150u);

  EXPECT_EQ(hil_log({"summary", log_}, "summary.txt"), 2);
  EXPECT_NE(text("summary.txt").find("DAMAGED"), std::string::npos);
}

TEST_F(HilLogCli, CorruptedPayloadIsReportedAndLeftOut) {
  // A byte inside state 40's fingerprint: its bytes no longer decode as hil_state_t.
  {
    std::fstream file(log_, std::ios::in | std::ios::out | std::ios::binary);
    file.seekp(static_cast<std::streamoff>(offsets_[40] + 28 + 9 + 2));
    file.put('\x55');
  }
  const std::string csv = (dir_ / "valid.csv").string();
  EXPECT_EQ(hil_log({"csv", log_, "-o", csv}, "csv.txt"), 2);
  EXPECT_NE(text("csv.txt").find("event 40 at byte offset " + std::to_string(offsets_[40])),
            std::string::npos)
      << text("csv.txt");
  const hil::test::CsvTable table = hil::test::read_csv(csv);
  ASSERT_EQ(table.rows.size(), static_cast<std::size_t>(kStates - 1));
  EXPECT_EQ(table.rows[40][table.column("tick")], "41");
}

TEST_F(HilLogCli, PlotWritesEveryPng) {
  const fs::path out = dir_ / "plots";
  ASSERT_EQ(hil_log({"plot", log_, "--out", out.string()}, "plot.txt"), 0) << text("plot.txt");
  for (const char* png : {"speed.png", "yaw_rate.png", "lateral_acceleration.png",
                          "wheel_speeds.png", "torques.png", "latency_histogram.png"}) {
    ASSERT_TRUE(fs::exists(out / png)) << png;
    EXPECT_GT(fs::file_size(out / png), 5000u) << png;
  }
}

}  // namespace
