// hil-ecu: an ECU emulator for hil-sim. See --help.
#include <poll.h>
#include <pthread.h>
#include <sched.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "behaviour.hpp"
#include "e2e_settings.hpp"
#include "ecu_link.hpp"
#include "fault.hpp"
#include "hil/can/socketcan_bus.hpp"
#include "hil/dbc/database.hpp"
#include "periodic_ticker.hpp"
#include "silence_tracker.hpp"
#include "speed_hold_monitor.hpp"

namespace {

std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop.store(true); }

constexpr int kExitOk = 0;
constexpr int kExitConfig = 1;
constexpr int kExitBus = 2;

// Fault lines typed on stdin, handed to the periodic loop (which only try-locks).
class StdinFaults {
 public:
  void start() {
    thread_ = std::thread([this] {
      std::string line;
      while (!g_stop.load()) {
        pollfd fd{STDIN_FILENO, POLLIN, 0};
        if (::poll(&fd, 1, 100) <= 0) continue;
        if (!std::getline(std::cin, line)) break;
        if (line.empty() || line[0] == '#') continue;
        std::lock_guard lock(mutex_);
        lines_.push_back(line);
      }
    });
  }
  ~StdinFaults() {
    if (thread_.joinable()) thread_.join();
  }
  bool take(std::vector<std::string>& out) {
    std::unique_lock lock(mutex_, std::try_to_lock);
    if (!lock.owns_lock() || lines_.empty()) return false;
    out.swap(lines_);
    return true;
  }

 private:
  std::thread thread_;
  std::mutex mutex_;
  std::vector<std::string> lines_;
};

