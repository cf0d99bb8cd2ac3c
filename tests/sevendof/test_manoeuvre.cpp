// Manoeuvre shapes and controllers; the shipped scenario files load.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "hil/model/config_error.hpp"
#include "hil/model/manoeuvre.hpp"
#include "seven_dof_test_vehicle.hpp"

namespace hil::model {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::filesystem::path source_dir() {
  const char* dir = std::getenv("HIL_SOURCE_DIR");
  return dir ? std::filesystem::path(dir) : std::filesystem::current_path();
}

TEST(Manoeuvre, SineWithDwellHasTheFmvss126Shape) {
  SteeringSpec s;
  s.shape = SteerShape::kSineWithDwell;
  s.start_s = 1.0;
  s.angle_rad = 0.1;
  s.frequency_hz = 0.7;
  s.dwell_s = 0.5;
  // 0.7 Hz: period 1.428571 s; first peak at T/4 = 0.357143 s, second (negative) peak at
  // 3T/4 = 1.071429 s held 0.5 s, zero again at T + 0.5 = 1.928571 s.
  EXPECT_EQ(Manoeuvre::sine_with_dwell_rad(s, 0.99), 0.0);
  EXPECT_NEAR(Manoeuvre::sine_with_dwell_rad(s, 1.0 + 0.357143), 0.1, 1e-9);
  EXPECT_NEAR(Manoeuvre::sine_with_dwell_rad(s, 1.0 + 0.714286), 0.0, 1e-6);
  EXPECT_NEAR(Manoeuvre::sine_with_dwell_rad(s, 1.0 + 1.071429), -0.1, 1e-9);
  EXPECT_DOUBLE_EQ(Manoeuvre::sine_with_dwell_rad(s, 1.0 + 1.3), -0.1);
  EXPECT_DOUBLE_EQ(Manoeuvre::sine_with_dwell_rad(s, 1.0 + 1.571), -0.1);
  // After the dwell the sine resumes where it stopped: A sin(2 pi f (tau - dwell)).
  EXPECT_NEAR(Manoeuvre::sine_with_dwell_rad(s, 1.0 + 1.75),
              0.1 * std::sin(2 * std::numbers::pi * 0.7 * 1.25), 1e-12);
  EXPECT_NEAR(Manoeuvre::sine_with_dwell_rad(s, 1.0 + 1.928571), 0.0, 1e-5);
  EXPECT_EQ(Manoeuvre::sine_with_dwell_rad(s, 1.0 + 1.93), 0.0);
  // Scan: the extremes are +A and -A, the time spent at -A is the dwell.
  double max = -1, min = 1, at_min_s = 0;
  for (int k = 0; k < 40000; ++k) {
    const double v = Manoeuvre::sine_with_dwell_rad(s, k * 1e-4);
    max = std::max(max, v);
    min = std::min(min, v);
    if (v <= -0.1 + 1e-12) at_min_s += 1e-4;
  }
  EXPECT_NEAR(max, 0.1, 1e-7);
  EXPECT_NEAR(min, -0.1, 1e-12);
  EXPECT_NEAR(at_min_s, 0.5, 2e-4);
}

TEST(Manoeuvre, StepSteerRampsThenHolds) {
  SteeringSpec s;
  s.shape = SteerShape::kStep;
  s.start_s = 1.0;
  s.angle_rad = 0.04;
  s.ramp_time_s = 0.2;
  EXPECT_EQ(Manoeuvre::step_rad(s, 0.5), 0.0);
  EXPECT_EQ(Manoeuvre::step_rad(s, 1.0), 0.0);
  EXPECT_NEAR(Manoeuvre::step_rad(s, 1.1), 0.02, 1e-15);
  EXPECT_DOUBLE_EQ(Manoeuvre::step_rad(s, 1.2), 0.04);
  EXPECT_DOUBLE_EQ(Manoeuvre::step_rad(s, 9.0), 0.04);
  ScenarioSpec spec;
  spec.steering = s;
  spec.steering.wheels = kRearWheels;
  Manoeuvre m(spec);
  const VehicleInputs in = m.inputs(2.0, {});
  EXPECT_EQ(in.steer_angle_rad[kFrontLeft], 0.0);
  EXPECT_DOUBLE_EQ(in.steer_angle_rad[kRearLeft], 0.04);
  EXPECT_DOUBLE_EQ(in.steer_angle_rad[kRearRight], 0.04);
}

TEST(Manoeuvre, TimeTableInterpolatesAndHoldsEnds) {
  const TimeTable t({{1.0, 10.0}, {2.0, 30.0}, {4.0, -10.0}});
  EXPECT_EQ(t.at(0.0), 10.0);
  EXPECT_EQ(t.at(1.0), 10.0);
  EXPECT_DOUBLE_EQ(t.at(1.5), 20.0);
  EXPECT_DOUBLE_EQ(t.at(3.0), 10.0);
  EXPECT_EQ(t.at(4.0), -10.0);
  EXPECT_EQ(t.at(100.0), -10.0);
  EXPECT_EQ(TimeTable().at(3.0), 0.0);
  EXPECT_THROW(TimeTable({{1.0, 0.0}, {1.0, 1.0}}), std::invalid_argument);
}

TEST(Manoeuvre, LaunchAndBrakeToStopApplyTheirTorques) {
  ScenarioSpec spec;
  spec.longitudinal.mode = LongitudinalMode::kLaunch;
  spec.longitudinal.start_s = 0.5;
  spec.longitudinal.ramp_time_s = 0.1;
  spec.longitudinal.torque_Nm = {0.0, 0.0, 2000.0, 2000.0};
  Manoeuvre launch(spec);
  EXPECT_EQ(launch.inputs(0.4, {}).drive_torque_Nm[kRearLeft], 0.0);
  EXPECT_NEAR(launch.inputs(0.55, {}).drive_torque_Nm[kRearLeft], 1000.0, 1e-9);
  EXPECT_EQ(launch.inputs(1.0, {}).drive_torque_Nm[kRearRight], 2000.0);
  EXPECT_EQ(launch.inputs(1.0, {}).drive_torque_Nm[kFrontLeft], 0.0);
  spec.longitudinal.mode = LongitudinalMode::kBrakeToStop;
  Manoeuvre brake(spec);
  EXPECT_EQ(brake.inputs(5.0, {}).brake_torque_Nm[kRearLeft], 2000.0);
  EXPECT_EQ(brake.inputs(5.0, {}).drive_torque_Nm[kRearLeft], 0.0);
}

// PI speed hold on a plant written here: (m + 4J/R^2) dv/dt = u / R (no resistances).
TEST(Manoeuvre, SpeedHoldReachesTheTargetWithoutWindup) {
  ScenarioSpec spec;
  spec.longitudinal.mode = LongitudinalMode::kSpeedHold;
  spec.longitudinal.target_speed_mps = 20.0;
  spec.longitudinal.kp_Nm_per_mps = 800.0;
  spec.longitudinal.ki_Nm_per_m = 200.0;
  spec.longitudinal.max_drive_torque_Nm = 1500.0;
  spec.longitudinal.max_brake_torque_Nm = 4000.0;
  Manoeuvre m(spec);
  double v = 10.0;
  double peak = 0.0;
  for (int k = 0; k < 30000; ++k) {
    const VehicleInputs in = m.inputs(k * 1e-3, {v, 0.0});
    double u = 0.0;
    for (std::size_t i = 0; i < kWheelCount; ++i)
      u += in.drive_torque_Nm[i] - in.brake_torque_Nm[i];
    ASSERT_LE(u, 1500.0 + 1e-9);
    v += 1e-3 * u / 0.33 / 1336.7;
    peak = std::max(peak, v);
  }
  EXPECT_NEAR(v, 20.0, 0.01);
  EXPECT_LT(peak, 20.0 * 1.05);  // anti-windup: saturated start does not overshoot much
}

// Steady-state circle on the 7-DOF model: the yaw-rate controller brings r to v / R.
TEST(Manoeuvre, SteadyCircleHoldsRadiusAndSpeed) {
  const ScenarioSpec spec = load_scenario(source_dir() / "config/scenarios/steady_circle.yaml");
  Manoeuvre m(spec);
  SevenDofParams p = test::plain_vehicle();
  p.rolling_resistance = 0.0113;
  SevenDofModel model(p);
  model.reset(InitialCondition{spec.initial_speed_mps, 0.0});
  for (int k = 0; k < 20000; ++k) {
    const VehicleOutputs& o = model.outputs();
    const VehicleInputs in =
        m.inputs(o.time_s, {o.speed_over_ground_mps, o.angular_rate_body_radps.z()});
    ASSERT_EQ(model.step(in, 1e-3), StepStatus::kOk);
  }
  const VehicleOutputs& o = model.outputs();
  const double v = o.speed_over_ground_mps;
  EXPECT_NEAR(v, spec.longitudinal.target_speed_mps, 0.01 * v);
  EXPECT_NEAR(o.angular_rate_body_radps.z(), v / spec.steering.radius_m,
              0.01 * v / spec.steering.radius_m);
}

TEST(Manoeuvre, ShippedScenariosLoad) {
  for (const char* name :
       {"step_steer", "sine_with_dwell", "launch", "brake_to_stop", "steady_circle"}) {
    const auto file = source_dir() / "config/scenarios" / (std::string(name) + ".yaml");
    EXPECT_NO_THROW(load_scenario(file)) << file;
  }
  const ScenarioSpec swd = load_scenario(source_dir() / "config/scenarios/sine_with_dwell.yaml");
  EXPECT_NEAR(swd.initial_speed_mps, 80.0 / 3.6, 1e-3);
  EXPECT_EQ(swd.steering.shape, SteerShape::kSineWithDwell);
  EXPECT_DOUBLE_EQ(swd.steering.frequency_hz, 0.7);
  EXPECT_DOUBLE_EQ(swd.steering.dwell_s, 0.5);
}

class ScenarioErrors : public ::testing::Test {
 protected:
  std::filesystem::path write(const std::string& text) {
    const auto file = std::filesystem::temp_directory_path() /
                      ("hil_scenario_" + std::to_string(::getpid()) + ".yaml");
    std::ofstream(file) << text;
    files_.push_back(file);
    return file;
  }
  void TearDown() override {
    for (const auto& f : files_) std::filesystem::remove(f);
  }
  std::string error_of(const std::string& text) {
    const auto file = write(text);
    try {
      load_scenario(file);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "no error";
  }
  std::vector<std::filesystem::path> files_;
};

TEST_F(ScenarioErrors, NameFileLineAndKey) {
  std::string e = error_of("duration_s: 5\nsteering:\n  shape: zigzag\n");
  EXPECT_NE(e.find(".yaml:3: key 'steering.shape'"), std::string::npos) << e;
  EXPECT_NE(e.find("zigzag"), std::string::npos) << e;
  e = error_of("steering:\n  shape: none\n");
  EXPECT_NE(e.find("key 'duration_s': missing"), std::string::npos) << e;
  e = error_of("duration_s: 5\nduraton_s: 6\n");
  EXPECT_NE(e.find(":2: key 'duraton_s': unknown key"), std::string::npos) << e;
  e = error_of("duration_s: 5\nsteering:\n  shape: table\n  angle_deg: [[0, 0], [2, 1], [1, 3]]\n");
  EXPECT_NE(e.find(":4: key 'steering.angle_deg': times must increase strictly (row at line 4)"),
            std::string::npos)
      << e;
  e = error_of("duration_s: -1\n");
  EXPECT_NE(e.find(":1: key 'duration_s': expected a positive number"), std::string::npos) << e;
  e = error_of(
      "duration_s: 5\nlongitudinal:\n  mode: launch\n  start_s: 0\n  drive_torque_Nm: {rx: 3}\n");
  EXPECT_NE(e.find(":5: key 'longitudinal.drive_torque_Nm.rx': unknown key"), std::string::npos)
      << e;
  e = error_of("duration_s: [5\n");
  EXPECT_NE(e.find(".yaml:"), std::string::npos) << e;
  e = error_of("duration_s: .nan\n");
  EXPECT_NE(e.find("key 'duration_s'"), std::string::npos) << e;
  e = error_of("duration_s: 5\nsteering:\n  shape: step\n  start_s: 1\n");
  EXPECT_NE(e.find("give either 'angle_deg'"), std::string::npos) << e;
}

TEST_F(ScenarioErrors, WheelTablesOverrideBroadNamesAndAddToDrivers) {
  const auto file = write(
      "duration_s: 5\n"
      "longitudinal:\n  mode: brake_to_stop\n  start_s: 1\n  brake_torque_Nm: {all: 100}\n"
      "wheel_tables:\n"
      "  brake_torque_Nm:\n    front: [[0, 0], [2, 400]]\n    fl: [[0, 0], [2, 800]]\n"
      "  steer_deg:\n    rear: [[0, 0], [1, -2]]\n");
  Manoeuvre m(load_scenario(file));
  const VehicleInputs in = m.inputs(1.5, {});
  EXPECT_NEAR(in.brake_torque_Nm[kFrontLeft], 100.0 + 0.75 * 800.0, 1e-9);  // fl overrides front
  EXPECT_NEAR(in.brake_torque_Nm[kFrontRight], 100.0 + 0.75 * 400.0, 1e-9);
  EXPECT_NEAR(in.brake_torque_Nm[kRearLeft], 100.0, 1e-9);
  EXPECT_NEAR(in.steer_angle_rad[kRearRight], -2.0 * kDeg, 1e-12);
  EXPECT_EQ(in.steer_angle_rad[kFrontLeft], 0.0);
}

TEST_F(ScenarioErrors, MissingFileIsAConfigError) {
  EXPECT_THROW(load_scenario("/nonexistent/scenario.yaml"), ConfigError);
}

}  // namespace
}  // namespace hil::model
