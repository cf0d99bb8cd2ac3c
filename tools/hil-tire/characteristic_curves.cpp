#include "characteristic_curves.hpp"

#include <string>

#include "tire_table.hpp"

namespace hil::tools {
namespace {

constexpr int kPoints = 161;
constexpr double kKappaSpan = 0.4;
constexpr double kAlphaSpan_deg = 15.0;

double sweep(double span, int i) { return -span + 2.0 * span * i / (kPoints - 1); }

void write_point(std::FILE* out, const model::TireModel& tire, const CurveSettings& s,
                 const std::string& curve, OperatingPoint point) {
  point.gamma_deg = s.gamma_deg;
  point.Vx_mps = s.Vx_mps;
  write_csv_row(out, point, tire.evaluate(to_tire_input(point, s.road_friction)), curve + ",");
}

}  // namespace

void write_characteristic_curves(std::FILE* out, const model::TireModel& tire,
                                 const CurveSettings& s) {
  std::fprintf(out, "curve,%s\n", kCsvHeader);
  for (double Fz : s.loads_N) {
    for (int i = 0; i < kPoints; ++i) {
      write_point(out, tire, s, "pure_kappa", {Fz, sweep(kKappaSpan, i), 0.0, 0.0, 0.0});
      write_point(out, tire, s, "pure_alpha", {Fz, 0.0, sweep(kAlphaSpan_deg, i), 0.0, 0.0});
    }
  }
  const double Fz_mid = s.loads_N[s.loads_N.size() / 2];
  for (double alpha_deg : {0.0, 2.0, 4.0, 8.0}) {
    for (int i = 0; i < kPoints; ++i) {
      write_point(out, tire, s, "combined_kappa",
                  {Fz_mid, sweep(kKappaSpan, i), alpha_deg, 0.0, 0.0});
    }
  }
  for (double kappa : {0.0, 0.05, 0.1, 0.2}) {
    for (int i = 0; i < kPoints; ++i) {
      write_point(out, tire, s, "combined_alpha",
                  {Fz_mid, kappa, sweep(kAlphaSpan_deg, i), 0.0, 0.0});
    }
  }
}

}  // namespace hil::tools
