// hil-tire: evaluate a tire model (.tir file or a vehicle YAML's tire) at operating
// points or over sweeps, print CSV, or draw the characteristic curves as PNG.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "characteristic_curves.hpp"
#include "hil/model/config_error.hpp"
#include "hil/model/mirrored_tire.hpp"
#include "plot_runner.hpp"
#include "tire_source.hpp"
#include "tire_table.hpp"
#include "value_list.hpp"

namespace {

using hil::tools::OperatingPoint;

constexpr int kExitBadFile = 1;
constexpr int kExitUsage = 2;
constexpr int kExitPlot = 3;

constexpr const char* kDescription =
    R"(hil-tire - evaluate a tire model at operating points, print CSV, draw curves

SYNOPSIS
  hil-tire (--tir FILE.tir | --vehicle FILE.yaml [--tire-key KEY])
           [--fz LIST] [--kappa LIST] [--alpha-deg LIST] [--gamma-deg LIST] [--vx LIST]
           [--road-friction MU] [--side left|right] [-o OUT.csv] [--plot OUT.png] [-q]

DESCRIPTION
  Loads a PAC2002 / MF-Tyre 5.2 tire property file (.tir), or the tire of a hil-sim
  vehicle file (its `tire:` mapping: simplified Pacejka or PAC2002), and evaluates the
  steady-state forces and moments at every combination of the given loads, slip
  ratios, slip angles, inclination angles and speeds (the Cartesian product; the
  slip ratio varies fastest, then alpha, Vx, gamma, Fz). One CSV line per point:

    Fz,kappa,alpha_deg,gamma_deg,Vx,Fx,Fy,Mz,Mx,My

  With --plot, draws instead the characteristic curves (Fx vs kappa, Fy and Mz vs
  alpha at several loads; combined-slip Fx and Fy; Fy vs Fx) into a PNG, using
  hil-tire-plot.py (installed next to hil-tire; needs python3-matplotlib).

  Use it to check a tire file before driving on it: the peak friction, the slip
  stiffness (slope at zero slip), the sign of Fy and Mz, and what happens at the
  file's limits (inputs outside KPUMIN..KPUMAX, ALPMIN..ALPMAX, CAMMIN..CAMMAX,
  FZMIN..FZMAX are clamped, as in the simulator).

CONVENTIONS
  ISO-W (TYDEX W) contact-patch axes: x forward along the wheel heading, y left,
  z up; SI units (N, Nm, m/s), angles in degrees on the command line and in the CSV.
  kappa > 0 when driving. alpha_deg > 0 when the wheel moves to the left of its
  heading (Vy > 0, ISO 8855), so a restoring tire gives Fy < 0 and Mz > 0 there, as
  in MF-Tyre and MFeval. (The simulator's TireInput uses the opposite slip-angle sign;
  the tool converts at one place.) gamma_deg > 0 leans the top of the wheel to the
  right (rotation about +x). My < 0 resists forward rolling.

MOUNTING SIDE
  A .tir file describes a tire on the side named by its TYRESIDE (LEFT when absent).
  --side left|right evaluates the tire as mounted on that side of the car, as the
  simulator does: on the other side its characteristics are mirrored (alpha and gamma
  change sign on the way in, Fy, Mz and Mx on the way out).

LISTS
  Every LIST is a number, a sweep START:STOP:COUNT (COUNT points, both ends
  included), or a comma-separated mix: --kappa -0.3:0.3:61 --fz 2000,4000,6000.)";

constexpr const char* kFooter = R"(EXAMPLES
  Fx over slip at three loads:
    hil-tire --tir config/tires/ctu_rimac_275_35R20.tir --fz 2000,4100,6000 \
             --kappa -0.3:0.3:61
  Fy and Mz over slip angle with 2 deg camber, on a wet road:
    hil-tire --tir tire.tir --alpha-deg -15:15:61 --gamma-deg 2 --road-friction 0.5
  The simplified tire of a vehicle file, one point:
    hil-tire --vehicle config/vehicles/ctu_twintrack.yaml --fz 4000 --kappa 0.1
  Characteristic curves:
    hil-tire --tir tire.tir --plot tire.png
  The same tire mounted on the right (mirrored if it is a LEFT tire):
    hil-tire --tir tire.tir --side right --plot tire_right.png

