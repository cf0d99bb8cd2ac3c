// The final statistics against their reader: every number tests/ecu/vcan/verdict.py
// takes from the report comes back as it was put in (distinct values, so a field
// read from the wrong place shows).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "final_report.hpp"
#include "hil/rt/sim_config.hpp"

namespace hil::sim::test {
namespace {

std::map<std::string, std::string> verdict_reading(const std::string& report) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("hil_final_report_" + std::to_string(::getpid()) + ".log");
  std::ofstream(path) << report;
  const std::string script =
      "import sys, verdict\n"
      "s = verdict.sim_stats(sys.argv[1])\n"
      "for k, v in sorted(s.items()):\n"
      "    if k != 'text': print(k, v)\n";
  const std::string command = "PYTHONPATH=" + std::string(HIL_TEST_SOURCE_DIR) +
                              "/tests/ecu/vcan python3 -c \"" + script + "\" " + path.string() +
                              " 2>&1";
  std::map<std::string, std::string> out;
  std::FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  char line[4096];
  while (std::fgets(line, sizeof line, pipe) != nullptr) {
    std::istringstream in(line);
    std::string key;
    in >> key;
    std::string rest;
    std::getline(in, rest);
    out[key] = rest.substr(rest.find_first_not_of(' '));
  }
  EXPECT_EQ(pclose(pipe), 0);
  std::filesystem::remove(path);
  return out;
}

TEST(FinalReport, VerdictReadsEveryCounterItJudges) {
  rt::SimConfig config = rt::load_sim_config(std::string(HIL_TEST_SOURCE_DIR) + "/config/hil.yaml");
  rt::Snapshot s;
  s.loop.ticks = 29'970;
  s.loop.missed_ticks = 31;
  s.loop.compute_max_ns = 812'300;
  s.loop.compute_over_half_period = 7;
  s.rx.timeouts = 5;
  s.rx.unknown_id = 11;
  s.rx.wrong_length = 12;
  s.rx.checksum_errors = 13;
  s.rx.counter_errors = 14;
  s.rx.non_finite = 15;
  s.rx.out_of_range = 16;
  s.bus.rx_dropped_by_kernel = 17;
  std::ostringstream report;
  print_final_report(report, s, config);
  const auto v = verdict_reading(report.str());
  ASSERT_FALSE(v.empty()) << report.str();
  EXPECT_EQ(v.at("periods"), "30001");
  EXPECT_EQ(v.at("misses"), "31");
  EXPECT_EQ(v.at("ticks"), "29970");
  EXPECT_EQ(v.at("period_us"), "1000.0");
  EXPECT_EQ(v.at("compute_max_us"), "812.3");
  EXPECT_EQ(v.at("compute_over_half"), "7");
  EXPECT_EQ(v.at("timeouts"), "5");
  EXPECT_EQ(v.at("rx_dropped"), "17");
  EXPECT_EQ(v.at("rejected"), "81");
  EXPECT_EQ(v.at("rejected_by"),
            "{'unknown id': 11, 'wrong length': 12, 'checksum': 13, 'counter': 14, "
            "'non-finite': 15, 'out of range': 16}");
}

}  // namespace
}  // namespace hil::sim::test
