// hil-sim: runs the vehicle model in a fixed-period real-time loop against an
// ECU on a CAN interface. See --help and docs/rt.md.
#include <pthread.h>
#include <signal.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <cmath>
#include <future>
#include <iostream>
#include <memory>
#include <thread>

#include "final_report.hpp"
#include "hil/can/socketcan_bus.hpp"
#include "hil/dbc/database.hpp"
#include "hil/model/vehicle_factory.hpp"
#include "hil/monitor/channels.hpp"
#include "hil/monitor/command_auth.hpp"
#include "hil/rt/clock.hpp"
#include "hil/rt/engine.hpp"
#include "hil/rt/realtime_setup.hpp"
#include "monitor.hpp"
#include "service_notifier.hpp"

namespace {

enum ExitCode : int {
  kExitOk = 0,
  kExitInternal = 1,
  kExitUsage = 2,
  kExitConfig = 3,
  kExitNoRealtime = 4,
  kExitCan = 5,
};

constexpr const char* kDescription =
    "hil-sim - hardware-in-the-loop vehicle simulator\n\n"
    "Runs a vehicle model in a fixed-period real-time loop. Every period it reads the\n"
    "ECU's torque, brake and steering frames from a CAN interface (checking length,\n"
    "checksum and counter), steps the model, and sends wheel speeds, IMU, vehicle state,\n"
    "its own status and the simulated restbus nodes' messages, each at its cycle time.\n"
    "The signal map, the DBC, the vehicle, the period and the interface come from the\n"
    "configuration file given with --config; options given here override it.\n\n"
    "Real time: SCHED_FIFO at loop.priority, mlockall, prefaulted memory, optional CPU\n"
    "affinity (needs root or CAP_SYS_NICE + CAP_IPC_LOCK). Without them hil-sim prints one\n"
    "warning and runs best-effort, unless --require-rt is given.\n\n"
    "Commands (HIL_COMMAND over LCM: reset, pause, road friction, fault injection) are\n"
    "refused unless enabled (commands.enabled in hil.yaml or --accept-commands); with a\n"
    "key (commands.key_file or --command-key-file) only HMAC-SHA256-signed commands with a\n"
    "fresh sequence are taken (see hil-command). Every refused command is counted by cause.\n\n"
    "SIGINT/SIGTERM stop the loop cleanly and print the final statistics. Under systemd\n"
    "(Type=notify) it sends READY=1 once the loop runs and WATCHDOG=1 only while the loop\n"
    "advances.";

constexpr const char* kFooter =
    "EXIT STATUS\n"
    "  0  stopped normally (signal, or --duration elapsed)\n"
    "  1  internal error\n"
    "  2  invalid command line\n"
    "  3  configuration error: hil.yaml, the DBC or the vehicle file (the message names\n"
    "     the file and line), or a command key file that is unreadable, shorter than 32\n"
    "     bytes or open to group or others\n"
    "  4  --require-rt given and SCHED_FIFO, mlockall or the CPU affinity could not be set\n"
    "  5  the CAN interface cannot be opened\n\n"
    "EXAMPLES\n"
    "  ip link add dev vcan0 type vcan && ip link set vcan0 up\n"
    "  hil-sim --config config/hil.yaml --interface vcan0 --duration 20\n"
    "  hil-sim --config config/hil.yaml --check\n"
    "  hil-sim --config config/hil.yaml --lcm-url 'udpm://239.255.76.67:7667?ttl=1' \\\n"
    "          --accept-commands --command-url 'udpm://239.255.76.68:7668?ttl=0' \\\n"
    "          --command-key-file /etc/hil-sim/command.key\n\n"
    "ENVIRONMENT\n"
    "  HIL_ACCEPT_COMMANDS=1, HIL_COMMAND_URL, HIL_COMMAND_KEY_FILE: the same as the\n"
    "  options (for systemd drop-ins: LoadCredential= and HIL_COMMAND_KEY_FILE=%d/...).\n\n"
    "See docs/rt.md for the loop, the miss policy, timeouts and fallbacks, and every\n"
    "key of the configuration file; docs/lcm.md for monitoring and signed commands.";

struct Options {
  std::string config_file;
  std::string interface;
  std::int64_t period_us = 0;
  double duration_s = 0.0;
  bool require_rt = false;
  std::string lcm_url;
  bool lcm_can = false;
  bool no_lcm = false;
  bool accept_commands = false;
  std::string command_url;
  std::string command_key_file;
  int priority = -1;
  int cpu = -2;
  double road_friction = -1.0;  // < 0: not given
  bool check_only = false;
};

// Runs the loop on its own thread, after putting that thread into real-time shape.
class LoopThread {
 public:
  LoopThread(hil::rt::Engine& engine, const hil::rt::SimConfig& config, std::uint64_t tick_limit)
      : engine_(engine), config_(config), tick_limit_(tick_limit) {}

