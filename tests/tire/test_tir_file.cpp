// The .tir reader: the four sample files, absent keys, units, malformed files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "hil/model/config_error.hpp"
#include "hil/model/tire_factory.hpp"
#include "tire_test_support.hpp"

namespace hil::model::test {
namespace {

bool has_warning(const TirFile& f, const std::string& part) {
  return std::any_of(f.warnings.begin(), f.warnings.end(),
                     [&](const std::string& w) { return w.find(part) != std::string::npos; });
}

// The ConfigError message of parsing `text`, or "" if it parsed.
std::string error_of(const std::string& text) {
  try {
    parse_tir_text(text, "bad.tir");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(TirFile, RimacFileReadsTheValuesWrittenInIt) {
  const TirFile f = read_tir_file(rimac_tir());
  const Pac2002Parameters& p = f.parameters;
  EXPECT_EQ(p.FNOMIN, 4100.0);
  EXPECT_EQ(p.UNLOADED_RADIUS, 0.35);
  EXPECT_EQ(p.PKY1, -13.06);
  EXPECT_EQ(p.PHX2, 8.5e-5);
  EXPECT_EQ(p.QBZ10, 0.0);
  EXPECT_EQ(p.RVY6, -50.0);
  EXPECT_EQ(p.LRES, 0.0);
  EXPECT_EQ(p.FZMAX, 8610.0);
  EXPECT_EQ(p.ALPMIN, -1.5708);
  EXPECT_EQ(p.VXLOW, 1.0);
  EXPECT_EQ(p.LONGVL, 16.5);
  EXPECT_TRUE(f.warnings.empty()) << f.warnings.front();  // complete file, nothing skipped
}

TEST(TirFile, AllSampleFilesParseAndGiveAUsableTire) {
  for (const auto& path : {rimac_tir(), test_tir("MagicFormula52_Parameters.tir"),
                           test_tir("mf_185_80R14.tir"), test_tir("UAZBUS_Pac02Tire.tir")}) {
    SCOPED_TRACE(path.string());
    std::vector<std::string> warnings;
    const auto tire = load_tir_file(path, &warnings);
    ASSERT_NE(tire, nullptr);
    TireInput drive;
    drive.Fz_N = 4000.0;
    drive.kappa = 0.05;
    drive.Vx_mps = 20.0;
    TireInput corner = drive;
    corner.kappa = 0.0;
    corner.alpha_rad = 0.05;
    const TireForces fx = tire->evaluate(drive);
    const TireForces fy = tire->evaluate(corner);
    EXPECT_GT(fx.Fx_N, 1000.0);  // driving slip pushes forward
    EXPECT_LT(fx.My_Nm, 0.0);    // rolling resistance opposes forward rotation (about +y)
    EXPECT_GT(fy.Fy_N, 1000.0);  // restoring side force in TireInput's convention
    EXPECT_LT(fy.Mz_Nm, 0.0);    // aligning: turns the wheel towards its velocity
  }
}

TEST(TirFile, SampleFilesNotes) {
  const TirFile uaz = read_tir_file(test_tir("UAZBUS_Pac02Tire.tir"));  // CRLF line ends
  EXPECT_EQ(uaz.parameters.LFZO, 1.449275362);
  EXPECT_TRUE(has_warning(uaz, "'REX1'")) << "REX1 = 1.644 > 1 must be reported";
  EXPECT_TRUE(has_warning(uaz, "FITTYP absent"));
  const TirFile mf52 = read_tir_file(test_tir("MagicFormula52_Parameters.tir"));
  EXPECT_TRUE(has_warning(mf52, "[SHAPE] skipped"));
  EXPECT_TRUE(has_warning(mf52, "USE_MODE 14"));
  EXPECT_EQ(mf52.parameters.FNOMIN, 9416.6);
}

TEST(TirFile, AbsentKeysTakeTheDefaultsAndAreReported) {
  std::string text = minimal_tir_text();
  text = replace(text, "PKX3 = 0.2\n", "");
  const TirFile f = parse_tir_text(text, "partial.tir");
  EXPECT_TRUE(has_warning(f, "key 'PKX3' absent: default 0 taken"));
  EXPECT_TRUE(has_warning(f, "key 'LMUY' absent: default 1 taken"));
  EXPECT_TRUE(has_warning(f, "key 'RVY6' absent"));
  EXPECT_FALSE(has_warning(f, "key 'PKX1'"));
  EXPECT_EQ(f.parameters.PKX3, 0.0);
  EXPECT_EQ(f.parameters.LMUY, 1.0);
  EXPECT_EQ(f.parameters.LKX, 1.0);
  // An absent limit does not clamp.
  EXPECT_TRUE(std::isinf(f.parameters.KPUMAX));
  EXPECT_EQ(f.parameters.FZMIN, 0.0);
}

TEST(TirFile, KeysAndSectionsAreCaseInsensitiveAndCommentsIgnored) {
  std::string text =
      replace(minimal_tir_text(), "PCX1 = 1.5", "pcx1=+1.25   $ shape, with comment");
  text = replace(text, "[LATERAL_COEFFICIENTS]", "[lateral_coefficients]  ! comment");
  const TirFile f = parse_tir_text(text, "case.tir");
  EXPECT_EQ(f.parameters.PCX1, 1.25);
  EXPECT_EQ(f.parameters.PDY1, 0.9);
}

TEST(TirFile, UnitsOtherThanSiAreConverted) {
  std::string text = replace(minimal_tir_text(), "LENGTH = 'meter'", "LENGTH = 'mm'");
  text = replace(text, "FORCE = 'newton'", "FORCE = 'kN'");
  text = replace(text, "ANGLE = 'radians'", "ANGLE = 'deg'");
  text = replace(text, "UNLOADED_RADIUS = 0.3", "UNLOADED_RADIUS = 300");
  text = replace(text, "FNOMIN = 4000", "FNOMIN = 4\nFZMAX = 8");
  text = replace(text, "VXLOW = 1", "VXLOW = 2000\n[SLIP_ANGLE_RANGE]\nALPMAX = 90");
  const Pac2002Parameters p = parse_tir_text(text, "units.tir").parameters;
  EXPECT_DOUBLE_EQ(p.UNLOADED_RADIUS, 0.3);
  EXPECT_DOUBLE_EQ(p.FNOMIN, 4000.0);
  EXPECT_DOUBLE_EQ(p.FZMAX, 8000.0);
  EXPECT_DOUBLE_EQ(p.VXLOW, 2.0);                  // mm/s -> m/s
  EXPECT_DOUBLE_EQ(p.ALPMAX, 1.5707963267948966);  // 90 deg
  EXPECT_DOUBLE_EQ(p.PKY1, -15.0);                 // coefficients are dimensionless
  EXPECT_NE(error_of(replace(minimal_tir_text(), "'meter'", "'furlong'"))
                .find("bad.tir:4: key 'LENGTH': unknown unit 'furlong'"),
            std::string::npos);
}

TEST(TirFile, MalformedFilesNameFileLineAndKey) {
  const std::string good = minimal_tir_text();
  // PCX1 is on line 19 of the minimal file.
  EXPECT_EQ(error_of(replace(good, "PCX1 = 1.5", "PCX1 = 1,5")),
            "bad.tir:19: key 'PCX1': expected a number, found '1,5'");
  EXPECT_EQ(error_of(replace(good, "PCX1 = 1.5", "PCX1 1.5")),
            "bad.tir:19: key 'PCX1': expected '=' between the key and its value");
  EXPECT_EQ(error_of(replace(good, "PCX1 = 1.5", "PCX1 = 'x'")),
            "bad.tir:19: key 'PCX1': expected a number, found the string 'x'");
  EXPECT_EQ(error_of(replace(good, "PDX1 = 1.0", "PCX1 = 1.0")),
            "bad.tir:20: key 'PCX1': given twice (first at line 19)");
  EXPECT_EQ(error_of(replace(good, "PCX1 = 1.5", "PCX1 = 1e999")),
            "bad.tir:19: key 'PCX1': expected a number, found '1e999'");
}

TEST(TirFile, TruncatedFilesFailAtTheCut) {
  const std::string good = minimal_tir_text();
  EXPECT_EQ(error_of(good.substr(0, good.find("PKX1 = 20") + 6)),
            "bad.tir:23: key 'PKX1': missing value after '='");
  EXPECT_EQ(error_of(good.substr(0, good.find("'meter'") + 4)),
            "bad.tir:4: key 'LENGTH': unterminated quoted string");
  EXPECT_EQ(error_of(good.substr(0, good.find("[LATERAL_COEFFICIENTS]") + 8)),
            "bad.tir:27: unterminated section header '[LATERAL'");
  // Cut before [VERTICAL]: FNOMIN never came.
  EXPECT_NE(
      error_of(good.substr(0, good.find("[VERTICAL]"))).find("key 'FNOMIN' (absent or default)"),
      std::string::npos);
}

TEST(TirFile, UnusableCoefficientsAreRejectedWithTheirLine) {
  const std::string good = minimal_tir_text();
  EXPECT_EQ(error_of(replace(good, "PKY1 = -15", "PKY1 = 15")).rfind("bad.tir:32: key 'PKY1': ", 0),
            0u);
  EXPECT_EQ(
      error_of(replace(good, "FNOMIN = 4000", "FNOMIN = 0")).rfind("bad.tir:17: key 'FNOMIN': ", 0),
      0u);
  EXPECT_EQ(
      error_of(replace(good, "FITTYP = 6", "FITTYP = 61")).rfind("bad.tir:10: key 'FITTYP': ", 0),
      0u);
  EXPECT_EQ(error_of(replace(good, "USE_MODE = 4", "USE_MODE = -4"))
                .rfind("bad.tir:11: key 'USE_MODE': ", 0),
            0u);
  EXPECT_EQ(error_of("PCX1 = 1\n"), "bad.tir:1: 'PCX1 = 1' before the first [SECTION]");
  EXPECT_EQ(error_of(replace(good, "FITTYP = 6", "PROPERTY_FILE_FORMAT = 'PAC89'"))
                .rfind("bad.tir:10: key 'PROPERTY_FILE_FORMAT': 'PAC89' is not a PAC2002", 0),
            0u);
}

TEST(TirFile, MissingFileIsAConfigError) {
  EXPECT_THROW(read_tir_file(source_dir() / "tests/data/tires/no_such.tir"), ConfigError);
  EXPECT_THROW(load_tir_file(source_dir() / "tests/data/tires/no_such.tir"), ConfigError);
  EXPECT_THROW(read_tir_file(source_dir() / "tests/data/tires"), ConfigError);  // a directory
}

TEST(TirFile, ReadingFromDiskEqualsParsingTheText) {
  const auto path = test_tir("mf_185_80R14.tir");
  const TirFile disk = read_tir_file(path);
  const TirFile text = parse_tir_text(read_text(path), path.string());
  EXPECT_EQ(disk.parameters.PDY1, text.parameters.PDY1);
  EXPECT_EQ(disk.warnings, text.warnings);
}

TEST(TirFile, TyreSideNamesTheSideTheTireWasMeasuredOn) {
  EXPECT_EQ(read_tir_file(rimac_tir()).parameters.TYRESIDE, TireSide::kLeft);
  EXPECT_EQ(minimal_parameters().TYRESIDE, TireSide::kLeft);  // absent: MF-Tyre's LEFT
  const auto side_of = [](const std::string& value) {
    std::string text = minimal_tir_text();
    text.replace(text.find("[MODEL]\n"), 8, "[MODEL]\nTYRESIDE = " + value + "\n");
    return parse_tir_text(text, "side.tir").parameters.TYRESIDE;
  };
  EXPECT_EQ(side_of("'RIGHT'"), TireSide::kRight);
  EXPECT_EQ(side_of("'right'"), TireSide::kRight);
  EXPECT_EQ(side_of("'SYMMETRIC'"), TireSide::kSymmetric);
  EXPECT_THROW(side_of("'MIDDLE'"), ConfigError);
  EXPECT_THROW(side_of("1"), ConfigError);
}

}  // namespace
}  // namespace hil::model::test
