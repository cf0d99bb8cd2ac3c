// The hil-tire tool, run as a user would: CSV header, values from the equations,
// exit statuses, the plot.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tire_test_support.hpp"
#include "tool_run.hpp"

namespace hil::model::test {
namespace {

using hil::test::ToolRun;

ToolRun run(const std::string& arguments) {
  return hil::test::run_tool(std::string(HIL_TIRE_EXE) + " " + arguments);
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::vector<double> fields(const std::string& line) {
  std::vector<double> out;
  std::istringstream in(line);
  for (std::string f; std::getline(in, f, ',');) out.push_back(std::stod(f));
  return out;
}

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

TEST(HilTireCli, PrintsTheCsvHeaderAndValuesFromTheEquations) {
  const std::string tir = write_temp("cli_minimal.tir", minimal_tir_text());
  const ToolRun r =
      run("-q --tir " + tir + " --fz 5000 --kappa 0,0.05 --alpha-deg 0,2.8647889756541");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto rows = lines(r.out);
  ASSERT_EQ(rows.size(), 5u) << r.out;
  EXPECT_EQ(rows[0], "Fz,kappa,alpha_deg,gamma_deg,Vx,Fx,Fy,Mz,Mx,My");
  const auto free_rolling = fields(rows[1]);
  ASSERT_EQ(free_rolling.size(), 10u);
  EXPECT_EQ(free_rolling[5], 0.0);  // no PHX/PVX shifts: no Fx without slip
  // Worked by hand in test_pac2002_hand.cpp (point 1).
  EXPECT_NEAR(fields(rows[2])[5], 3777.545215, 1e-5);
  // alpha = 0.05 rad ISO-W, i.e. the wheel moves to the left: restoring Fy < 0.
  EXPECT_LT(fields(rows[3])[6], -1000.0);
}

TEST(HilTireCli, SweepsAreCartesianProducts) {
  const ToolRun r = run("-q --tir " + rimac_tir().string() +
                        " --fz 3000,5000 --kappa -0.1:0.1:5 --alpha-deg 0,1,2");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(lines(r.out).size(), 1u + 2 * 5 * 3);
}

TEST(HilTireCli, VehicleTireThroughTheTireFactory) {
  const ToolRun r =
      run("--vehicle " + (source_dir() / "config/vehicles/ctu_twintrack.yaml").string() +
          " --fz 4000 --kappa 0");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto rows = lines(r.out);
  ASSERT_EQ(rows.size(), 2u) << r.out;
  EXPECT_EQ(fields(rows[1])[5], 0.0);  // simplified Pacejka: D sin(C atan(0)) = 0
}

TEST(HilTireCli, VehiclePac2002TireIsTheSameAsItsTirFile) {
  const std::string yaml = write_temp(
      "cli_vehicle.yaml", "tire:\n  type: pac2002\n  file: " + rimac_tir().string() + "\n");
  const std::string point = " --kappa 0.05 --alpha-deg -3 --gamma-deg 1";
  const ToolRun via_vehicle = run("-q --vehicle " + yaml + point);
  const ToolRun via_tir = run("-q --tir " + rimac_tir().string() + point);
  ASSERT_EQ(via_vehicle.status, 0) << via_vehicle.out;
  ASSERT_EQ(via_tir.status, 0) << via_tir.out;
  const auto vehicle_rows = lines(via_vehicle.out);
  ASSERT_FALSE(vehicle_rows.empty());
  EXPECT_EQ(vehicle_rows.back(), lines(via_tir.out).back());
  EXPECT_EQ(fields(vehicle_rows.back())[0], 4100.0);  // FNOMIN is the default load
}

// The rimac file is a LEFT tire: on the right it is its mirror image, on the left itself.
TEST(HilTireCli, SideMirrorsATireOfTheOtherSide) {
  const std::string tir = "-q --tir " + rimac_tir().string() + " --kappa 0.05";
  const ToolRun right = run(tir + " --side right --alpha-deg 3 --gamma-deg 1");
  const ToolRun left = run(tir + " --side left --alpha-deg -3 --gamma-deg -1");
  const ToolRun own = run(tir + " --alpha-deg -3 --gamma-deg -1");
  ASSERT_EQ(right.status, 0) << right.out;
  ASSERT_EQ(left.status, 0) << left.out;
  EXPECT_EQ(lines(left.out).back(), lines(own.out).back());
  // Fz,kappa,alpha_deg,gamma_deg,Vx,Fx,Fy,Mz,Mx,My
  const std::vector<double> r = fields(lines(right.out).back());
  const std::vector<double> l = fields(lines(left.out).back());
  ASSERT_EQ(r.size(), 10u);
  ASSERT_EQ(l.size(), 10u);
  EXPECT_EQ(r[5], l[5]);
  EXPECT_EQ(r[6], -l[6]);
  EXPECT_EQ(r[7], -l[7]);
  EXPECT_EQ(r[8], -l[8]);
  EXPECT_EQ(r[9], l[9]);
  EXPECT_NE(r[6], -fields(lines(run(tir + " --alpha-deg -3 --gamma-deg -1 --side right").out)
                              .back())[6]);
  EXPECT_EQ(run(tir + " --side middle").status, 2);
}

TEST(HilTireCli, BadFileNamesFileLineAndKey) {
  std::string text = minimal_tir_text();
  text.replace(text.find("PCX1 = 1.5"), 10, "PCX1 = 1,5");
  const std::string tir = write_temp("cli_bad.tir", text);
  const ToolRun r = run("--tir " + tir);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("cli_bad.tir:19: key 'PCX1': expected a number"), std::string::npos)
      << r.out;
}

TEST(HilTireCli, BadCommandLineIsStatusTwo) {
  EXPECT_EQ(run("--tir " + rimac_tir().string() + " --kappa 0:1").status, 2);
  EXPECT_EQ(run("--kappa 0").status, 2);  // no tire given
  EXPECT_EQ(run("--tir " + rimac_tir().string() + " --vehicle x.yaml").status, 2);
  const ToolRun help = run("--help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("CONVENTIONS"), std::string::npos);
  EXPECT_NE(help.out.find("EXIT STATUS"), std::string::npos);
}

TEST(HilTireCli, PlotWritesAPng) {
  if (std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "python3-matplotlib not installed";
  }
  const std::string png = ::testing::TempDir() + "cli_rimac.png";
  std::remove(png.c_str());
  const ToolRun r = run("-q --tir " + rimac_tir().string() + " --plot " + png);
  ASSERT_EQ(r.status, 0) << r.out;
  std::ifstream in(png, std::ios::binary);
  char signature[8] = {};
  in.read(signature, 8);
  EXPECT_EQ(std::string(signature + 1, 3), "PNG");
}

}  // namespace
}  // namespace hil::model::test
