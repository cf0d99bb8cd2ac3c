#include "tire_table.hpp"

#include <numbers>

namespace hil::tools {

const char* const kCsvHeader = "Fz,kappa,alpha_deg,gamma_deg,Vx,Fx,Fy,Mz,Mx,My";

model::TireInput to_tire_input(const OperatingPoint& point, double road_friction) {
  constexpr double kRadPerDeg = std::numbers::pi / 180.0;
  model::TireInput in;
  in.Fz_N = point.Fz_N;
  in.kappa = point.kappa;
  in.alpha_rad = -point.alpha_deg * kRadPerDeg;  // ISO-W -> TireInput
  in.gamma_rad = point.gamma_deg * kRadPerDeg;
  in.Vx_mps = point.Vx_mps;
  in.road_friction = road_friction;
  return in;
}

void write_csv_row(std::FILE* out, const OperatingPoint& point, const model::TireForces& forces,
                   const std::string& prefix) {
  // %.10g keeps every digit a tire engineer could compare against another tool;
  // adding +0.0 prints a negative zero as 0.
  std::fprintf(out, "%s%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g\n",
               prefix.c_str(), point.Fz_N + 0.0, point.kappa + 0.0, point.alpha_deg + 0.0,
               point.gamma_deg + 0.0, point.Vx_mps + 0.0, forces.Fx_N + 0.0, forces.Fy_N + 0.0,
               forces.Mz_Nm + 0.0, forces.Mx_Nm + 0.0, forces.My_Nm + 0.0);
}

}  // namespace hil::tools
