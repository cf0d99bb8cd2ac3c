// Through real LCM: the publisher sends over UDP multicast (loopback only, in the
// test's own network namespace), lcm-logger records, hil-log reads the file back.
#include <gtest/gtest.h>
#include <sched.h>
#include <signal.h>
#include <time.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <lcm/lcm-cpp.hpp>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "csv_table.hpp"
#include "hil/hil_command_t.hpp"
#include "hil/monitor/command_auth.hpp"
#include "hil/monitor/lcm_publisher.hpp"
#include "hil/rt/clock.hpp"
#include "loopback_multicast.hpp"
#include "subprocess.hpp"
#include "test_snapshots.hpp"

namespace fs = std::filesystem;
using hil::monitor::LcmPublisher;
using hil::monitor::PublisherConfig;

namespace {

constexpr std::int64_t kPeriodNs = 1'000'000;  // 1 kHz

// One port per test so that parallel ctest jobs never hear each other, even if
// they share a network namespace.
std::string url_for_port(int port) {
  return "udpm://239.255.76.67:" + std::to_string(port) + "?ttl=0";
}

// The receiving side asks for a 4 MiB socket buffer (net.core.rmem_max on Debian
// 12): LCM's default lets a logger that is descheduled for ~0.1 s on a loaded
// machine lose datagrams. docs/lcm.md gives lcm-logger the same option.
std::string receiver_url(const std::string& url) { return url + "&recv_buf_size=4194304"; }

// With 8 builds on 2 cores an ordinary-priority lcm-logger is starved for 100+ ms
// at a time and its socket and LCM's ring buffer overflow: measured losses of
// 0.3-3.9 % over 60 s. The test measures the transport, not the scheduler, so
// when permitted (root) the publishing thread and the tools run at SCHED_FIFO 1,
// the lowest real-time priority, as a rig would run its logger.
bool use_lowest_realtime_priority() {
  sched_param param{};
  param.sched_priority = 1;
  return sched_setscheduler(0, SCHED_FIFO, &param) == 0;
}

std::vector<std::string> tool_command(bool realtime, std::vector<std::string> argv) {
  if (realtime) argv.insert(argv.begin(), {"chrt", "-f", "1"});
  return argv;
}

// UDP datagrams the kernel failed to deliver (InErrors: full receive buffers,
// memory pressure, ...), in this network namespace (/proc/net/snmp is per namespace).
long long udp_receive_errors() {
  std::ifstream snmp("/proc/net/snmp");
  std::string line;
  std::vector<std::string> names;
  while (std::getline(snmp, line)) {
    if (line.rfind("Udp:", 0) != 0) continue;
    std::istringstream fields(line.substr(4));
    std::vector<std::string> words((std::istream_iterator<std::string>(fields)),
                                   std::istream_iterator<std::string>());
    if (names.empty()) {
      names = words;
      continue;
    }
    for (std::size_t i = 0; i < names.size() && i < words.size(); ++i) {
      if (names[i] == "InErrors") return std::stoll(words[i]);
    }
  }
  return -1;
}

class LcmRoundTrip : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string why_not = hil::test::isolate_network();
    if (!why_not.empty()) GTEST_SKIP() << "no private loopback multicast: " << why_not;
    dir_ = fs::temp_directory_path() / ("hil_lcm_roundtrip_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    realtime_ = use_lowest_realtime_priority();
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // lcm-logger on url, recording into log; returns once it demonstrably records.
  std::unique_ptr<hil::test::Subprocess> start_logger(const std::string& url,
                                                      const std::string& log) {
    auto logger = std::make_unique<hil::test::Subprocess>(
        tool_command(realtime_, {LCM_LOGGER_EXE, "--flush-interval=10", "-f",
                                 "--lcm-url=" + receiver_url(url), log}),
        log + ".out");
    lcm::LCM probe(url);
    EXPECT_TRUE(probe.good());
    const std::uint8_t ping[4] = {1, 2, 3, 4};
    for (int attempt = 0; attempt < 1000; ++attempt) {
      probe.publish("HIL_PROBE", ping, sizeof ping);
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      std::error_code error;
      if (fs::exists(log, error) && fs::file_size(log, error) > 0) return logger;
    }
    ADD_FAILURE() << "lcm-logger did not record within 10 s: "
                  << hil::test::read_text(log + ".out");
    return logger;
  }

  void stop_logger(hil::test::Subprocess& logger, const std::string& log) {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // let the last datagrams in
    logger.signal(SIGINT);
    EXPECT_EQ(logger.wait(std::chrono::seconds(10)), 0) << hil::test::read_text(log + ".out");
  }

  // n states at 1 kHz on absolute deadlines, ticks first_tick.. ; returns the
  // achieved publishing rate.
  static double publish_states(LcmPublisher& publisher, std::uint64_t first_tick, std::uint64_t n) {
    timespec start{};
    clock_gettime(CLOCK_MONOTONIC, &start);
    timespec deadline = start;
    for (std::uint64_t i = 0; i < n; ++i) {
      publisher.publish(hil::test::make_snapshot(first_tick + i, kPeriodNs));
      deadline.tv_nsec += kPeriodNs;
      if (deadline.tv_nsec >= 1'000'000'000) {
        deadline.tv_nsec -= 1'000'000'000;
        ++deadline.tv_sec;
      }
      while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &deadline, nullptr) == EINTR) {
      }
    }
    timespec end{};
    clock_gettime(CLOCK_MONOTONIC, &end);
    const double seconds = static_cast<double>(end.tv_sec - start.tv_sec) +
                           static_cast<double>(end.tv_nsec - start.tv_nsec) * 1e-9;
    return static_cast<double>(n) / seconds;
  }

  hil::test::CsvTable states_of(const std::string& log) {
    const std::string csv = log + ".csv";
    const int status = hil::test::run_command(
        {HIL_LOG_EXE, "csv", log, "--channel", "HIL_STATE", "-o", csv}, csv + ".out");
    EXPECT_EQ(status, 0) << hil::test::read_text(csv + ".out");
    return hil::test::read_csv(csv);
  }

  fs::path dir_;
  bool realtime_ = false;
};

