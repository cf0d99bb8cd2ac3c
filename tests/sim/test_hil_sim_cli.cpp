// hil-sim's exit statuses, as systemd and scripts see them: 0 for a valid --check,
// 2 for a bad command line, 3 for an unusable configuration, 5 for an interface
// that cannot be opened (no SocketCAN here, or no such interface).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "tool_run.hpp"

namespace hil::sim::test {
namespace {

using hil::test::ToolRun;

ToolRun run(const std::string& arguments) {
  return hil::test::run_tool(std::string(HIL_SIM_BINARY) + " " + arguments);
}

const std::string kConfig = std::string(HIL_TEST_SOURCE_DIR) + "/config/hil.yaml";

// A copy of the default configuration in the test's temporary directory, with one
// text replaced and its relative paths made absolute (the source tree stays untouched).
std::string config_with(const std::string& from, const std::string& to) {
  std::ifstream in(kConfig);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto replace = [&text](const std::string& a, const std::string& b) {
    const std::size_t at = text.find(a);
    if (at != std::string::npos) text.replace(at, a.size(), b);
    return at != std::string::npos;
  };
  EXPECT_TRUE(replace(from, to)) << from;
  const std::string config_dir = std::string(HIL_TEST_SOURCE_DIR) + "/config/";
  replace("dbc: hil.dbc", "dbc: " + config_dir + "hil.dbc");
  replace("vehicle: vehicles/", "vehicle: " + config_dir + "vehicles/");
  const std::string path = ::testing::TempDir() + "hil_sim_cli_" +
                           std::to_string(std::hash<std::string>{}(to)) + ".yaml";
  std::ofstream(path) << text;
  return path;
}

TEST(HilSimCli, CheckOfTheDefaultConfigurationSucceedsWithoutABus) {
  const ToolRun r = run("--config " + kConfig + " --check");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("configuration valid (3 inputs"), std::string::npos) << r.out;
}

TEST(HilSimCli, WhatTheDbcParserToleratedIsSaidAtStart) {
  const std::string dbc = ::testing::TempDir() + "hil_sim_cli_sloppy.dbc";
  {
    std::ifstream in(std::string(HIL_TEST_SOURCE_DIR) + "/config/hil.dbc");
    std::ofstream out(dbc);
    out << in.rdbuf() << "\nCM_ \"a comment without its semicolon\"\n";
  }
  const std::string config = config_with("dbc: hil.dbc", "dbc: " + dbc);
  const ToolRun r = run("--config " + config + " --check");
  std::filesystem::remove(config);
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("hil-sim: warning: " + dbc + ":"), std::string::npos) << r.out;
}

TEST(HilSimCli, BadCommandLinesExitTwo) {
  for (const char* args : {"--no-such-option", "--config", "--period-us x --config c.yaml",
                           "--config c.yaml --no-lcm --lcm-can"}) {
    const ToolRun r = run(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.out;
  }
}

TEST(HilSimCli, UnusableConfigurationsExitThreeNamingTheFileAndLine) {
  const ToolRun missing = run("--config /nonexistent/hil.yaml --check");
  EXPECT_EQ(missing.status, 3) << missing.out;
  EXPECT_NE(missing.out.find("/nonexistent/hil.yaml"), std::string::npos) << missing.out;

  const std::string broken = config_with("max_counter_jump: 3}", "max_counter_jump: 30}");
  const ToolRun range = run("--config " + broken + " --check");
  std::filesystem::remove(broken);
  EXPECT_EQ(range.status, 3) << range.out;
  EXPECT_NE(range.out.find(broken + ":"), std::string::npos) << range.out;
  EXPECT_NE(range.out.find("max_counter_jump"), std::string::npos) << range.out;

  const std::string unknown = config_with("input: drive_torque_fl}", "input: drive_torque_xx}");
  const ToolRun signal = run("--config " + unknown);  // also without --check: before any bus
  std::filesystem::remove(unknown);
  EXPECT_EQ(signal.status, 3) << signal.out;
}

TEST(HilSimCli, AnInterfaceThatCannotBeOpenedExitsFive) {
  const ToolRun r = run("--config " + kConfig + " --interface hilnosuch0 --no-lcm --duration 1");
  EXPECT_EQ(r.status, 5) << r.out;
  EXPECT_NE(r.out.find("hilnosuch0"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace hil::sim::test
