// The vehicle file: config/vehicles/ctu_twintrack.yaml holds the original vehicle's
// numbers (checked against the specification's table, copied here), the PAC2002
// option loads, and malformed files fail with the file, the line and the key.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "hil/model/config_error.hpp"
#include "hil/model/twin_track.hpp"
#include "model_loaders.hpp"

namespace hil::model {
namespace {

std::filesystem::path source_dir() {
  const char* dir = std::getenv("HIL_SOURCE_DIR");
  return dir ? dir : HIL_TEST_SOURCE_DIR;
}

std::filesystem::path vehicle_file() { return source_dir() / "config/vehicles/ctu_twintrack.yaml"; }

std::string vehicle_text() {
  std::ifstream in(vehicle_file());
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::unique_ptr<VehicleModel> load_text(const std::string& text) {
  return load_twin_track_model(YAML::Load(text), vehicle_file());
}

// Replaces `from` (which must occur once) and returns the 1-based line it is on.
int replace(std::string& text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  EXPECT_EQ(text.find(from, at + 1), std::string::npos) << from;
  text.replace(at, from.size(), to);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

// "<line>: key '<key>'" as the loader writes it (ostringstream: GCC 12 warns falsely
// about std::string concatenation here).
std::string at_line(int line, const std::string& key) {
  std::ostringstream s;
  s << ":" << line << ": key '" << key << "'";
  return s.str();
}

std::string error_of(const std::string& text) {
  try {
    load_text(text);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(TwinTrackConfig, OriginalVehicleHasTheSpecificationsNumbers) {
  auto model = load_twin_track_model(YAML::LoadFile(vehicle_file().string()), vehicle_file());
  const auto* twin = dynamic_cast<const TwinTrackModel*>(model.get());
  ASSERT_NE(twin, nullptr);
  const TwinTrackParams& p = twin->params();
  EXPECT_EQ(p.mass_kg, 1300.0);
  EXPECT_EQ(p.inertia_kgm2.diagonal(), Eigen::Vector3d(200, 1300, 1400));
  EXPECT_DOUBLE_EQ(p.wheelbase_m(), 2.745);
  EXPECT_DOUBLE_EQ(p.cg_to_front_axle_m, 1.3725);
  EXPECT_DOUBLE_EQ(p.cg_to_rear_axle_m, 1.3725);
  EXPECT_EQ(p.cg_to_left_track_m, 0.85);
  EXPECT_EQ(p.cg_to_right_track_m, 0.85);
  EXPECT_EQ(p.cg_to_spring_anchor_m, 0.25);
  EXPECT_EQ(p.spring_stiffness_front_Npm, 30000.0);
  EXPECT_EQ(p.spring_stiffness_rear_Npm, 40000.0);
  EXPECT_EQ(p.damping_front_Nspm, 8000.0);
  EXPECT_EQ(p.damping_rear_Nspm, 8000.0);
  EXPECT_EQ(p.wheel_radius_m, 0.33);
  EXPECT_EQ(p.wheel_inertia_kgm2, 1.0);
  EXPECT_EQ(p.drag_coefficient, 0.18);
  EXPECT_EQ(p.frontal_area_m2, 2.0);
  EXPECT_EQ(p.air_density_kgpm3, 1.22);
  EXPECT_EQ(p.rolling_resistance_coefficient, 0.0113);
  EXPECT_EQ(p.powertrain.max_torque_Nm, (PerWheel{1200, 1200, 2000, 2000}));
  EXPECT_EQ(p.powertrain.torque_rate_limit_Nmps, 60000.0);
  EXPECT_EQ(p.powertrain.power_limit_W, (PerWheel{150e3, 150e3, 200e3, 200e3}));
  EXPECT_NEAR(p.steering.max_road_wheel_angle_rad, 60.0 * M_PI / 180.0, 1e-12);
  EXPECT_NEAR(p.steering.max_road_wheel_rate_radps, 25000.0 / 12.0 * M_PI / 180.0, 1e-9);
  EXPECT_EQ(p.max_substep_s, 0.001);
  // The simplified tire with the original constants: |B| C D at Fz0 = 4000 N.
  EXPECT_EQ(twin->tire(kFrontLeft).name(), "simplified");
  EXPECT_NEAR(twin->tire(kFrontLeft).longitudinal_stiffness_N(4000), 7 * 1.6 * 8600, 1e-6);
  EXPECT_NEAR(twin->tire(kRearRight).cornering_stiffness_N_per_rad(4000), 8.11 * 1.3 * 7800, 1e-6);
}

TEST(TwinTrackConfig, Pac2002OptionLoadsAndDrives) {
  std::string text = vehicle_text();
  replace(text,
          "tire:\n  type: simplified\n  nominal_load_N: 4000\n"
          "  Fx: {B: 7, C: 1.6, D: 8600, E: -0.5}\n  Fy: {B: -8.11, C: 1.3, D: 7800, E: 0.2}\n"
          "  Mz: {B: -15.11, C: 1.4413, D: 369.9, E: 0.22279}\n",
          "tire:\n  type: pac2002\n  file: ../tires/ctu_rimac_275_35R20.tir\n");
  auto model = load_text(text);
  const auto* twin = dynamic_cast<const TwinTrackModel*>(model.get());
  ASSERT_NE(twin, nullptr);
  EXPECT_NE(twin->tire(kFrontLeft).name(), "simplified");
  // Launch, brake to a stop (the wheels lock on this tire) and stand still; then drive
  // off and turn.
  VehicleInputs in;
  in.drive_torque_Nm = {300, 300, 300, 300};
  for (int k = 0; k < 3000; ++k) ASSERT_EQ(model->step(in, 1e-3), StepStatus::kOk);
  EXPECT_GT(model->outputs().speed_over_ground_mps, 5.0);
  in = {};
  in.brake_torque_Nm = {1500, 1500, 1500, 1500};
  for (int k = 0; k < 5000; ++k) ASSERT_EQ(model->step(in, 1e-3), StepStatus::kOk);
  EXPECT_LT(std::fabs(model->outputs().velocity_body_mps.x()), 1e-3);
  EXPECT_LT(std::fabs(model->outputs().velocity_body_mps.y()), 1e-3);
  for (const auto& w : model->outputs().wheel) EXPECT_EQ(w.omega_radps, 0.0);
  in = {};
  in.drive_torque_Nm = {300, 300, 300, 300};
  in.steer_angle_rad = {0.05, 0.05, 0, 0};
  for (int k = 0; k < 4000; ++k) ASSERT_EQ(model->step(in, 1e-3), StepStatus::kOk);
  EXPECT_GT(model->outputs().angular_rate_body_radps.z(), 0.1);
}

TEST(TwinTrackConfig, MalformedValueNamesFileLineAndKey) {
  std::string text = vehicle_text();
  const int line = replace(text, "mass_kg: 1300", "mass_kg: heavy");
  const std::string error = error_of(text);
  EXPECT_NE(error.find("ctu_twintrack.yaml" + at_line(line, "body.mass_kg")), std::string::npos)
      << error;
}

TEST(TwinTrackConfig, RangeErrorsNameTheKey) {
  struct Case {
    std::string from, to, key;
  };
  for (const Case& c :
       {Case{"mass_kg: 1300", "mass_kg: -1300", "body.mass_kg"},
        Case{"radius_m: 0.33", "radius_m: .nan", "wheels.radius_m"},
        Case{"cg_to_front_axle_m: 1.3725", "cg_to_front_axle_m: 3.0", "body.cg_to_front_axle_m"},
        Case{"[fl, fr, rl, rr]", "[fl, rx]", "powertrain.driven_wheels"},
        Case{"power_limit_mode: per_wheel", "power_limit_mode: sometimes",
             "powertrain.power_limit_mode"},
        Case{"type: simplified", "type: magic", "tire.type"},
        Case{"Fx: {B: 7, C: 1.6, D: 8600, E: -0.5}", "Fx: {B: 7, C: 1.6, D: 8600, E: 1.5}",
             "tire.Fx.E"},
        Case{"inertia_kgm2: [200, 1300, 1400]", "inertia_kgm2: [200, -1300, 1400]",
             "body.inertia_kgm2"},
        Case{"max_substep_s: 0.001", "max_substep_s: 0.01", "integration.max_substep_s"}}) {
    std::string text = vehicle_text();
    const int line = replace(text, c.from, c.to);
    const std::string error = error_of(text);
    EXPECT_NE(error.find(at_line(line, c.key)), std::string::npos) << c.to << " -> " << error;
  }
}

TEST(TwinTrackConfig, MissingAndUnknownKeysAreErrors) {
  std::string text = vehicle_text();
  replace(text, "  spring_stiffness_rear_Npm: 40000\n", "");
  std::string error = error_of(text);
  EXPECT_NE(error.find("'suspension.spring_stiffness_rear_Npm': missing"), std::string::npos)
      << error;

  text = vehicle_text();
  const int line = replace(text, "  mass_kg: 1300\n", "  mass_kg: 1300\n  masss_kg: 1300\n") + 1;
  error = error_of(text);
  EXPECT_NE(error.find(at_line(line, "body.masss_kg") + ": unknown key"), std::string::npos)
      << error;

  text = vehicle_text();
  replace(text, "file: ../tires/ctu_rimac_275_35R20.tir", "x");  // in a comment: harmless
  replace(text, "tire:\n  type: simplified",
          "tire:\n  type: pac2002\n  file: ../tires/none.tir\n  old: simplified");
  error = error_of(text);
  EXPECT_NE(error.find("tire.old"), std::string::npos) << error;
}

TEST(TwinTrackConfig, MissingTirFileIsAnError) {
  std::string text = vehicle_text();
  replace(text, "tire:\n  type: simplified\n  nominal_load_N: 4000\n",
          "tire:\n  type: pac2002\n  file: ../tires/does_not_exist.tir\n  nominal_load_N: 4000\n");
  replace(text,
          "  Fx: {B: 7, C: 1.6, D: 8600, E: -0.5}\n  Fy: {B: -8.11, C: 1.3, D: 7800, E: 0.2}\n"
          "  Mz: {B: -15.11, C: 1.4413, D: 369.9, E: 0.22279}\n",
          "");
  replace(text, "  nominal_load_N: 4000\n", "");
  const std::string error = error_of(text);
  EXPECT_NE(error.find("does_not_exist.tir"), std::string::npos) << error;
}

}  // namespace
}  // namespace hil::model