TEST_F(LcmRoundTrip, EveryStateArrivesInOrderWithEveryField) {
  const char* seconds_env = std::getenv("HIL_LCM_ROUNDTRIP_S");
  const double seconds = seconds_env ? std::atof(seconds_env) : 5.0;
  ASSERT_GT(seconds, 0.0);
  const auto n = static_cast<std::uint64_t>(seconds * 1000.0);
  const std::string url = url_for_port(7711);
  const std::string log = path("roundtrip.lcmlog");

  auto logger = start_logger(url, log);
  PublisherConfig config;
  config.url = url;
  LcmPublisher publisher(config, nullptr);
  ASSERT_TRUE(publisher.lcm_available());
  const long long kernel_drops_before = udp_receive_errors();
  const double rate_hz = publish_states(publisher, 0, n);
  stop_logger(*logger, log);
  const long long kernel_drops = udp_receive_errors() - kernel_drops_before;

  EXPECT_EQ(publisher.counters().states_published, n);
  EXPECT_EQ(publisher.counters().publish_errors, 0u);
  const hil::test::CsvTable table = states_of(log);
  const std::size_t tick_column = table.column("tick");
  ASSERT_LT(tick_column, table.header.size());

  std::uint64_t in_order = 0;
  std::uint64_t loss_bursts = 0;
  std::uint64_t longest_burst = 0;
  long double previous = -1;
  const auto expected = hil::test::expected_state_columns();
  for (const auto& row : table.rows) {
    const long double tick = hil::test::parse_cell(row[tick_column]);
    ASSERT_GT(tick, previous) << "order not kept";
    if (tick > previous + 1) {
      std::printf("[ MEASURED ] ticks %lld..%lld missing\n", static_cast<long long>(previous + 1),
                  static_cast<long long>(tick - 1));
      ++loss_bursts;
      longest_burst = std::max(longest_burst, static_cast<std::uint64_t>(tick - previous - 1));
    }
    previous = tick;
    ++in_order;
    const hil::rt::Snapshot snapshot =
        hil::test::make_snapshot(static_cast<std::uint64_t>(tick), kPeriodNs);
    for (const auto& [name, field] : expected) {
      ASSERT_EQ(hil::test::parse_cell(row[table.column(name)]), field(snapshot))
          << name << " of tick " << static_cast<long long>(tick);
    }
  }
  const std::uint64_t lost = n - std::min<std::uint64_t>(n, table.rows.size());
  std::printf(
      "[ MEASURED ] %llu states published at %.1f Hz over %.1f s, %zu recorded by "
      "lcm-logger, loss %llu (%.4f %%) in %llu burst(s), longest %llu; kernel UDP receive "
      "errors %lld; SCHED_FIFO 1: %s\n",
      static_cast<unsigned long long>(n), rate_hz, seconds, table.rows.size(),
      static_cast<unsigned long long>(lost),
      100.0 * static_cast<double>(lost) / static_cast<double>(n),
      static_cast<unsigned long long>(loss_bursts), static_cast<unsigned long long>(longest_burst),
      kernel_drops, realtime_ ? "yes" : "no (not permitted)");
  RecordProperty("kernel_udp_receive_errors", std::to_string(kernel_drops));
  RecordProperty("states_published", std::to_string(n));
  RecordProperty("states_recorded", std::to_string(table.rows.size()));
  RecordProperty("publish_rate_hz", std::to_string(rate_hz));
  // The acceptance run (HIL_LCM_ROUNDTRIP_S set, 60 s in docs/lcm.md) must lose
  // nothing. The short ctest run shares a 2-core VM with the rest of the suite and
  // other builds; there it has lost 11 and 54 of 5000 in single bursts with no kernel
  // UDP error (inside lcm-logger's user-space path), so it allows 1 %.
  const std::uint64_t allowed = seconds_env ? 0 : n / 100;
  EXPECT_LE(lost, allowed) << "loss " << lost << " of " << n << "; lcm-logger said:\n"
                           << hil::test::read_text(log + ".out");
  EXPECT_EQ(in_order, table.rows.size());
}

