#pragma once
// The standard set of curves a tire engineer looks at, as CSV rows with a leading
// `curve` column for hil-tire-plot.py:
//   pure_kappa      Fx vs kappa at alpha = 0, one curve per load
//   pure_alpha      Fy, Mz vs alpha at kappa = 0, one curve per load
//   combined_kappa  Fx vs kappa at the middle load, alpha = 0, 2, 4, 8 deg
//   combined_alpha  Fy vs alpha at the middle load, kappa = 0, 0.05, 0.1, 0.2
#include <cstdio>
#include <vector>

#include "hil/model/tire_model.hpp"

namespace hil::tools {

struct CurveSettings {
  std::vector<double> loads_N;  // at least one
  double gamma_deg = 0.0;
  double Vx_mps = 20.0;
  double road_friction = 1.0;
};

void write_characteristic_curves(std::FILE* out, const model::TireModel& tire,
                                 const CurveSettings& settings);

}  // namespace hil::tools
