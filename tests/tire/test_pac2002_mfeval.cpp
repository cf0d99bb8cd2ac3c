// The PAC2002 model against MFeval, the open MF-Tyre implementation validated against
// TNO's solver, run by hand (tests/data/tires/mfeval/README.md says how): 1000 operating
// points per file over pure and combined slip, five files, one of them with every
// scaling factor away from 1. Every point must be within 0.1 % or 1 N / 1 Nm.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "tire_test_support.hpp"

namespace hil::model::test {
namespace {

struct ReferencePoint {
  double Fz, kappa, alpha_iso, gamma, Vx;
  double Fx, Fy, Mz, Mx, My;
};

std::vector<ReferencePoint> read_table(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  std::vector<ReferencePoint> points;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream row(line);
    ReferencePoint r{};
    row >> r.Fz >> r.kappa >> r.alpha_iso >> r.gamma >> r.Vx >> r.Fx >> r.Fy >> r.Mz >> r.Mx >>
        r.My;
    if (!row.fail()) points.push_back(r);
  }
  return points;
}

// Error as a fraction of the allowed error (0.1 % or 1 N / 1 Nm, whichever is larger).
double error_ratio(double model, double reference) {
  return std::abs(model - reference) / std::max(1.0, 1e-3 * std::abs(reference));
}

struct TableResult {
  int failures = 0;
  double worst_ratio = 0.0;
};

std::filesystem::path tir_of(const std::string& name) {
  return name == "ctu_rimac_275_35R20" ? rimac_tir() : test_tir(name + ".tir");
}

TableResult compare(const std::string& name, Pac2002Equations equations, bool report) {
  const Pac2002Tire tire(read_tir_file(tir_of(name)).parameters, "pac2002", equations);
  const std::vector<ReferencePoint> points =
      read_table(source_dir() / "tests/data/tires/mfeval" / (name + ".csv"));
  EXPECT_EQ(points.size(), 1000u);
  TableResult result;
  for (const ReferencePoint& r : points) {
    TireInput in;
    in.Fz_N = r.Fz;
    in.kappa = r.kappa;
    in.alpha_rad = -r.alpha_iso;  // TireInput's slip angle is the negative of ISO-W's
    in.gamma_rad = r.gamma;
    in.Vx_mps = r.Vx;
    const TireForces f = tire.evaluate(in);
    const double ratio = std::max({error_ratio(f.Fx_N, r.Fx), error_ratio(f.Fy_N, r.Fy),
                                   error_ratio(f.Mz_Nm, r.Mz), error_ratio(f.Mx_Nm, r.Mx),
                                   error_ratio(f.My_Nm, r.My)});
    result.worst_ratio = std::max(result.worst_ratio, ratio);
    if (ratio > 1.0 && ++result.failures <= 5 && report) {
      ADD_FAILURE() << name << " Fz " << r.Fz << " kappa " << r.kappa << " alpha " << r.alpha_iso
                    << " gamma " << r.gamma << " Vx " << r.Vx << ": Fx " << f.Fx_N << " / " << r.Fx
                    << ", Fy " << f.Fy_N << " / " << r.Fy << ", Mz " << f.Mz_Nm << " / " << r.Mz
                    << ", Mx " << f.Mx_Nm << " / " << r.Mx << ", My " << f.My_Nm << " / "
                    << r.My;
    }
  }
  return result;
}

class MfevalTable : public ::testing::TestWithParam<const char*> {};

TEST_P(MfevalTable, EveryPointWithinTolerance) {
  const TableResult result = compare(GetParam(), Pac2002Equations::kMfeval, true);
  EXPECT_EQ(result.failures, 0) << "of 1000 points";
  RecordProperty("worst_error_per_tolerance", std::to_string(result.worst_ratio));
  std::cout << GetParam() << ": worst error " << result.worst_ratio << " of the tolerance\n";
}

// The tables tell the two equation sets apart: the book's form misses MFeval on the
// files whose coefficients make the differences count.
TEST(MfevalTable, BookEquationsDiffer) {
  for (const char* name : {"ctu_rimac_275_35R20", "MagicFormula52_Parameters",
                           "MagicFormula52_Scaled", "mf_185_80R14", "UAZBUS_Pac02Tire"}) {
    const TableResult book = compare(name, Pac2002Equations::kBook, false);
    std::cout << name << ", book equations: " << book.failures
              << " of 1000 points outside the tolerance, worst " << book.worst_ratio << " times it\n";
    EXPECT_GT(book.failures, 10) << name;
  }
}

INSTANTIATE_TEST_SUITE_P(Files, MfevalTable,
                         ::testing::Values("ctu_rimac_275_35R20", "MagicFormula52_Parameters",
                                           "MagicFormula52_Scaled", "mf_185_80R14",
                                           "UAZBUS_Pac02Tire"));

}  // namespace
}  // namespace hil::model::test
