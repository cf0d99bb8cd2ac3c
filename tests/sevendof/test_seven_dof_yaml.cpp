// The 7-DOF vehicle file: the shipped files load; malformed ones fail naming file, line, key.
#include <gtest/gtest.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "hil/model/config_error.hpp"
#include "hil/model/seven_dof.hpp"
#include "model_loaders.hpp"

namespace hil::model {
namespace {

std::filesystem::path source_dir() {
  const char* dir = std::getenv("HIL_SOURCE_DIR");
  return dir ? std::filesystem::path(dir) : std::filesystem::current_path();
}

std::unique_ptr<VehicleModel> load(const std::filesystem::path& file) {
  return load_seven_dof_model(YAML::LoadFile(file.string()), file);
}

TEST(SevenDofYaml, ShippedVehiclesLoadWithTheirValues) {
  const auto model = load(source_dir() / "config/vehicles/seven_dof.yaml");
  const auto* seven = dynamic_cast<const SevenDofModel*>(model.get());
  ASSERT_NE(seven, nullptr);
  const SevenDofParams& p = seven->params();
  EXPECT_EQ(p.mass_kg, 1300.0);
  EXPECT_EQ(p.yaw_inertia_kgm2, 1400.0);
  EXPECT_EQ(p.cg_to_front_axle_m + p.cg_to_rear_axle_m, 2.745);
  EXPECT_EQ(p.track_m, 1.7);
  EXPECT_EQ(p.wheel_radius_m, 0.33);
  EXPECT_EQ(p.wheel_inertia_kgm2, 1.0);
  EXPECT_EQ(p.lateral.B, 8.11);
  EXPECT_EQ(p.powertrain.max_torque_Nm[kRearLeft], 2000.0);
  EXPECT_EQ(p.powertrain.power_limit_W[kFrontRight], 150000.0);
  EXPECT_EQ(p.powertrain.torque_rate_limit_Nmps, 60000.0);
  EXPECT_EQ(p.wheel_set, SevenDofWheelSet::kFourWheels);

  const auto text = load(source_dir() / "config/vehicles/seven_dof_text.yaml");
  const auto* text_model = dynamic_cast<const SevenDofModel*>(text.get());
  ASSERT_NE(text_model, nullptr);
  EXPECT_EQ(text_model->params().wheel_set, SevenDofWheelSet::kSingleRearWheel);
  EXPECT_FALSE(text_model->params().friction_ellipse);
}

class SevenDofYamlErrors : public ::testing::Test {
 protected:
  // The shipped file with one line replaced (or appended when `from` is empty).
  std::string error_with(const std::string& from, const std::string& to) {
    std::ifstream in(source_dir() / "config/vehicles/seven_dof.yaml");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (from.empty()) {
      text += to;
    } else {
      const auto at = text.find(from);
      EXPECT_NE(at, std::string::npos) << from;
      text.replace(at, from.size(), to);
    }
    file_ = std::filesystem::temp_directory_path() /
            ("hil_seven_dof_" + std::to_string(::getpid()) + ".yaml");
    std::ofstream(file_) << text;
    try {
      load(file_);
    } catch (const ConfigError& e) {
      return e.what();
    } catch (const YAML::Exception& e) {
      return std::string("YAML exception: ") + e.what();
    }
    return "no error";
  }
  void TearDown() override { std::filesystem::remove(file_); }
  std::filesystem::path file_;
};

TEST_F(SevenDofYamlErrors, NameFileLineAndKey) {
  std::string e = error_with("mass_kg: 1300", "mass_kg: -5");
  EXPECT_NE(e.find(file_.string() + ":6: key 'mass_kg': expected a positive number"),
            std::string::npos)
      << e;
  e = error_with("mass_kg: 1300", "mass_kg: heavy");
  EXPECT_NE(e.find(":6: key 'mass_kg'"), std::string::npos) << e;
  e = error_with("mass_kg: 1300\n", "");
  EXPECT_NE(e.find("key 'mass_kg': missing"), std::string::npos) << e;
  e = error_with("lateral: {B: 8.11,", "lateral: {B: -8.11,");
  EXPECT_NE(e.find("key 'tire.lateral.B': expected a positive number"), std::string::npos) << e;
  e = error_with("type: magic_formula", "type: pac2002");
  EXPECT_NE(e.find("key 'tire.type': expected 'magic_formula'"), std::string::npos) << e;
  e = error_with("", "mas_kg: 1300\n");
  EXPECT_NE(e.find("key 'mas_kg': unknown key"), std::string::npos) << e;
  e = error_with("wheel_set: four_wheels", "wheel_set: three");
  EXPECT_NE(e.find(":5: key 'wheel_set'"), std::string::npos) << e;
  e = error_with("max_torque_rear_Nm: 2000", "max_torque_back_Nm: 2000");
  EXPECT_NE(e.find("key 'powertrain.max_torque_rear_Nm': missing"), std::string::npos) << e;
  e = error_with("power_limit_mode: per_wheel", "power_limit_mode: per_car");
  EXPECT_NE(e.find("key 'powertrain.power_limit_mode': expected 'per_wheel' or 'per_axle'"),
            std::string::npos)
      << e;
  e = error_with("imu_position_m: [0.0, 0.0, 0.0]", "imu_position_m: [0.0, 0.0]");
  EXPECT_NE(e.find("key 'imu_position_m': expected [x, y, z]"), std::string::npos) << e;
  e = error_with("E: -0.5}", "E: .inf}");
  EXPECT_NE(e.find("key 'tire.longitudinal.E'"), std::string::npos) << e;
}

}  // namespace
}  // namespace hil::model
