#pragma once
// Coefficients of a PAC2002 / MF-Tyre 5.2 (FITTYP 6) tire property file, in SI units
// (N, m, s, rad) and in the file's ISO-W (TYDEX W) axes. Member names are the .tir keys.
// Only what the steady-state model uses is kept (no relaxation lengths, vertical
// stiffness or gyroscopic terms: the vehicle model owns those).
// The defaults are the MF-Tyre defaults for a key that is absent: scaling factors 1,
// Magic Formula coefficients 0; an absent operating limit does not clamp (the model's
// own bound |alpha| <= 1.56 rad still holds). See docs/model-pac2002.md.
#include <limits>

#include "hil/model/tire_model.hpp"

namespace hil::model {

struct Pac2002Parameters {
  // [MODEL]
  TireSide TYRESIDE = TireSide::kLeft;  // MF-Tyre's default when the key is absent
  double VXLOW = 1.0;    // speed below which Fy, Mz, My fade out [m/s]
  double LONGVL = 16.7;  // measurement speed, reference for QSY3/QSY4 [m/s]
  // [DIMENSION]
  double UNLOADED_RADIUS = 0.0;
  double WIDTH = 0.0;
  double ASPECT_RATIO = 0.0;
  double RIM_RADIUS = 0.0;
  double RIM_WIDTH = 0.0;
  // [VERTICAL]
  double FNOMIN = 0.0;
  // [LONG_SLIP_RANGE], [SLIP_ANGLE_RANGE], [INCLINATION_ANGLE_RANGE], [VERTICAL_FORCE_RANGE]
  static constexpr double kNoLimit = std::numeric_limits<double>::infinity();
  double KPUMIN = -kNoLimit;
  double KPUMAX = kNoLimit;
  double ALPMIN = -kNoLimit;
  double ALPMAX = kNoLimit;
  double CAMMIN = -kNoLimit;
  double CAMMAX = kNoLimit;
  double FZMIN = 0.0;  // below FZMIN the forces scale down linearly to zero at Fz = 0
  double FZMAX = kNoLimit;
  // [SCALING_COEFFICIENTS]
  double LFZO = 1.0, LCX = 1.0, LMUX = 1.0, LEX = 1.0, LKX = 1.0, LHX = 1.0, LVX = 1.0;
  double LGAX = 1.0, LCY = 1.0, LMUY = 1.0, LEY = 1.0, LKY = 1.0, LHY = 1.0, LVY = 1.0;
  double LGAY = 1.0, LTR = 1.0, LRES = 1.0, LGAZ = 1.0, LXAL = 1.0, LYKA = 1.0, LVYKA = 1.0;
  double LS = 1.0, LMX = 1.0, LVMX = 1.0, LMY = 1.0;
  // [LONGITUDINAL_COEFFICIENTS]
  double PCX1 = 0.0, PDX1 = 0.0, PDX2 = 0.0, PDX3 = 0.0;
  double PEX1 = 0.0, PEX2 = 0.0, PEX3 = 0.0, PEX4 = 0.0;
  double PKX1 = 0.0, PKX2 = 0.0, PKX3 = 0.0;
  double PHX1 = 0.0, PHX2 = 0.0, PVX1 = 0.0, PVX2 = 0.0;
  double RBX1 = 0.0, RBX2 = 0.0, RCX1 = 0.0, REX1 = 0.0, REX2 = 0.0, RHX1 = 0.0;
  // [OVERTURNING_COEFFICIENTS]
  double QSX1 = 0.0, QSX2 = 0.0, QSX3 = 0.0;
  // [LATERAL_COEFFICIENTS]
  double PCY1 = 0.0, PDY1 = 0.0, PDY2 = 0.0, PDY3 = 0.0;
  double PEY1 = 0.0, PEY2 = 0.0, PEY3 = 0.0, PEY4 = 0.0;
  double PKY1 = 0.0, PKY2 = 0.0, PKY3 = 0.0;
  double PHY1 = 0.0, PHY2 = 0.0, PHY3 = 0.0;
  double PVY1 = 0.0, PVY2 = 0.0, PVY3 = 0.0, PVY4 = 0.0;
  double RBY1 = 0.0, RBY2 = 0.0, RBY3 = 0.0, RCY1 = 0.0, REY1 = 0.0, REY2 = 0.0;
  double RHY1 = 0.0, RHY2 = 0.0;
  double RVY1 = 0.0, RVY2 = 0.0, RVY3 = 0.0, RVY4 = 0.0, RVY5 = 0.0, RVY6 = 0.0;
  // [ROLLING_COEFFICIENTS]
  double QSY1 = 0.0, QSY2 = 0.0, QSY3 = 0.0, QSY4 = 0.0;
  // [ALIGNING_COEFFICIENTS]
  double QBZ1 = 0.0, QBZ2 = 0.0, QBZ3 = 0.0, QBZ4 = 0.0, QBZ5 = 0.0, QBZ9 = 0.0, QBZ10 = 0.0;
  double QCZ1 = 0.0;
  double QDZ1 = 0.0, QDZ2 = 0.0, QDZ3 = 0.0, QDZ4 = 0.0;
  double QDZ6 = 0.0, QDZ7 = 0.0, QDZ8 = 0.0, QDZ9 = 0.0;
  double QEZ1 = 0.0, QEZ2 = 0.0, QEZ3 = 0.0, QEZ4 = 0.0, QEZ5 = 0.0;
  double QHZ1 = 0.0, QHZ2 = 0.0, QHZ3 = 0.0, QHZ4 = 0.0;
  double SSZ1 = 0.0, SSZ2 = 0.0, SSZ3 = 0.0, SSZ4 = 0.0;
};

}  // namespace hil::model
