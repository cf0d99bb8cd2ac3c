// hil-latency: round-trip latency of hil-sim over CAN against a minimal echo. See --help.
#include <pthread.h>
#include <sched.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <cinttypes>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <thread>

#include "e2e_settings.hpp"
#include "hil/dbc/database.hpp"
#include "latency_samples.hpp"
#include "periodic_ticker.hpp"
#include "protected_message.hpp"
#include "raw_can_socket.hpp"

namespace {

std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop.store(true); }

constexpr int kExitOk = 0;
constexpr int kExitConfig = 1;
constexpr int kExitBus = 2;
constexpr int kExitNoEcho = 3;

void set_priority(int priority, const char* who) {
  if (priority <= 0) return;
  sched_param param{};
  param.sched_priority = priority;
  if (pthread_setschedparam(pthread_self(), SCHED_FIFO, &param) != 0) {
    std::cerr << "hil-latency: warning: " << who << ": no SCHED_FIFO priority " << priority
              << " (needs CAP_SYS_NICE or RLIMIT_RTPRIO); normal scheduling\n";
  }
}

// The baseline: answers each probe frame at once with the same payload on probe id + 1.
void run_echo(const std::string& interface, std::uint32_t probe_id, int priority,
              std::atomic<std::uint64_t>* answered) {
  set_priority(priority, "echo");
  hil::latency::RawCanSocket socket(interface, {probe_id}, false);
  hil::latency::TimedFrame in;
  while (!g_stop.load()) {
    if (!socket.receive(in, 100)) continue;
    in.frame.id = probe_id + 1;
    if (socket.send(in.frame) && answered != nullptr) answered->fetch_add(1);
  }
}

struct PathResult {
  const char* name;
  const hil::latency::LatencySamples* samples;
};

std::string summary_line(const PathResult& path) {
  const auto& s = *path.samples;
  char line[200];
  std::snprintf(line, sizeof line, "  %-14s %8zu %8" PRIu64 " %9.1f %9.1f %9.1f %9.1f", path.name,
                s.count(), s.lost(), static_cast<double>(s.percentile_ns(0.5)) * 1e-3,
                static_cast<double>(s.percentile_ns(0.99)) * 1e-3,
                static_cast<double>(s.percentile_ns(0.999)) * 1e-3,
                static_cast<double>(s.max_ns()) * 1e-3);
  return line;
}

std::string json_path(const hil::latency::LatencySamples& s) {
  char text[300];
  std::snprintf(text, sizeof text,
                "{\"samples\": %zu, \"lost\": %" PRIu64
                ", \"p50_us\": %.3f, \"p99_us\": %.3f, \"p999_us\": %.3f, \"max_us\": %.3f}",
                s.count(), s.lost(), static_cast<double>(s.percentile_ns(0.5)) * 1e-3,
                static_cast<double>(s.percentile_ns(0.99)) * 1e-3,
                static_cast<double>(s.percentile_ns(0.999)) * 1e-3,
                static_cast<double>(s.max_ns()) * 1e-3);
  return text;
}

