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

TEST(HilSimOnVcan, CommandedTorqueAcceleratesTheVehicleInTheWheelSpeedFrames) {
  ASSERT_EQ(std::system("ip link show vcan0 >/dev/null 2>&1 || "
                        "(ip link add dev vcan0 type vcan && ip link set vcan0 up)"),
            0)
      << "no vcan0 and cannot create it: run under tests/vm/run-in-vm";
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "hil_rt_vcan";
  std::filesystem::create_directories(dir);
  // The default configuration with absolute paths; a longer torque timeout rides
  // out the scheduling hiccups of an emulated guest.
  std::string yaml = read_file(source_dir() / "config" / "hil.yaml");
  const std::string config_dir = (source_dir() / "config").string();
  yaml.replace(yaml.find("dbc: hil.dbc"), 12, "dbc: " + config_dir + "/hil.dbc");
  yaml.replace(yaml.find("vehicle: vehicles/"), 18, "vehicle: " + config_dir + "/vehicles/");
  yaml.replace(yaml.find("# timeout_ms: 35"), 16, "timeout_ms: 200");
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
    torque.set(wheel, 250.0);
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
  ASSERT_EQ(std::system(("canplayer -I " + commands.string() + " vcan0=vcan0").c_str()), 0);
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
  // 1000 Nm at the wheels for the 3 s of commands: about 2 m/s^2 for a 1.5 t car,
  // so well beyond 5 km/h (20 km/h on time; the margin is for an emulated guest).
  const double top_kmh = *std::max_element(speeds_kmh.begin(), speeds_kmh.end());
  EXPECT_GT(top_kmh, 5.0) << sim_text;
  EXPECT_NE(sim_text.find("rejected: 0 "), std::string::npos) << sim_text;
  std::cout << "wheel speed RL every 50th frame (km/h):";
  for (std::size_t i = 0; i < speeds_kmh.size(); i += 50) std::cout << " " << speeds_kmh[i];
  std::cout << "\n"
            << sim_text << "wheel speed RL: first " << speeds_kmh.front() << " km/h, last "
            << speeds_kmh.back() << " km/h over " << speeds_kmh.size() << " frames\n";
}

}  // namespace
}  // namespace hil::rt::test