EXIT STATUS
  0 success; 1 the tire or vehicle file cannot be used (the message names file, line
  and key); 2 bad command line; 3 the plot could not be drawn.

NOTES
  The .tir reader's notes (absent keys and the defaults taken, skipped sections,
  curvature factors above 1) go to stderr unless -q. Speeds below the file's
  VXLOW fade Fy, Mz and My to zero at standstill (steady-state slips; the twin-track
  model's slips come from relaxation states, so there Fy is not faded).)";

struct Options {
  std::string tir;
  std::string vehicle;
  std::string tire_key = "tire";
  std::string fz;
  std::string kappa = "0";
  std::string alpha_deg = "0";
  std::string gamma_deg = "0";
  std::string vx = "20";
  double road_friction = 1.0;
  std::string side;
  std::string output;
  std::string plot;
  bool quiet = false;
};

std::vector<double> list_or_throw(const std::string& option, const std::string& spec) {
  try {
    return hil::tools::parse_value_list(spec);
  } catch (const std::invalid_argument& e) {
    throw CLI::ValidationError(option, e.what());
  }
}

// Load lists: explicit, else FNOMIN (points) or 0.5, 1, 1.5 FNOMIN (plot).
std::vector<double> loads(const Options& o, const hil::tools::LoadedTire& tire, bool for_plot) {
  if (!o.fz.empty()) return list_or_throw("--fz", o.fz);
  if (!tire.nominal_load_N) {
    if (for_plot) return {2000.0, 4000.0, 6000.0};
    throw CLI::ValidationError("--fz", "needed for a simplified tire (it has no FNOMIN)");
  }
  const double Fz0 = *tire.nominal_load_N;
  if (for_plot) return {0.5 * Fz0, Fz0, 1.5 * Fz0};
  return {Fz0};
}

void write_points(std::FILE* out, const Options& o, const hil::tools::LoadedTire& tire) {
  const std::vector<double> Fz = loads(o, tire, false);
  const std::vector<double> kappa = list_or_throw("--kappa", o.kappa);
  const std::vector<double> alpha = list_or_throw("--alpha-deg", o.alpha_deg);
  const std::vector<double> gamma = list_or_throw("--gamma-deg", o.gamma_deg);
  const std::vector<double> vx = list_or_throw("--vx", o.vx);
  std::fprintf(out, "%s\n", hil::tools::kCsvHeader);
  for (double f : Fz) {
    for (double g : gamma) {
      for (double v : vx) {
        for (double a : alpha) {
          for (double k : kappa) {
            const OperatingPoint point{f, k, a, g, v};
            hil::tools::write_csv_row(
                out, point,
                tire.model->evaluate(hil::tools::to_tire_input(point, o.road_friction)));
          }
        }
      }
    }
  }
}

int plot(const Options& o, const hil::tools::LoadedTire& tire) {
  hil::tools::CurveSettings settings;
  settings.loads_N = loads(o, tire, true);
  settings.gamma_deg = list_or_throw("--gamma-deg", o.gamma_deg).front();
  settings.Vx_mps = list_or_throw("--vx", o.vx).front();
  settings.road_friction = o.road_friction;
  // Honours TMPDIR, like mktemp(1).
  const std::string dir = std::filesystem::temp_directory_path().string();
  std::string csv_template = dir + "/hil-tire-XXXXXX.csv";
  char* csv_name = csv_template.data();
  const int fd = mkstemps(csv_name, 4);
  if (fd < 0) {
    std::cerr << "hil-tire: cannot create a temporary file in " << dir << "\n";
    return kExitPlot;
  }
  std::FILE* csv = fdopen(fd, "w");
  if (csv == nullptr) {
    close(fd);
    std::remove(csv_name);
    std::cerr << "hil-tire: cannot open the temporary file " << csv_name << '\n';
    return kExitPlot;
  }
  hil::tools::write_characteristic_curves(csv, *tire.model, settings);
  const bool written = std::fflush(csv) == 0 && !std::ferror(csv);
  std::fclose(csv);
  std::string error = written ? "" : "cannot write the temporary curve file";
  if (error.empty()) {
    char conditions[96];
    std::snprintf(conditions, sizeof conditions, "  (gamma %g deg, Vx %g m/s, road friction %g)",
                  settings.gamma_deg, settings.Vx_mps, settings.road_friction);
    const std::string title = std::string(tire.model->name()) + conditions;
    error = hil::tools::run_plot_script(hil::tools::plot_script_path(), csv_name, o.plot, title);
  }
  std::remove(csv_name);
  if (!error.empty()) {
    std::cerr << "hil-tire: --plot " << o.plot << ": " << error << '\n';
    return kExitPlot;
  }
  return 0;
}

int run(const Options& o) {
  hil::tools::LoadedTire tire = o.tir.empty() ? hil::tools::load_vehicle_tire(o.vehicle, o.tire_key)
                                              : hil::tools::load_tir_tire(o.tir);
  if (!o.side.empty()) {
    const auto side = o.side == "left" ? hil::model::TireSide::kLeft : hil::model::TireSide::kRight;
    tire.model = hil::model::mount_on_side(std::move(tire.model), side);
  }
  if (!o.quiet) {
    for (const std::string& note : tire.notes) std::cerr << "hil-tire: note: " << note << '\n';
  }
  if (!o.plot.empty()) return plot(o, tire);
  std::FILE* out = stdout;
  if (!o.output.empty()) {
    out = std::fopen(o.output.c_str(), "w");
    if (out == nullptr) {
      std::cerr << "hil-tire: cannot write " << o.output << '\n';
      return kExitUsage;
    }
  }
  write_points(out, o, tire);
  const bool ok = std::fflush(out) == 0 && !std::ferror(out);
  if (out != stdout) std::fclose(out);
  if (!ok) {
    std::cerr << "hil-tire: write error\n";
    return kExitUsage;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app(kDescription, "hil-tire");
  app.footer(kFooter);
  app.get_formatter()->column_width(34);
  Options o;
  auto* tir = app.add_option("-t,--tir", o.tir, "PAC2002 / MF-Tyre 5.2 tire property file")
                  ->check(CLI::ExistingFile)
                  ->type_name("FILE");
  auto* vehicle =
      app.add_option("--vehicle", o.vehicle, "hil-sim vehicle YAML file; its tire is used")
          ->check(CLI::ExistingFile)
          ->type_name("FILE");
  tir->excludes(vehicle);
  app.add_option("--tire-key", o.tire_key,
                 "with --vehicle: the tire mapping to use (default tire; e.g. tire_rear)")
      ->needs(vehicle)
      ->type_name("KEY");
  app.add_option("--fz", o.fz, "vertical loads [N] (default: FNOMIN of a PAC2002 tire)")
      ->type_name("LIST");
  app.add_option("--kappa", o.kappa, "longitudinal slip ratios [-] (default 0)")->type_name("LIST");
  app.add_option("--alpha-deg", o.alpha_deg, "slip angles, ISO-W sign [deg] (default 0)")
      ->type_name("LIST");
  app.add_option("--gamma-deg", o.gamma_deg, "inclination angles [deg] (default 0)")
      ->type_name("LIST");
  app.add_option("--vx", o.vx, "wheel centre speeds [m/s] (default 20)")->type_name("LIST");
  app.add_option("--road-friction", o.road_friction,
                 "road friction scale, 1 = the tire's own mu (default 1)")
      ->check(CLI::Range(0.0, 10.0))
      ->type_name("MU");
  app.add_option("--side", o.side, "evaluate as mounted on this side of the car (default: the file's)")
      ->check(CLI::IsMember({"left", "right"}))
      ->type_name("SIDE");
  app.add_option("-o,--output", o.output, "write the CSV to this file instead of stdout")
      ->type_name("FILE");
  app.add_option("--plot", o.plot, "draw the characteristic curves into this PNG instead")
      ->type_name("PNG");
  app.add_flag("-q,--quiet", o.quiet, "do not print the .tir reader's notes");
  try {
    app.parse(argc, argv);
    if (o.tir.empty() && o.vehicle.empty()) {
      throw CLI::RequiredError("one of --tir or --vehicle");
    }
    return run(o);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitUsage;
  } catch (const hil::model::ConfigError& e) {
    std::cerr << "hil-tire: " << e.what() << '\n';
    return kExitBadFile;
  }
}