TEST_F(LcmRoundTrip, ReplayedLogRecordsTheSameStates) {
  const std::string url = url_for_port(7712);
  const std::string replay_url = url_for_port(7713);
  const std::string original = path("original.lcmlog");
  const std::string replayed = path("replayed.lcmlog");
  {
    auto logger = start_logger(url, original);
    PublisherConfig config;
    config.url = url;
    LcmPublisher publisher(config, nullptr);
    publish_states(publisher, 1000, 1000);
    stop_logger(*logger, original);
  }
  auto logger = start_logger(replay_url, replayed);
  ASSERT_EQ(hil::test::run_command(
                tool_command(realtime_, {LCM_LOGPLAYER_EXE, "--lcm-url=" + replay_url, original}),
                path("logplayer.out"), std::chrono::seconds(60)),
            0)
      << hil::test::read_text(path("logplayer.out"));
  stop_logger(*logger, replayed);

  const hil::test::CsvTable first = states_of(original);
  const hil::test::CsvTable second = states_of(replayed);
  ASSERT_EQ(first.rows.size(), 1000u);
  ASSERT_EQ(second.rows.size(), first.rows.size());
  ASSERT_EQ(first.header, second.header);
  // Every field of the state but the log's own receive time.
  ASSERT_EQ(first.header[0], "log_time_us");
  for (std::size_t i = 0; i < first.rows.size(); ++i) {
    ASSERT_TRUE(std::equal(first.rows[i].begin() + 1, first.rows[i].end(),
                           second.rows[i].begin() + 1, second.rows[i].end()))
        << "state " << i;
  }
}