  // Returns the real-time report; the loop starts only if `proceed` says so.
  hil::rt::RealtimeReport start(
      const std::function<bool(const hil::rt::RealtimeReport&)>& proceed) {
    std::promise<hil::rt::RealtimeReport> report_promise;
    std::future<hil::rt::RealtimeReport> report = report_promise.get_future();
    std::promise<bool> go_promise;
    std::future<bool> go = go_promise.get_future();
    thread_ = std::thread(
        [this, report_promise = std::move(report_promise), go = std::move(go)]() mutable {
          hil::rt::RealtimeOptions options;
          options.priority = config_.loop.priority;
          options.cpu = config_.loop.cpu;
          report_promise.set_value(hil::rt::apply_realtime(options));
          if (!go.get()) return;
          hil::rt::LoopConfig loop_config;
          loop_config.period_ns = config_.loop.period_ns;
          loop_config.fault_after_consecutive_misses = config_.loop.fault_after_consecutive_misses;
          hil::rt::MonotonicClock clock;
          hil::rt::PeriodicLoop loop(clock, loop_config);
          loop.run(engine_, stop_, tick_limit_);
          finished_.store(true);
        });
    hil::rt::RealtimeReport result = report.get();
    go_promise.set_value(proceed(result));
    return result;
  }
  void stop() { stop_.store(true); }
  bool finished() const { return finished_.load(); }
  void join() {
    if (thread_.joinable()) thread_.join();
  }

