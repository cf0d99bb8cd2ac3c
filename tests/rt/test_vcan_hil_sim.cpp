// hil-sim on a real vcan0 with can-utils as the ECU: torque commands replayed
// with canplayer accelerate the vehicle, and the wheel-speed frames candump records show it.
// Label vcan: runs natively where the kernel has vcan, else in tests/vm/run-in-vm.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>

#include "engine_rig.hpp"
#include "hil/model/vehicle_factory.hpp"

namespace hil::rt::test {
namespace {

std::string hex(const can::Frame& frame) {
  std::string out;
  char byte[3];
  for (std::size_t i = 0; i < frame.len; ++i) {
    std::snprintf(byte, sizeof(byte), "%02X", frame.data[i]);
    out += byte;
  }
  return out;
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Kills a child left running when an assertion leaves the test early.
struct ChildGuard {
  pid_t pid = -1;
  ~ChildGuard() {
    if (pid > 0) {
      kill(pid, SIGKILL);
      waitpid(pid, nullptr, 0);
    }
  }
};

constexpr double kTorquePerWheelNm = 250.0;

// Wheel speed RL after drive_s of the test's torque per wheel from the configured start,
// with the model hil-sim runs, stepped offline at the loop period.
double rear_left_speed_kmh(const SimConfig& config, double drive_s) {
  std::unique_ptr<model::VehicleModel> model = model::load_vehicle_model(config.vehicle_file);
  model->reset(model::InitialCondition{config.initial_speed_mps, 0.0});
  model->set_road_friction(config.road_friction);
  model::VehicleInputs inputs;
  inputs.drive_torque_Nm.fill(kTorquePerWheelNm);
  const double dt_s = static_cast<double>(config.loop.period_ns) * 1e-9;
  const auto steps = static_cast<long>(std::llround(drive_s / dt_s));
  for (long i = 0; i < steps; ++i) model->step(inputs, dt_s);
  return model->outputs().wheel[model::kRearLeft].speed_mps * 3.6;
}

TEST(HilSimOnVcan, CommandedTorqueAcceleratesTheVehicleInTheWheelSpeedFrames) {
  ASSERT_EQ(std::system("ip link show vcan0 >/dev/null 2>&1 || "
                        "(ip link add dev vcan0 type vcan && ip link set vcan0 up)"),
            0)
      << "no vcan0 and cannot create it: run under tests/vm/run-in-vm";
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "hil_rt_vcan";
  std::filesystem::create_directories(dir);
  // The default configuration with absolute paths, and the torque timeout made explicit:
  // the default 3.5 cycle times plus an allowance for an emulated guest, where canplayer
  // can be descheduled for tens of milliseconds between two frames.
  std::string yaml = read_file(source_dir() / "config" / "hil.yaml");
  const std::string config_dir = (source_dir() / "config").string();
  yaml.replace(yaml.find("dbc: hil.dbc"), 12, "dbc: " + config_dir + "/hil.dbc");
  yaml.replace(yaml.find("vehicle: vehicles/"), 18, "vehicle: " + config_dir + "/vehicles/");
  const dbc::Database dbc_file = dbc::parse_file(source_dir() / "config" / "hil.dbc");
  const double cycle_ms = *dbc_file.find("ECU_TorqueCmd")->cycle_time_ms;
  constexpr double kGuestAllowanceMs = 100.0;
  const double timeout_ms = 3.5 * cycle_ms + kGuestAllowanceMs;
  const std::size_t timeout_key = yaml.find("# timeout_ms:");
  yaml.replace(timeout_key, yaml.find('\n', timeout_key) - timeout_key,
               "timeout_ms: " + std::to_string(timeout_ms));
  const std::filesystem::path config_file = dir / "hil.yaml";
  std::ofstream(config_file) << yaml;
  const SimConfig config = load_sim_config(config_file);

  const std::filesystem::path dump = dir / "candump.log";
  const std::filesystem::path pid_file = dir / "candump.pid";
  ASSERT_EQ(std::system(("candump -L vcan0,200:7FF > " + dump.string() + " 2>&1 & echo $! > " +
                         pid_file.string())
                            .c_str()),
            0);
  const std::filesystem::path sim_out = dir / "hil-sim.out";
  // Runs until SIGINT, which must stop it cleanly with its statistics.
  const pid_t sim = fork();
  ASSERT_GE(sim, 0);
  if (sim == 0) {
    std::freopen(sim_out.c_str(), "w", stdout);
    std::freopen(sim_out.c_str(), "a", stderr);
    execl(HIL_SIM_BINARY, HIL_SIM_BINARY, "--config", config_file.c_str(), "--interface", "vcan0",
          "--no-lcm", static_cast<char*>(nullptr));
    _exit(127);
  }
  ChildGuard guard{sim};
  // Up once its wheel-speed frames appear (start-up is slow in an emulated guest).
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (read_file(dump).find("200#") == std::string::npos) {
    ASSERT_LT(std::chrono::steady_clock::now(), give_up) << read_file(sim_out);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }

  const dbc::Database database = dbc::parse_file(config.dbc_file);
  EcuMessage torque(*database.find("ECU_TorqueCmd"), config.inputs[0].e2e);
  for (const char* wheel : {"TorqueCmd_FL", "TorqueCmd_FR", "TorqueCmd_RL", "TorqueCmd_RR"}) {
    torque.set(wheel, kTorquePerWheelNm);
  }
  // 3 s of commands every 10 ms, replayed by canplayer in real time (one process:
  // a cansend per frame is far too slow inside an emulated guest).
  const std::filesystem::path commands = dir / "torque.log";
  {
    std::ofstream log(commands);
    for (int i = 0; i < 300; ++i) {
      char stamp[64];
      std::snprintf(stamp, sizeof(stamp), "(%d.%06d)", 1000 + i / 100, (i % 100) * 10000);
      log << stamp << " vcan0 100#" << hex(torque.frame()) << "\n";
    }
  }
  const auto play_start = std::chrono::steady_clock::now();
  ASSERT_EQ(std::system(("canplayer -I " + commands.string() + " vcan0=vcan0").c_str()), 0);
  const double play_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - play_start).count();
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  kill(sim, SIGINT);
  int sim_status = -1;
  waitpid(sim, &sim_status, 0);
  guard.pid = -1;
  const std::string sim_text = read_file(sim_out);
  ASSERT_TRUE(WIFEXITED(sim_status) && WEXITSTATUS(sim_status) == 0) << sim_text;
  EXPECT_NE(sim_text.find("ticks executed"), std::string::npos) << sim_text;
  const pid_t candump = static_cast<pid_t>(std::stol(read_file(pid_file)));
  kill(candump, SIGINT);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));

