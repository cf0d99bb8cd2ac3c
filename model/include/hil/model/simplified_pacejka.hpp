#pragma once
// Simplified Magic Formula tire with constant B, C, D, E per Fx, Fy, Mz (twin-track
// text eq. 11), D scaled by Fz / Fz0, combined with the friction ellipse (eqs. 12-19).
// Signs follow ISO-W (tire_model.hpp): the sign of a given B is ignored, Fy restores
// (Fy > 0 for alpha > 0) and Mz aligns (Mz < 0 for alpha > 0).
#include "hil/model/tire_model.hpp"

namespace hil::model {

struct MagicFormulaCoefficients {
  double B = 0.0;  // stiffness factor (magnitude used)
  double C = 0.0;  // shape factor
  double D = 0.0;  // peak value at the nominal load (N or N m)
  double E = 0.0;  // curvature factor
};

struct SimplifiedPacejkaParams {
  double nominal_load_N = 4000.0;  // Fz0
  MagicFormulaCoefficients Fx{};
  MagicFormulaCoefficients Fy{};
  MagicFormulaCoefficients Mz{};
};

class SimplifiedPacejka final : public TireModel {
 public:
  explicit SimplifiedPacejka(const SimplifiedPacejkaParams& params);

  TireForces evaluate(const TireInput& in) const override;
  double longitudinal_stiffness_N(double Fz_N) const override;
  double cornering_stiffness_N_per_rad(double Fz_N) const override;
  std::string_view name() const override { return "simplified"; }

  const SimplifiedPacejkaParams& params() const { return params_; }

 private:
  SimplifiedPacejkaParams params_;
};

}  // namespace hil::model