TEST_F(LcmRoundTrip, FramesAreRecordedOnHilCanWithDirectionAndPayload) {
  const std::string url = url_for_port(7717);
  const std::string log = path("frames.lcmlog");
  auto logger = start_logger(url, log);
  PublisherConfig config;
  config.url = url;
  config.publish_can = true;
  LcmPublisher publisher(config, nullptr);
  constexpr int kFrames = 200;
  for (int i = 0; i < kFrames; ++i) {
    hil::rt::FrameRecord record;
    record.direction = i % 2 ? hil::rt::FrameDirection::kSent : hil::rt::FrameDirection::kReceived;
    record.timestamp_ns = 1'700'000'000'000'000'000 + i;
    record.frame.id = 0x100 + static_cast<std::uint32_t>(i % 4);
    record.frame.len = 8;
    for (std::uint8_t b = 0; b < 8; ++b) {
      record.frame.data[b] = static_cast<std::uint8_t>(i + b);
    }
    publisher.publish_frame(record, static_cast<std::uint64_t>(i / 2));
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  stop_logger(*logger, log);
  EXPECT_EQ(publisher.counters().frames_published, static_cast<std::uint64_t>(kFrames));

  const std::string csv = log + ".csv";
  ASSERT_EQ(hil::test::run_command({HIL_LOG_EXE, "csv", log, "--channel", "HIL_CAN", "--fields",
                                    "timestamp_ns,tick,direction,id,len,data", "-o", csv},
                                   csv + ".out"),
            0)
      << hil::test::read_text(csv + ".out");
  const hil::test::CsvTable table = hil::test::read_csv(csv);
  ASSERT_EQ(table.rows.size(), static_cast<std::size_t>(kFrames));
  for (int i = 0; i < kFrames; ++i) {
    const auto& row = table.rows[static_cast<std::size_t>(i)];
    char payload[17];
    for (int b = 0; b < 8; ++b) std::snprintf(payload + 2 * b, 3, "%02X", (i + b) & 0xFF);
    EXPECT_EQ(row, (std::vector<std::string>{std::to_string(1'700'000'000'000'000'000 + i),
                                             std::to_string(i / 2), std::to_string(i % 2),
                                             std::to_string(0x100 + i % 4), "8", payload}))
        << "frame " << i;
  }
}

// Handles commands until the publisher has counted `expected` received (or 2 s).
void handle_until_received(LcmPublisher& publisher, std::uint64_t expected) {
  for (int i = 0; i < 200 && publisher.counters().commands_received < expected; ++i) {
    publisher.handle_commands(10);
  }
}

std::int64_t realtime_now_ns() { return hil::rt::MonotonicClock().wall_ns(); }

TEST_F(LcmRoundTrip, CommandsReachTheCallbackAndInvalidOnesAreCounted) {
  const std::string url = url_for_port(7714);
  PublisherConfig config;
  config.url = url;
  config.commands.enabled = true;  // unsigned: no key
  std::vector<hil::rt::Command> received;
  bool queue_full = false;
  LcmPublisher publisher(config, [&](const hil::rt::Command& c) {
    if (queue_full) return false;
    received.push_back(c);
    return true;
  });
  ASSERT_TRUE(publisher.lcm_available());

  lcm::LCM sender(url);
  hil::hil_command_t pause{};
  pause.sequence = 7;
  pause.command = hil::hil_command_t::PAUSE;
  hil::hil_command_t bogus{};
  bogus.sequence = 8;
  bogus.command = 99;
  sender.publish("HIL_COMMAND", &pause);
  sender.publish("HIL_COMMAND", &bogus);
  const std::uint8_t garbage[5] = {1, 2, 3, 4, 5};
  sender.publish("HIL_COMMAND", garbage, sizeof garbage);

  handle_until_received(publisher, 3);
  ASSERT_EQ(received.size(), 1u);
  EXPECT_EQ(received[0].type, hil::rt::CommandType::kPause);
  EXPECT_EQ(publisher.counters().commands_received, 3u);
  EXPECT_EQ(publisher.counters().commands_rejected, 2u);
  EXPECT_EQ(publisher.counters().commands_rejected_by.invalid, 2u);

  // A valid command the loop cannot take (its queue is full) is counted, not lost silently.
  queue_full = true;
  sender.publish("HIL_COMMAND", &pause);
  handle_until_received(publisher, 4);
  EXPECT_EQ(received.size(), 1u);
  EXPECT_EQ(publisher.counters().commands_rejected, 3u);
  EXPECT_EQ(publisher.counters().commands_rejected_by.queue_full, 1u);
}

TEST_F(LcmRoundTrip, CommandsAreIgnoredAndCountedUnlessEnabled) {
  const std::string url = url_for_port(7717);
  PublisherConfig config;  // the default: commands off
  config.url = url;
  int applied = 0;
  LcmPublisher publisher(config, [&](const hil::rt::Command&) { return ++applied > 0; });
  ASSERT_TRUE(publisher.lcm_available());
  EXPECT_FALSE(publisher.counters().commands_enabled);
  lcm::LCM sender(url);
  hil::hil_command_t pause{};
  pause.sequence = realtime_now_ns();
  pause.command = hil::hil_command_t::PAUSE;
  sender.publish("HIL_COMMAND", &pause);
  sender.publish("HIL_COMMAND", &pause);
  handle_until_received(publisher, 2);
  EXPECT_EQ(applied, 0);
  EXPECT_EQ(publisher.counters().commands_received, 2u);
  EXPECT_EQ(publisher.counters().commands_rejected_by.disabled, 2u);
  EXPECT_EQ(publisher.counters().commands_rejected, 2u);
}

// The rig's setup: a key, commands on their own URL. hil-command signs one with the
// key file; forged, replayed and unsigned ones are refused by cause; the signed one
// is applied exactly once.
TEST_F(LcmRoundTrip, OnlySignedFreshCommandsOnTheCommandUrlAreApplied) {
  const std::string state_url = url_for_port(7718);
  const std::string command_url = url_for_port(7719);
  std::vector<std::uint8_t> key_bytes(32);
  for (std::size_t i = 0; i < key_bytes.size(); ++i)
    key_bytes[i] = static_cast<std::uint8_t>(i * 7);
  const std::string key_file = path("command.key");
  const std::string wrong_key_file = path("wrong.key");
  {
    std::ofstream(key_file, std::ios::binary)
        .write(reinterpret_cast<const char*>(key_bytes.data()), 32);
    std::ofstream(wrong_key_file, std::ios::binary) << std::string(32, 'w');
  }
  fs::permissions(key_file, fs::perms::owner_read);
  fs::permissions(wrong_key_file, fs::perms::owner_read);

  PublisherConfig config;
  config.url = state_url;
  config.command_url = command_url;
  config.commands.enabled = true;
  config.commands.key = hil::monitor::load_command_key(key_file);
  std::vector<hil::rt::Command> applied;
  LcmPublisher publisher(config, [&](const hil::rt::Command& c) {
    applied.push_back(c);
    return true;
  });
  ASSERT_TRUE(publisher.lcm_available());
  EXPECT_TRUE(publisher.counters().commands_enabled);
  EXPECT_TRUE(publisher.counters().commands_authenticated);

  // A signed command on the state URL never reaches the gate: nobody listens there.
  lcm::LCM on_state_url(state_url);
  lcm::LCM sender(command_url);
  hil::hil_command_t pause{};
  pause.sequence = realtime_now_ns();
  pause.command = hil::hil_command_t::PAUSE;
  hil::monitor::sign_command(*config.commands.key, pause);
  on_state_url.publish("HIL_COMMAND", &pause);
  publisher.handle_commands(200);
  EXPECT_EQ(publisher.counters().commands_received, 0u);

  // Signed: applied. Sent again (a replay): refused.
  sender.publish("HIL_COMMAND", &pause);
  handle_until_received(publisher, 1);
  sender.publish("HIL_COMMAND", &pause);
  handle_until_received(publisher, 2);
  // Unsigned, and forged (signed with another key).
  hil::hil_command_t resume{};
  resume.sequence = realtime_now_ns();
  resume.command = hil::hil_command_t::RESUME;
  sender.publish("HIL_COMMAND", &resume);
  handle_until_received(publisher, 3);
  hil::monitor::sign_command(hil::monitor::load_command_key(wrong_key_file), resume);
  sender.publish("HIL_COMMAND", &resume);
  handle_until_received(publisher, 4);
  ASSERT_EQ(applied.size(), 1u);
  EXPECT_EQ(applied[0].type, hil::rt::CommandType::kPause);

  // hil-command with the right key and with the wrong one.
  const std::string out = path("hil-command.out");
  ASSERT_EQ(hil::test::run_command({HIL_COMMAND_EXE, "--lcm-url", command_url, "--key-file",
                                    key_file, "friction", "0.3"},
                                   out),
            0)
      << hil::test::read_text(out);
  handle_until_received(publisher, 5);
  ASSERT_EQ(
      hil::test::run_command(
          {HIL_COMMAND_EXE, "--lcm-url", command_url, "--key-file", wrong_key_file, "resume"}, out),
      0)
      << hil::test::read_text(out);
  handle_until_received(publisher, 6);

  ASSERT_EQ(applied.size(), 2u);
  EXPECT_EQ(applied[1].type, hil::rt::CommandType::kSetRoadFriction);
  EXPECT_EQ(applied[1].value, 0.3);
  const hil::monitor::MonitorCounters& counts = publisher.counters();
  EXPECT_EQ(counts.commands_received, 6u);
  EXPECT_EQ(counts.commands_rejected, 4u);
  EXPECT_EQ(counts.commands_rejected_by.replayed, 1u);
  EXPECT_EQ(counts.commands_rejected_by.unsigned_commands, 1u);
  EXPECT_EQ(counts.commands_rejected_by.bad_tag, 2u);
  EXPECT_EQ(counts.commands_rejected_by.disabled + counts.commands_rejected_by.invalid +
                counts.commands_rejected_by.clock + counts.commands_rejected_by.queue_full,
            0u);
}

TEST(LcmPublisherFailure, SurvivesAnUrlThatCannotBeCreated) {
  // Without a multicast route LCM's udpm provider refuses to start.
  const std::string why_not = hil::test::isolate_network(hil::test::MulticastRoute::kNone);
  if (!why_not.empty()) GTEST_SKIP() << why_not;
  PublisherConfig config;
  config.url = url_for_port(7715);
  LcmPublisher publisher(config, nullptr);
  EXPECT_FALSE(publisher.lcm_available());
  for (std::uint64_t tick = 0; tick < 100; ++tick) {
    publisher.publish(hil::test::make_snapshot(tick, kPeriodNs));
  }
  EXPECT_EQ(publisher.counters().states_published, 0u);
  EXPECT_EQ(publisher.counters().not_published, 100u + 1u);  // every state and the first stats
  EXPECT_EQ(publisher.handle_commands(0), 0);
}

TEST(LcmPublisherFailure, KeepsGoingWhenTheNetworkVanishesUnderIt) {
  const std::string why_not = hil::test::isolate_network();
  if (!why_not.empty()) GTEST_SKIP() << why_not;
  PublisherConfig config;
  config.url = url_for_port(7716);
  LcmPublisher publisher(config, nullptr);
  ASSERT_TRUE(publisher.lcm_available());
  publisher.publish(hil::test::make_snapshot(0, kPeriodNs));
  EXPECT_EQ(publisher.counters().states_published, 1u);

  ASSERT_EQ(hil::test::run_command({"ip", "route", "del", "224.0.0.0/4", "dev", "lo"}, "/dev/null"),
            0);
  for (std::uint64_t tick = 1; tick <= 100; ++tick) {
    publisher.publish(hil::test::make_snapshot(tick, kPeriodNs));
  }
  EXPECT_EQ(publisher.counters().states_published, 1u);
  EXPECT_EQ(publisher.counters().publish_errors, 100u);
  EXPECT_EQ(publisher.handle_commands(0), 0);
}

}  // namespace