  // "(1702370000.123456) vcan0 200#0011223344556677"
  EngineRig decoder;
  std::vector<double> speeds_kmh;
  std::istringstream lines(read_file(dump));
  for (std::string line; std::getline(lines, line);) {
    const std::size_t hash = line.find("200#");
    if (hash == std::string::npos) continue;
    can::Frame frame;
    frame.id = 0x200;
    const std::string data = line.substr(hash + 4);
    frame.len = static_cast<std::uint8_t>(data.size() / 2);
    for (std::size_t i = 0; i < frame.len; ++i) {
      frame.data[i] = static_cast<std::uint8_t>(std::stoul(data.substr(2 * i, 2), nullptr, 16));
    }
    speeds_kmh.push_back(decoder.decode("SIM_WheelSpeeds", "WheelSpeed_RL", frame));
  }
  // 10 ms cycle over several seconds; an emulated guest skips many deadlines (each
  // message at most once per executed tick), so only a loose lower bound.
  ASSERT_GT(speeds_kmh.size(), 50U) << sim_text;
  EXPECT_LT(speeds_kmh.front(), 0.5);
  // Simulated time is locked to the monotonic clock, so the torque acts from the first
  // frame until the timeout after the last: at least the 2.99 s the frames span (if it
  // never timed out in between), at most canplayer's measured run plus the timeout and
  // a period for the ramp. The same model, driven offline, gives the speeds these
  // reach; 2 % for the model's longer steps after missed deadlines and the signal's
  // resolution (0.05 km/h).
  const double top_kmh = *std::max_element(speeds_kmh.begin(), speeds_kmh.end());
  const double low_kmh = 0.98 * rear_left_speed_kmh(config, 2.99);
  const double high_kmh = 1.02 * rear_left_speed_kmh(config, play_s + timeout_ms * 1e-3 + 0.001);
  std::cout << "top wheel speed RL " << top_kmh << " km/h, expected " << low_kmh << " to "
            << high_kmh << " km/h (canplayer ran " << play_s << " s)\n";
  EXPECT_GE(top_kmh, low_kmh) << sim_text;
  EXPECT_LE(top_kmh, high_kmh) << sim_text;
  EXPECT_NE(sim_text.find("rejected: 0 "), std::string::npos) << sim_text;
  // Into timeout once, after the last frame: never in between.
  EXPECT_NE(sim_text.find("timeouts: 1;"), std::string::npos) << sim_text;
  std::cout << "wheel speed RL every 50th frame (km/h):";
  for (std::size_t i = 0; i < speeds_kmh.size(); i += 50) std::cout << " " << speeds_kmh[i];
  std::cout << "\n"
            << sim_text << "wheel speed RL: first " << speeds_kmh.front() << " km/h, last "
            << speeds_kmh.back() << " km/h over " << speeds_kmh.size() << " frames\n";
}

}  // namespace
}  // namespace hil::rt::test
