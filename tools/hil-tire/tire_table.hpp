#pragma once
// Operating points of a tire in the tool's ISO-W terms and their CSV rows:
//   Fz,kappa,alpha_deg,gamma_deg,Vx,Fx,Fy,Mz,Mx,My   (N, -, deg, deg, m/s, N, N, Nm, Nm, Nm)
// alpha_deg follows ISO 8855 / TYDEX W: positive when the wheel moves to the left of
// its heading (Vy > 0), so a restoring tire gives Fy < 0 there, as in MF-Tyre tools.
#include <cstdio>
#include <string>

#include "hil/model/tire_model.hpp"

namespace hil::tools {

struct OperatingPoint {
  double Fz_N = 0.0;
  double kappa = 0.0;
  double alpha_deg = 0.0;  // ISO-W
  double gamma_deg = 0.0;
  double Vx_mps = 0.0;
};

// The one conversion from the tool's ISO-W slip angle to TireInput's (opposite sign).
model::TireInput to_tire_input(const OperatingPoint& point, double road_friction);

extern const char* const kCsvHeader;  // "Fz,kappa,alpha_deg,gamma_deg,Vx,Fx,Fy,Mz,Mx,My"

// One CSV line; `prefix` (e.g. a curve name and a comma) goes first if not empty.
void write_csv_row(std::FILE* out, const OperatingPoint& point, const model::TireForces& forces,
                   const std::string& prefix = "");

}  // namespace hil::tools