 private:
  hil::rt::Engine& engine_;
  const hil::rt::SimConfig& config_;
  std::uint64_t tick_limit_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> finished_{false};
  std::thread thread_;
};

int run(const Options& options) {
  hil::rt::SimConfig config;
  hil::dbc::Database database;
  std::unique_ptr<hil::model::VehicleModel> model;
  hil::monitor::CommandPolicy commands;
  try {
    config = hil::rt::load_sim_config(options.config_file);
    if (!options.interface.empty()) config.interface = options.interface;
    if (options.period_us > 0) config.loop.period_ns = options.period_us * 1000;
    if (options.priority >= 0) config.loop.priority = options.priority;
    if (options.cpu >= -1) config.loop.cpu = options.cpu;
    if (options.road_friction >= 0.0) config.road_friction = options.road_friction;
    if (options.accept_commands) config.commands.enabled = true;
    if (!options.command_url.empty()) config.commands.url = options.command_url;
    if (!options.command_key_file.empty()) config.commands.key_file = options.command_key_file;
    if (config.commands.url.empty()) {
      config.commands.url =
          options.lcm_url.empty() ? std::string(hil::monitor::kDefaultLcmUrl) : options.lcm_url;
    }
    // Checked whenever named, so that a bad key stops the start-up, not the first command.
    if (!config.commands.key_file.empty()) {
      commands.key = hil::monitor::load_command_key(config.commands.key_file);
    }
    database = hil::dbc::parse_file(config.dbc_file);
    // What the parser tolerated (overlapping signals, a missing ';', ...) is said at start.
    for (const std::string& warning : database.warnings) {
      std::cerr << "hil-sim: warning: " << warning << "\n";
    }
    hil::rt::validate_sim_config(config, database);
    model = hil::model::load_vehicle_model(config.vehicle_file);
  } catch (const std::exception& e) {
    std::cerr << "hil-sim: " << e.what() << "\n";
    return kExitConfig;
  }
  if (options.check_only) {
    std::cout << "hil-sim: " << options.config_file << ": configuration valid ("
              << config.inputs.size() << " inputs, " << config.outputs.size() << " outputs, DBC "
              << config.dbc_file.string() << ", vehicle " << model->name() << ")\n"
              << "hil-sim: HIL_COMMAND "
              << hil::sim::describe_commands(config.commands, !options.no_lcm) << "\n";
    return kExitOk;
  }
  hil::model::InitialCondition initial;
  initial.speed_mps = config.initial_speed_mps;
  model->reset(initial);
  model->set_road_friction(config.road_friction);

  std::unique_ptr<hil::can::SocketCanBus> bus;
  try {
    hil::can::SocketCanOptions bus_options;
    // The kernel drops every identifier the configuration does not read, so a flood
    // of foreign traffic costs the loop nothing.
    static_cast<hil::can::BusOptions&>(bus_options) =
        hil::rt::required_bus_options(config, database);
    bus_options.interface = config.interface;
    bus = std::make_unique<hil::can::SocketCanBus>(bus_options);
  } catch (const std::exception& e) {
    std::cerr << "hil-sim: " << e.what() << "\n";
    return kExitCan;
  }

  auto handoff = std::make_unique<hil::rt::Handoff>();
  std::unique_ptr<hil::rt::Engine> engine;
  try {
    engine = std::make_unique<hil::rt::Engine>(config, database, *model, *bus, *handoff);
  } catch (const std::exception& e) {
    std::cerr << "hil-sim: " << e.what() << "\n";
    return kExitConfig;
  }
  hil::sim::MonitorOptions monitor_options;
  monitor_options.lcm_url = options.lcm_url;
  monitor_options.publish_can = options.lcm_can;
  monitor_options.loop_period_s = static_cast<double>(config.loop.period_ns) * 1e-9;
  monitor_options.enabled = !options.no_lcm;
  monitor_options.command_url = config.commands.url;
  commands.enabled = config.commands.enabled;
  commands.max_clock_offset_ns =
      static_cast<std::int64_t>(std::llround(config.commands.max_clock_offset_s * 1e9));
  monitor_options.commands = std::move(commands);
  std::cout << "hil-sim: HIL_COMMAND "
            << hil::sim::describe_commands(config.commands, monitor_options.enabled) << std::endl;
  std::unique_ptr<hil::sim::MonitorSink> sink = hil::sim::make_monitor_sink(monitor_options);
  handoff->frames.enable(sink->frames_wanted());

  // Signals are taken synchronously by this (monitor) thread only.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

  const std::uint64_t tick_limit =
      options.duration_s > 0.0
          ? static_cast<std::uint64_t>(
                std::llround(options.duration_s * 1e9 / static_cast<double>(config.loop.period_ns)))
          : 0;
  LoopThread loop(*engine, config, tick_limit);
  bool refused = false;
  loop.start([&](const hil::rt::RealtimeReport& report) {
    if (report.complete()) return true;
    std::string causes;
    for (const std::string& f : report.failures) causes += "\n  " + f;
    if (options.require_rt) {
      std::cerr << "hil-sim: error: real-time setup failed (--require-rt):" << causes << "\n";
      refused = true;
      return false;
    }
    std::cerr << "hil-sim: warning: running best-effort, real-time setup incomplete "
                 "(needs root or CAP_SYS_NICE and CAP_IPC_LOCK):"
              << causes << "\n";
    return true;
  });
  if (refused) {
    loop.join();
    return kExitNoRealtime;
  }

  hil::sim::ServiceNotifier notifier;
  bool ready = false;
  const timespec no_wait{0, 0};
  hil::rt::FrameRecord record;
  std::uint64_t last_tick = 0;
  auto last_status = std::chrono::steady_clock::now();
  while (!loop.finished()) {
    if (sigtimedwait(&stop_signals, nullptr, &no_wait) > 0) break;
    if (handoff->snapshots.update()) {
      const hil::rt::Snapshot& snapshot = handoff->snapshots.read();
      last_tick = snapshot.tick;
      sink->on_snapshot(snapshot);
      if (!ready) {
        notifier.ready();
        ready = true;
      }
    }
    while (handoff->frames.pop(record)) sink->on_frame(record, last_tick);
    const auto now = std::chrono::steady_clock::now();
    // No ping before READY=1: until the first snapshot the loop has not ticked once.
    if (ready) notifier.keep_alive(last_tick, now);
    if (now - last_status > std::chrono::seconds(1)) {
      const hil::rt::Snapshot& s = handoff->snapshots.read();
      notifier.status("tick " + std::to_string(s.tick) + ", misses " +
                      std::to_string(s.loop.missed_ticks) + ", frames in " +
                      std::to_string(s.rx.frames_in) + ", rejected " +
                      std::to_string(s.rx.rejected()));
      last_status = now;
    }
    sink->poll(1, handoff->commands);
  }
  notifier.stopping();
  loop.stop();
  loop.join();
  const hil::rt::Snapshot& final_snapshot = engine->snapshot();
  sink->on_stop(final_snapshot);
  hil::sim::print_final_report(std::cout, final_snapshot, config, sink->counters());
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{kDescription, "hil-sim"};
  app.footer(kFooter);
  Options options;
  app.add_option("-c,--config", options.config_file, "Configuration file (hil.yaml)")->required();
  app.add_option("-i,--interface", options.interface,
                 "CAN interface (overrides can.interface), e.g. vcan0, can0");
  app.add_option("-p,--period-us", options.period_us,
                 "Loop period in microseconds (overrides loop.period_us)")
      ->check(CLI::Range(50, 1'000'000));
  app.add_option("-d,--duration", options.duration_s,
                 "Stop after this many seconds (default: run until a signal)")
      ->check(CLI::PositiveNumber);
  app.add_flag("--require-rt", options.require_rt,
               "Exit with status 4 instead of running best-effort when SCHED_FIFO, mlockall or the "
               "CPU affinity cannot be set");
  app.add_option("--priority", options.priority,
                 "SCHED_FIFO priority 1..99, 0 for normal scheduling (overrides loop.priority)")
      ->check(CLI::Range(0, 99));
  app.add_option("--cpu", options.cpu,
                 "Pin the loop thread to this CPU, -1 for none (overrides loop.cpu)")
      ->check(CLI::Range(-1, 1023));
  app.add_option("--road-friction", options.road_friction,
                 "Road friction scale, 1 for the tire data as is (overrides road_friction)")
      ->check(CLI::Range(0.0, 10.0));
  app.add_option("--lcm-url", options.lcm_url,
                 "LCM URL for HIL_STATE/HIL_STATS (and HIL_COMMAND unless --command-url) "
                 "(default: udpm://239.255.76.67:7667?ttl=0)");
  app.add_flag("--lcm-can", options.lcm_can, "Also publish every frame on HIL_CAN");
  app.add_flag("--no-lcm", options.no_lcm,
               "Run without LCM monitoring (no HIL_STATE/HIL_STATS, no HIL_COMMAND)")
      ->excludes("--lcm-url")
      ->excludes("--lcm-can");
  app.add_flag("--accept-commands", options.accept_commands,
               "Take HIL_COMMAND (sets commands.enabled); without it and without the key in "
               "hil.yaml every command is refused and counted as disabled")
      ->envname("HIL_ACCEPT_COMMANDS")
      ->excludes("--no-lcm");
  app.add_option("--command-url", options.command_url,
                 "LCM URL HIL_COMMAND is taken on (overrides commands.url; default: the "
                 "--lcm-url), e.g. udpm://239.255.76.68:7668?ttl=0 while state goes out with ttl=1")
      ->envname("HIL_COMMAND_URL")
      ->excludes("--no-lcm");
  app.add_option("--command-key-file", options.command_key_file,
                 "Shared key (32+ bytes, mode 0400 or 0600) that every command must be signed "
                 "with (overrides commands.key_file); under systemd %d/hil-command-key "
                 "(LoadCredential=)")
      ->envname("HIL_COMMAND_KEY_FILE");
  app.add_flag("--check", options.check_only,
               "Validate the configuration against the DBC and the vehicle file, then exit");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitUsage;
  }
  try {
    return run(options);
  } catch (const std::exception& e) {
    std::cerr << "hil-sim: internal error: " << e.what() << "\n";
    return kExitInternal;
  }
}