std::string json_escape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "hil-ecu - ECU emulator for hil-sim\n\n"
      "Speaks the default CAN interface (config/hil.dbc) from the ECU's side: sends\n"
      "ECU_TorqueCmd, ECU_BrakeCmd and ECU_SteerCmd on their DBC cycle times with rolling\n"
      "counters and checksums as configured for hil-sim (the e2e: of each input and output\n"
      "in config/hil.yaml, so both ends agree), and\n"
      "reads the simulator's SIM_WheelSpeeds, SIM_Imu1/2, SIM_VehicleState and SIM_Status\n"
      "frames, checking their counters and checksums. A 1 ms loop on absolute deadlines\n"
      "(clock_nanosleep) runs the chosen behaviour and sends what is due.\n\n"
      "MODES\n"
      "  idle    zero torque and brake, straight steering (a well-behaved silent partner)\n"
      "  speed   PI speed controller on the vehicle speed estimated from the non-driven\n"
      "          wheels' speeds; drives the driven axle, brakes all wheels when too fast\n"
      "  launch  full torque (--launch-torque-nm per driven wheel) from standstill\n"
      "  --scenario FILE  a driver manoeuvre (config/scenarios/*.yaml: step steer, sine with\n"
      "          dwell, launch, brake to stop, steady circle; see config/scenarios/README.md):\n"
      "          the speed PI first brings the car to the scenario's initial_speed_mps and\n"
      "          holds it 1 s, then the manoeuvre runs (its speed and yaw-rate feedback from\n"
      "          the wheel-speed and IMU frames), then the ECU coasts\n"
      "  Any mode can run through the traction controller (--traction): per driven wheel,\n"
      "  slip = (v_wheel - v_ref) / max(v_ref, 1 m/s) against the non-driven wheels'\n"
      "  speed, and a PI on the wheel's speed above --slip-target removes torque (tuned\n"
      "  for the 10 ms wheel-speed and torque frames; a launch on a 0.3 road settles\n"
      "  near the target, see tests/ecu/vcan/traction.sh).\n"
      "  With --drive all there is no free-rolling wheel: the slowest wheel is the reference.\n"
      "  Wheel speeds older than 100 ms (or none yet): the ECU commands zero torque.\n"};
  app.footer(
      "FAULTS\n"
      "  --fault LINE (repeatable) and, with --faults-stdin, one LINE per stdin line:\n"
      "    KIND [message=NAME] [at=MS] [frames=N] [steps=N] [ms=N] [dlc=N] [count=N] [id=ID]\n"
      "  KIND           effect on message (default ECU_TorqueCmd; 'all' for every command)\n"
      "  wrong-crc      the next `frames` frames carry a corrupted checksum\n"
      "  stuck-counter  the next `frames` frames repeat the previous counter\n"
      "  skip-counter   the next frame's counter jumps `steps` values ahead\n"
      "  silence        the message is not sent for `ms` milliseconds\n"
      "  wrong-dlc      the next `frames` frames are sent with length `dlc`\n"
      "  unknown-ids    a burst of `count` frames with ids from `id` (default 0x7A0) up\n"
      "  at=MS starts the fault MS milliseconds after the start (default: at once).\n\n"
      "SUMMARY\n"
      "  At the end (--duration or SIGINT/SIGTERM) hil-ecu prints frames sent and received,\n"
      "  rejected simulator frames, faults injected, the last SIM_Status (RxRejected,\n"
      "  DeadlineMisses, InputsTimedOut), the speed hold (mode speed) and, per silence, when\n"
      "  hil-sim reported the torque command in timeout. --summary-json writes the same.\n\n"
      "EXAMPLES\n"
      "  hil-ecu --interface vcan0 --mode speed --target-speed-mps 20 --duration 30\n"
      "  hil-ecu --mode launch --traction --launch-torque-nm 1500 --duration 5\n"
      "  hil-ecu --mode speed --fault 'silence ms=200 at=5000' --fault 'wrong-crc frames=3 "
      "at=2000'\n"
      "  echo 'stuck-counter frames=5' | hil-ecu --mode idle --faults-stdin --duration 2\n\n"
      "EXIT STATUS\n"
      "  0 run completed; 1 bad option, DBC, YAML or fault line; 2 CAN interface could not\n"
      "  be opened.");

  std::string interface = "vcan0";
  std::string dbc_path;
  std::string config_path = "config/hil.yaml";
  std::string mode_text = "idle";
  std::string drive_text = "rear";
  std::string summary_json;
  double duration_s = 0.0;
  bool traction = false;
  bool faults_stdin = false;
  int rt_priority = 0;
  double tolerance = 0.02;
  double settle_s = 2.0;
  std::vector<std::string> fault_lines;
  std::string scenario_path;
  hil::ecu::BehaviourConfig behaviour;

  app.add_option("-i,--interface", interface, "CAN interface (vcan0, can0)")->capture_default_str();
  app.add_option("--dbc", dbc_path, "DBC of the interface (default: the configuration's dbc:)");
  app.add_option("-c,--config", config_path,
                 "hil-sim configuration whose e2e: section sets counters and checksums")
      ->capture_default_str();
  app.add_option("-m,--mode", mode_text, "idle, speed or launch")
      ->check(CLI::IsMember({"idle", "speed", "launch"}))
      ->capture_default_str();
  app.add_option("-s,--scenario", scenario_path, "run this manoeuvre (see MODES)")
      ->check(CLI::ExistingFile);
  app.add_option("--drive", drive_text, "driven axle: front, rear or all")
      ->check(CLI::IsMember({"front", "rear", "all"}))
      ->capture_default_str();
  app.add_option("--target-speed-mps", behaviour.target_speed_mps, "speed mode: target [m/s]")
      ->check(CLI::Range(0.0, 110.0))
      ->capture_default_str();
  app.add_option("--kp", behaviour.speed.kp_Nm_per_mps, "speed PI: Nm per m/s")
      ->capture_default_str();
  app.add_option("--ki", behaviour.speed.ki_Nm_per_m, "speed PI: Nm per m")->capture_default_str();
  app.add_option("--drive-torque-max-nm", behaviour.speed.drive_torque_max_Nm,
                 "speed mode: total drive torque limit [Nm]")
      ->capture_default_str();
  app.add_option("--launch-torque-nm", behaviour.launch_torque_Nm,
                 "launch mode: torque per driven wheel [Nm]")
      ->check(CLI::Range(0.0, 2000.0))
      ->capture_default_str();
  app.add_flag("--traction", traction, "run the torque through the traction controller");
  app.add_option("--slip-target", behaviour.traction.slip_target, "traction: slip limit")
      ->check(CLI::Range(0.01, 0.9))
      ->capture_default_str();
  app.add_option("-d,--duration", duration_s, "seconds to run (0: until SIGINT/SIGTERM)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("-f,--fault", fault_lines, "inject a fault (see FAULTS)");
  app.add_flag("--faults-stdin", faults_stdin, "read fault lines from stdin while running");
  app.add_option("--speed-tolerance", tolerance, "speed mode: band judged, fraction of target")
      ->capture_default_str();
  app.add_option("--settle-s", settle_s,
                 "speed mode: seconds after reaching the band before "
                 "the hold is judged")
      ->capture_default_str();
  app.add_option("--rt-priority", rt_priority, "SCHED_FIFO priority (0: normal scheduling)")
      ->check(CLI::Range(0, 99))
      ->capture_default_str();
  app.add_option("--summary-json", summary_json, "also write the summary to this file");
  CLI11_PARSE(app, argc, argv);

  behaviour.mode = mode_text == "speed"    ? hil::ecu::BehaviourMode::kSpeed
                   : mode_text == "launch" ? hil::ecu::BehaviourMode::kLaunch
                                           : hil::ecu::BehaviourMode::kIdle;
  behaviour.layout = hil::ecu::parse_drive_layout(drive_text);
  behaviour.traction_control = traction;

  hil::dbc::Database database;
  hil::ecu::E2eSettings e2e;
  std::vector<hil::ecu::Fault> schedule;
  std::optional<hil::ecu::EcuLink> link;
  std::optional<hil::ecu::Behaviour> ecu;
  try {
    if (dbc_path.empty()) dbc_path = hil::ecu::dbc_of_config(config_path).string();
    database = hil::dbc::parse_file(dbc_path);
    e2e = hil::ecu::load_e2e_settings(config_path);
    link.emplace(database, e2e);
    if (!scenario_path.empty()) {
      behaviour.mode = hil::ecu::BehaviourMode::kScenario;
      behaviour.scenario = hil::model::load_scenario(scenario_path);
      mode_text = "scenario " + behaviour.scenario->name;
    }
    ecu.emplace(behaviour);
    for (const auto& line : fault_lines) {
      schedule.push_back(hil::ecu::parse_fault(line));
      link->check_fault(schedule.back());
    }
  } catch (const std::exception& error) {
    std::cerr << "hil-ecu: " << error.what() << "\n";
    return kExitConfig;
  }
  std::stable_sort(schedule.begin(), schedule.end(),
                   [](const auto& a, const auto& b) { return a.at_ms < b.at_ms; });

  std::unique_ptr<hil::can::SocketCanBus> bus;
  try {
    hil::can::SocketCanOptions options;
    options.interface = interface;
    for (const char* name :
         {"SIM_WheelSpeeds", "SIM_Imu1", "SIM_Imu2", "SIM_VehicleState", "SIM_Status"}) {
      const auto* message = database.find(name);
      options.receive_ids.push_back({message->id, message->extended});
    }
    bus = std::make_unique<hil::can::SocketCanBus>(options);
  } catch (const std::exception& error) {
    std::cerr << "hil-ecu: " << error.what() << "\n";
    return kExitBus;
  }

  if (rt_priority > 0) {
    sched_param param{};
    param.sched_priority = rt_priority;
    if (pthread_setschedparam(pthread_self(), SCHED_FIFO, &param) != 0) {
      std::cerr << "hil-ecu: warning: no SCHED_FIFO priority " << rt_priority
                << " (needs CAP_SYS_NICE or RLIMIT_RTPRIO); running with normal scheduling\n";
    }
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);

  StdinFaults stdin_faults;
  if (faults_stdin) stdin_faults.start();
  std::vector<std::string> typed;
  hil::ecu::SilenceTracker silences;
  std::size_t next_fault = 0;
  hil::ecu::SpeedHoldMonitor hold(behaviour.target_speed_mps, tolerance, settle_s);

  constexpr std::int64_t kPeriodNs = 1'000'000;
  const std::int64_t start_ns = hil::ecu::monotonic_now_ns() + kPeriodNs;
  hil::ecu::PeriodicTicker ticker(kPeriodNs, start_ns);
  const auto end_ms = static_cast<std::int64_t>(duration_s * 1000.0);
  std::int64_t last_ms = 0;

  const auto start_fault = [&](const hil::ecu::Fault& fault, std::int64_t now_ms,
                               std::int64_t now_ns) {
    link->faults().start(fault, now_ms);
    const bool silences_torque = fault.kind == hil::ecu::FaultKind::kSilence &&
                                 (fault.message == "all" || fault.message == "ECU_TorqueCmd");
    if (silences_torque) {
      silences.start(now_ns, link->last_sent_ns(hil::ecu::EcuLink::kTorque),
                     link->last_torque_counter());
    }
  };

  while (!g_stop.load()) {
    const std::int64_t elapsed_ms = ticker.wait();
    const std::int64_t now_ns = hil::ecu::monotonic_now_ns();
    if (end_ms > 0 && elapsed_ms >= end_ms) break;
    const double dt_s = static_cast<double>(elapsed_ms - last_ms) * 1e-3;
    last_ms = elapsed_ms;

    bus->poll();
    link->receive(*bus, now_ns);
    while (next_fault < schedule.size() && schedule[next_fault].at_ms <= elapsed_ms) {
      start_fault(schedule[next_fault++], elapsed_ms, now_ns);
    }
    if (stdin_faults.take(typed)) {
      for (const auto& line : typed) {
        try {
          auto fault = hil::ecu::parse_fault(line);
          link->check_fault(fault);
          start_fault(fault, elapsed_ms, now_ns);
        } catch (const std::exception& error) {
          std::cerr << "hil-ecu: ignored fault line: " << error.what() << "\n";
        }
      }
      typed.clear();
    }
    silences.update(*link);
    link->set_command(ecu->update(link->feedback(), now_ns, dt_s > 0.0 ? dt_s : 1e-3));
    link->transmit_due(*bus, elapsed_ms, now_ns);
    if (behaviour.mode == hil::ecu::BehaviourMode::kSpeed &&
        link->feedback().wheel_speeds_ns >= 0) {
      hold.sample(static_cast<double>(elapsed_ms) * 1e-3, ecu->measured_speed_mps());
    }
  }
  g_stop.store(true);

  // Summary: human-readable on stdout, the same as JSON where asked.
  const auto& c = link->counters();
  const auto& fb = link->feedback();
  const auto& affected = link->faults().affected();
  std::string json = "{\n";
  const auto field = [&](const std::string& key, const std::string& value, bool last = false) {
    json += "  \"" + key + "\": " + value + (last ? "\n" : ",\n");
  };
  std::printf("hil-ecu summary (%.3f s, mode %s, interface %s)\n",
              static_cast<double>(last_ms) * 1e-3, mode_text.c_str(), interface.c_str());
  std::printf(
      "  frames: sent %llu, not sent %llu, received %llu, rejected %llu, held while "
      "synchronising %llu, ignored %llu\n",
      static_cast<unsigned long long>(c.tx_frames), static_cast<unsigned long long>(c.tx_not_sent),
      static_cast<unsigned long long>(c.rx_frames), static_cast<unsigned long long>(c.rx_rejected),
      static_cast<unsigned long long>(c.rx_sync_held),
      static_cast<unsigned long long>(c.rx_ignored));
  std::printf("  loop: missed ticks %llu, max lateness %.3f ms, stale feedback ticks %llu\n",
              static_cast<unsigned long long>(ticker.missed_ticks()),
              static_cast<double>(ticker.max_lateness_ns()) * 1e-6,
              static_cast<unsigned long long>(ecu->stale_feedback_ticks()));
  std::printf(
      "  last SIM_Status: %s state %u, RxRejected %u, DeadlineMisses %u, InputsTimedOut 0x%x\n",
      fb.status_ns >= 0 ? "seen," : "never seen;", fb.sim_state, fb.rx_rejected, fb.deadline_misses,
      fb.inputs_timed_out);
  field("duration_s", std::to_string(static_cast<double>(last_ms) * 1e-3));
  field("mode", "\"" + json_escape(mode_text) + "\"");
  field("tx_frames", std::to_string(c.tx_frames));
  field("tx_not_sent", std::to_string(c.tx_not_sent));
  field("rx_frames", std::to_string(c.rx_frames));
  field("rx_rejected", std::to_string(c.rx_rejected));
  field("rx_sync_held", std::to_string(c.rx_sync_held));
  field("status_frames", std::to_string(c.status_frames));
  field("missed_ticks", std::to_string(ticker.missed_ticks()));
  field("stale_feedback_ticks", std::to_string(ecu->stale_feedback_ticks()));
  field("sim_status_seen", fb.status_ns >= 0 ? "true" : "false");
  field("sim_state", std::to_string(fb.sim_state));
  field("sim_rx_rejected", std::to_string(fb.rx_rejected));
  field("sim_deadline_misses", std::to_string(fb.deadline_misses));
  field("sim_inputs_timed_out", std::to_string(fb.inputs_timed_out));
  field("measured_speed_mps", std::to_string(ecu->measured_speed_mps()));
  field("traction_active_ticks", std::to_string(ecu->traction_active_ticks()));
  if (behaviour.mode == hil::ecu::BehaviourMode::kScenario) {
    const auto phase = ecu->scenario_phase();
    const char* phase_text = phase == hil::ecu::ScenarioPhase::kApproach    ? "approach"
                             : phase == hil::ecu::ScenarioPhase::kManoeuvre ? "manoeuvre"
                                                                            : "done";
    const double started_s = ecu->manoeuvre_start_ns() < 0
                                 ? -1.0
                                 : static_cast<double>(ecu->manoeuvre_start_ns() - start_ns) * 1e-9;
    std::printf("  scenario %s: manoeuvre started at %.2f s, phase at the end: %s\n",
                behaviour.scenario->name.c_str(), started_s, phase_text);
    field("scenario_phase", std::string("\"") + phase_text + "\"");
    field("manoeuvre_start_s", std::to_string(started_s));
  }
  std::string faults_json = "{";
  std::printf("  faults injected (frames affected):");
  for (std::size_t k = 0; k < hil::ecu::kFaultKinds; ++k) {
    const char* name = hil::ecu::to_string(static_cast<hil::ecu::FaultKind>(k));
    std::printf(" %s %llu", name, static_cast<unsigned long long>(affected[k]));
    faults_json += std::string(k ? ", " : "") + "\"" + name + "\": " + std::to_string(affected[k]);
  }
  faults_json += "}";
  std::printf(", not applicable %llu\n",
              static_cast<unsigned long long>(link->faults().not_applicable()));
  field("faults", faults_json);
  field("faults_not_applicable", std::to_string(link->faults().not_applicable()));
  std::string silence_json = "[";
  for (std::size_t i = 0; i < silences.records().size(); ++i) {
    const hil::ecu::SilenceRecord& s = silences.records()[i];
    std::printf(
        "  silence %zu: torque timeout reported %d simulator ticks after it accepted the "
        "last TorqueCmd (%.1f ms after sending it, on this side)%s\n",
        i, s.reaction_ticks(), s.detect_ms(), s.timed_out_seen_ns < 0 ? " (never reported)" : "");
    silence_json += std::string(i ? ", " : "") +
                    "{\"timeout_reported_ms\": " + std::to_string(s.detect_ms()) +
                    ", \"reaction_ticks\": " + std::to_string(s.reaction_ticks()) +
                    ", \"recovered\": " + (s.recovered() ? "true" : "false") + "}";
  }
  silence_json += "]";
  field("silences", silence_json);
  if (behaviour.mode == hil::ecu::BehaviourMode::kSpeed) {
    std::printf(
        "  speed hold: target %.3f m/s, reached at %.2f s, judged %.2f s, mean %.3f m/s, "
        "max error %.3f m/s (%.2f %%)\n",
        hold.target_mps(), hold.reached_s(), hold.hold_seconds(), hold.hold_mean_speed_mps(),
        hold.hold_max_error_mps(),
        hold.target_mps() > 0 ? 100.0 * hold.hold_max_error_mps() / hold.target_mps() : 0.0);
    field("speed_target_mps", std::to_string(hold.target_mps()));
    field("speed_reached_s", std::to_string(hold.reached_s()));
    field("speed_hold_s", std::to_string(hold.hold_seconds()));
    field("speed_hold_mean_mps", std::to_string(hold.hold_mean_speed_mps()));
  }
  field("speed_hold_max_error_mps", std::to_string(hold.hold_max_error_mps()), true);
  json += "}\n";
  if (!summary_json.empty()) {
    std::ofstream out(summary_json);
    out << json;
    if (!out) {
      std::cerr << "hil-ecu: cannot write " << summary_json << "\n";
      return kExitConfig;
    }
  }
  return kExitOk;
}