// Waits until `match` accepts a frame or deadline_ns (CLOCK_MONOTONIC) passes.
template <typename Match>
bool wait_for(hil::latency::RawCanSocket& socket, std::int64_t deadline_ns, Match&& match) {
  hil::latency::TimedFrame frame;
  for (;;) {
    const std::int64_t left_ns = deadline_ns - hil::ecu::monotonic_now_ns();
    if (left_ns <= 0) return false;
    if (!socket.receive(frame, static_cast<int>((left_ns + 999'999) / 1'000'000))) continue;
    if (match(frame)) return true;
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "hil-latency - round-trip latency of hil-sim over CAN, against a baseline\n\n"
      "measure: every command period, sends ECU_TorqueCmd (zero torque, valid counter and\n"
      "checksum, plus ECU_BrakeCmd and ECU_SteerCmd so that hil-sim's inputs stay healthy)\n"
      "and times how long until a SIM_Status frame echoes its counter (EchoCounter). Then,\n"
      "in the same period and on the same bus, it sends a probe frame (--probe-id) to a\n"
      "minimal echo that answers each frame at once (a thread of this process, or\n"
      "`hil-latency echo` elsewhere) and times that answer: the baseline, what the bus and\n"
      "the kernel cost without any simulator. Departure and arrival are both kernel\n"
      "timestamps (own frames received back, SO_TIMESTAMPNS), one clock for both.\n\n"
      "It prints, for both paths, samples, lost round trips (no answer before the next\n"
      "period), p50, p99, p99.9 and max in microseconds, a histogram of hil-sim's latency,\n"
      "hil-sim's p99 as a ratio to the baseline's p99 and in loop periods (--period-us,\n"
      "default: SIM_Status's cycle time in the DBC). hil-sim answers at its next tick, so\n"
      "expect about half a period at p50 and one period at p99 plus its own jitter.\n\n"
      "echo: only the baseline echo, for running it in another process or on another host.\n\n"
      "EXIT STATUS\n"
      "  0 done; 1 bad option, DBC or YAML; 2 CAN interface could not be opened;\n"
      "  3 hil-sim never answered (is it running on this interface with the same DBC/E2E?)."};
  app.require_subcommand(1);
  std::string interface = "vcan0";
  std::string dbc_path;
  std::string config_path = "config/hil.yaml";
  std::uint32_t probe_id = 0x7F0;
  int priority = 0;
  app.add_option("-i,--interface", interface, "CAN interface")->capture_default_str();
  app.add_option("--probe-id", probe_id, "baseline probe id (the echo answers on id + 1)")
      ->check(CLI::Range(0u, 0x7FEu))
      ->capture_default_str();
  app.add_option("--rt-priority", priority, "SCHED_FIFO priority of the measuring threads")
      ->check(CLI::Range(0, 99))
      ->capture_default_str();

  auto* measure = app.add_subcommand("measure", "measure hil-sim's round trip and the baseline");
  std::size_t count = 1000;
  double duration_s = 0.0;
  double period_us = 0.0;
  bool no_baseline = false;
  bool external_echo = false;
  std::string json_file;
  measure->add_option("--dbc", dbc_path,
                      "DBC of the interface (default: the configuration's dbc:)");
  measure->add_option("-c,--config", config_path, "hil-sim configuration (its e2e: section)")
      ->capture_default_str();
  measure->add_option("-n,--count", count, "round trips to measure")
      ->check(CLI::Range(std::size_t{1}, std::size_t{10'000'000}))
      ->capture_default_str();
  measure->add_option("-d,--duration", duration_s, "seconds to measure (instead of --count)")
      ->check(CLI::PositiveNumber);
  measure->add_option("--period-us", period_us,
                      "hil-sim's loop period for the 'in periods' figure (default: SIM_Status "
                      "cycle time from the DBC)");
  measure->add_flag("--no-baseline", no_baseline, "skip the baseline echo");
  measure->add_flag("--external-echo", external_echo,
                    "the echo runs elsewhere (`hil-latency echo`); do not start the thread");
  measure->add_option("--json", json_file, "also write the results to this file");
  auto* echo = app.add_subcommand("echo", "answer each probe frame at once (the baseline)");
  CLI11_PARSE(app, argc, argv);

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  if (echo->parsed()) {
    try {
      run_echo(interface, probe_id, priority, nullptr);
    } catch (const std::exception& error) {
      std::cerr << "hil-latency: " << error.what() << "\n";
      return kExitBus;
    }
    return kExitOk;
  }

  hil::dbc::Database database;
  std::optional<hil::ecu::TxMessage> torque, brake, steer;
  std::optional<hil::ecu::RxMessage> status;
  std::size_t echo_signal = 0;
  std::uint32_t command_period_ms = 10;
  try {
    if (dbc_path.empty()) dbc_path = hil::ecu::dbc_of_config(config_path).string();
    database = hil::dbc::parse_file(dbc_path);
    const auto e2e = hil::ecu::load_e2e_settings(config_path);
    const auto find = [&](const char* name) -> const hil::dbc::Message& {
      const auto* message = database.find(name);
      if (message == nullptr) throw std::invalid_argument(std::string("DBC has no ") + name);
      return *message;
    };
    const auto e2e_of = [&](const char* name) -> std::optional<hil::dbc::E2eConfig> {
      const auto it = e2e.find(name);
      if (it == e2e.end()) return std::nullopt;
      return it->second;
    };
    torque.emplace(find("ECU_TorqueCmd"), e2e_of("ECU_TorqueCmd"));
    brake.emplace(find("ECU_BrakeCmd"), e2e_of("ECU_BrakeCmd"));
    steer.emplace(find("ECU_SteerCmd"), e2e_of("ECU_SteerCmd"));
    status.emplace(find("SIM_Status"), std::nullopt);
    echo_signal = status->signal("EchoCounter");
    if (torque->e2e() == nullptr) {
      throw std::invalid_argument("ECU_TorqueCmd has no counter in " + config_path +
                                  "'s e2e: section; the echo cannot be matched");
    }
    command_period_ms = torque->message().cycle_time_ms.value_or(10);
    if (period_us <= 0.0) {
      period_us = 1000.0 * status->message().cycle_time_ms.value_or(1);
    }
    if (database.find(probe_id, false) || database.find(probe_id + 1, false)) {
      throw std::invalid_argument("--probe-id: id or id + 1 is used by the DBC");
    }
  } catch (const std::exception& error) {
    std::cerr << "hil-latency: " << error.what() << "\n";
    return kExitConfig;
  }
  if (duration_s > 0.0) {
    count = static_cast<std::size_t>(duration_s * 1000.0 / command_period_ms);
  }

  std::optional<hil::latency::RawCanSocket> socket;
  try {
    socket.emplace(interface,
                   std::vector<std::uint32_t>{torque->message().id, status->message().id, probe_id,
                                              probe_id + 1},
                   true);
  } catch (const std::exception& error) {
    std::cerr << "hil-latency: " << error.what() << "\n";
    return kExitBus;
  }
  set_priority(priority, "measure");
  std::thread echo_thread;
  if (!no_baseline && !external_echo) {
    echo_thread = std::thread([&] {
      try {
        run_echo(interface, probe_id, priority, nullptr);
      } catch (const std::exception& error) {
        std::cerr << "hil-latency: echo: " << error.what() << "\n";
      }
    });
  }

  hil::latency::LatencySamples sim(count), baseline(count);
  const std::int64_t period_ns = static_cast<std::int64_t>(command_period_ms) * 1'000'000;
  // Let the echo thread open its socket before the first probe.
  hil::ecu::PeriodicTicker ticker(period_ns, hil::ecu::monotonic_now_ns() + 20 * period_ns);
  for (std::size_t i = 0; i < count && !g_stop.load(); ++i) {
    ticker.wait();
    // Baseline first, with a small budget of its own, so that a silent hil-sim
    // cannot starve it; then the command, answered before the next period.
    if (!no_baseline) {
      hil::can::Frame probe;
      probe.id = probe_id;
      probe.len = 8;
      for (std::size_t b = 0; b < 8; ++b) probe.data[b] = static_cast<std::uint8_t>(i >> (8 * b));
      socket->send(probe);
      std::int64_t probe_sent_ns = -1;
      const bool answered = wait_for(
          *socket, ticker.deadline_ns() + period_ns / 2, [&](const hil::latency::TimedFrame& f) {
            if (f.frame.data != probe.data) return false;
            if (f.own && f.frame.id == probe_id) {
              probe_sent_ns = f.kernel_ns;
            } else if (!f.own && f.frame.id == probe_id + 1 && probe_sent_ns >= 0) {
              baseline.add(f.kernel_ns - probe_sent_ns);
              return true;
            }
            return false;
          });
      if (!answered) baseline.add_lost();
    }
    const hil::can::Frame command = torque->build();
    const auto counter = static_cast<std::uint64_t>(torque->e2e()->counter());
    socket->send(command);
    socket->send(brake->build());
    socket->send(steer->build());
    std::int64_t sent_ns = -1;
    const bool echoed =
        wait_for(*socket, ticker.deadline_ns() + period_ns * 95 / 100,
                 [&](const hil::latency::TimedFrame& f) {
                   if (f.own && f.frame.id == command.id) {
                     sent_ns = f.kernel_ns;
                   } else if (!f.own && f.frame.id == status->message().id && sent_ns >= 0 &&
                              status->accept(f.frame) && status->raw(echo_signal) == counter) {
                     sim.add(f.kernel_ns - sent_ns);
                     return true;
                   }
                   return false;
                 });
    if (!echoed) sim.add_lost();
  }
  g_stop.store(true);
  if (echo_thread.joinable()) echo_thread.join();

  const double sim_p99_us = static_cast<double>(sim.percentile_ns(0.99)) * 1e-3;
  const double base_p99_us = static_cast<double>(baseline.percentile_ns(0.99)) * 1e-3;
  std::printf("hil-latency on %s: %zu command periods of %u ms; hil-sim loop period %.0f us\n",
              interface.c_str(), sim.count() + static_cast<std::size_t>(sim.lost()),
              command_period_ms, period_us);
  std::printf("  %-14s %8s %8s %9s %9s %9s %9s\n", "path", "samples", "lost", "p50 us", "p99 us",
              "p99.9 us", "max us");
  std::printf("%s\n", summary_line({"hil-sim", &sim}).c_str());
  if (!no_baseline) std::printf("%s\n", summary_line({"baseline echo", &baseline}).c_str());
  std::printf("hil-sim latency histogram (%.0f us bins):\n%s", period_us / 10.0,
              sim.histogram(static_cast<std::int64_t>(period_us * 100.0), 31, 50).c_str());
  const double ratio = base_p99_us > 0.0 ? sim_p99_us / base_p99_us : 0.0;
  std::printf("hil-sim p99 = %.2f loop periods", sim_p99_us / period_us);
  if (!no_baseline) std::printf(" = %.1f x the baseline's p99", ratio);
  std::printf("; p99 - baseline p99 = %.2f periods\n", (sim_p99_us - base_p99_us) / period_us);

  if (!json_file.empty()) {
    std::ofstream out(json_file);
    out << "{\n  \"interface\": \"" << interface << "\",\n  \"period_us\": " << period_us
        << ",\n  \"command_period_ms\": " << command_period_ms << ",\n  \"sim\": " << json_path(sim)
        << ",\n  \"baseline\": " << (no_baseline ? std::string("null") : json_path(baseline))
        << ",\n  \"p99_ratio\": " << ratio << ",\n  \"p99_periods\": " << sim_p99_us / period_us
        << "\n}\n";
    if (!out) {
      std::cerr << "hil-latency: cannot write " << json_file << "\n";
      return kExitConfig;
    }
  }
  return sim.count() == 0 ? kExitNoEcho : kExitOk;
}
