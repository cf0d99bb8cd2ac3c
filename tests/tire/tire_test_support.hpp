#pragma once
// Shared by the tire tests: where the repository's tire files are, and a small
// coefficient set whose Magic Formula values can be worked out by hand.
#include <filesystem>
#include <string>

#include "hil/model/pac2002.hpp"
#include "hil/model/tir_file.hpp"

namespace hil::model::test {

inline std::filesystem::path source_dir() { return HIL_TEST_SOURCE_DIR; }
inline std::filesystem::path rimac_tir() {
  return source_dir() / "config/tires/ctu_rimac_275_35R20.tir";
}
inline std::filesystem::path test_tir(const std::string& name) {
  return source_dir() / "tests/data/tires" / name;
}

// FNOMIN 4000 N, R0 0.3 m; only the coefficients named here are non-zero, so each
// force is one Magic Formula with a few shifts (values worked in test_pac2002_hand.cpp).
inline std::string minimal_tir_text(const std::string& extra_lines = "") {
  return R"([MDI_HEADER]
FILE_TYPE = 'tir'
[UNITS]
LENGTH = 'meter'
FORCE = 'newton'
ANGLE = 'radians'
MASS = 'kg'
TIME = 'second'
[MODEL]
FITTYP = 6
USE_MODE = 4
VXLOW = 1
LONGVL = 16.7
[DIMENSION]
UNLOADED_RADIUS = 0.3
[VERTICAL]
FNOMIN = 4000
[LONGITUDINAL_COEFFICIENTS]
PCX1 = 1.5
PDX1 = 1.0
PDX2 = -0.1
PEX1 = 0.5
PKX1 = 20
PKX3 = 0.2
[OVERTURNING_COEFFICIENTS]
QSX3 = 0.1
[LATERAL_COEFFICIENTS]
PCY1 = 1.3
PDY1 = 0.9
PDY3 = 5.0
PEY1 = -0.5
PKY1 = -15
PKY2 = 2
PKY3 = 0.5
PHY1 = 0.002
PVY1 = 0.01
PVY3 = 0.1
[ROLLING_COEFFICIENTS]
QSY1 = 0.01
[ALIGNING_COEFFICIENTS]
QBZ1 = 10
QCZ1 = 1.2
QDZ1 = 0.1
QEZ1 = -1.0
QBZ9 = 5
QDZ6 = 0.005
)" + extra_lines;
}

inline Pac2002Parameters minimal_parameters(const std::string& extra_lines = "") {
  return parse_tir_text(minimal_tir_text(extra_lines), "minimal.tir").parameters;
}

}  // namespace hil::model::test
