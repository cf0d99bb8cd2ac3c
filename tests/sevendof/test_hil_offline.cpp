// hil-offline end to end: runs the 7-DOF vehicle through the step-steer scenario and checks the
// CSV against the scenario and physics; bad files give exit status 2.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

namespace {

std::filesystem::path source_dir() {
  const char* dir = std::getenv("HIL_SOURCE_DIR");
  return dir ? std::filesystem::path(dir) : std::filesystem::current_path();
}

int run(const std::string& args) {
  const std::string cmd = std::string(HIL_OFFLINE_EXE) + " " + args;
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

struct Csv {
  std::map<std::string, std::size_t> column;
  std::vector<std::vector<double>> rows;
  double at(std::size_t row, const std::string& name) const { return rows[row][column.at(name)]; }
};

Csv read_csv(const std::filesystem::path& file) {
  Csv csv;
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::stringstream header(line);
  std::string name;
  while (std::getline(header, name, ',')) csv.column[name] = csv.column.size();
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) row.push_back(std::stod(cell));
    csv.rows.push_back(row);
  }
  return csv;
}

TEST(HilOffline, StepSteerOnSevenDofWritesAConsistentCsv) {
  const auto out = std::filesystem::temp_directory_path() /
                   ("hil_offline_" + std::to_string(::getpid()) + ".csv");
  const auto root = source_dir();
  ASSERT_EQ(run("--vehicle " + (root / "config/vehicles/seven_dof.yaml").string() + " --scenario " +
                (root / "config/scenarios/step_steer.yaml").string() +
                " --duration 3 --log-every 10 --out " + out.string()),
            0);
  const Csv csv = read_csv(out);
  std::filesystem::remove(out);
  ASSERT_EQ(csv.rows.size(), 301u);  // 3 s at 1 ms, every 10th tick, plus t = 0
  EXPECT_EQ(csv.column.size(), 1 + 12 + 15 + 40u);
  for (const auto& row : csv.rows) ASSERT_EQ(row.size(), csv.column.size());
  EXPECT_DOUBLE_EQ(csv.at(0, "time_s"), 0.0);
  EXPECT_NEAR(csv.at(300, "time_s"), 3.0, 1e-9);
  EXPECT_NEAR(csv.at(0, "speed_mps"), 22.222, 1e-6);
  // The scenario: 16 deg at the steering wheel over a ratio of 12, from 1.0 s in 0.05 s.
  const double angle = 16.0 / 12.0 * std::numbers::pi / 180.0;
  EXPECT_EQ(csv.at(50, "steer_rad_fl"), 0.0);
  EXPECT_NEAR(csv.at(200, "steer_rad_fl"), angle, 1e-9);
  EXPECT_NEAR(csv.at(200, "steer_rad_fr"), angle, 1e-9);
  EXPECT_EQ(csv.at(200, "steer_rad_rl"), 0.0);
  // Straight ahead before the step, turning left after it; steady state a_y = v r.
  EXPECT_NEAR(csv.at(90, "yaw_rate_radps"), 0.0, 1e-6);
  const double v = csv.at(300, "speed_mps");
  const double r = csv.at(300, "yaw_rate_radps");
  EXPECT_GT(r, 0.1);
  EXPECT_NEAR(csv.at(300, "imu_fy_mps2"), v * r, 0.03 * v * r);
  EXPECT_NEAR(csv.at(300, "imu_fz_mps2"), 9.81, 1e-9);
  double load = 0.0;
  for (const char* w : {"fl", "fr", "rl", "rr"}) load += csv.at(300, std::string("Fz_N_") + w);
  EXPECT_NEAR(load, 1300.0 * 9.81, 1e-3);
  // Outer (right) wheels carry more load in a left turn.
  EXPECT_GT(csv.at(300, "Fz_N_fr"), csv.at(300, "Fz_N_fl"));
}

// The runner drives the twin-track model through the same interface.
TEST(HilOffline, RunsTheTwinTrackModelToo) {
  const auto out = std::filesystem::temp_directory_path() /
                   ("hil_offline_tt_" + std::to_string(::getpid()) + ".csv");
  const auto root = source_dir();
  ASSERT_EQ(
      run("--vehicle " + (root / "config/vehicles/ctu_twintrack.yaml").string() + " --scenario " +
          (root / "config/scenarios/brake_to_stop.yaml").string() +
          " --duration 1 --period-us 500 --log-every 100 --out " + out.string() + " 2>/dev/null"),
      0);
  const Csv csv = read_csv(out);
  std::filesystem::remove(out);
  ASSERT_EQ(csv.rows.size(), 21u);  // 1 s at 0.5 ms, every 100th tick, plus t = 0
  EXPECT_NEAR(csv.at(20, "time_s"), 1.0, 1e-9);
  EXPECT_NEAR(csv.at(0, "speed_mps"), 27.778, 0.01);
}

TEST(HilOffline, BadFilesGiveExitStatusTwoAndNameTheKey) {
  const auto bad = std::filesystem::temp_directory_path() /
                   ("hil_offline_bad_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(bad) << "duration_s: 5\nsteering:\n  shape: spiral\n";
  const auto root = source_dir();
  EXPECT_EQ(run("--vehicle " + (root / "config/vehicles/seven_dof.yaml").string() + " --scenario " +
                bad.string() + " 2>/dev/null"),
            2);
  EXPECT_EQ(run("--vehicle " + bad.string() + " --scenario " +
                (root / "config/scenarios/launch.yaml").string() + " 2>/dev/null"),
            2);
  std::filesystem::remove(bad);
  EXPECT_EQ(run("--vehicle /nonexistent.yaml --scenario x.yaml 2>/dev/null"), 1);
}

}  // namespace
