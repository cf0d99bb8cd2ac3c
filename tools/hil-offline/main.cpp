// hil-offline: runs a vehicle model (twin-track or 7-DOF) through a driver scenario faster than
// real time and writes a CSV log. The same model and manoeuvre code as the real-time loop.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <exception>
#include <string>

#include "csv_log.hpp"
#include "hil/model/config_error.hpp"
#include "hil/model/manoeuvre.hpp"
#include "hil/model/vehicle_factory.hpp"

namespace {

constexpr int kExitConfig = 2;
constexpr int kExitRejected = 3;
constexpr int kExitOutput = 4;

constexpr const char* kDescription =
    R"(hil-offline - run a vehicle model through a driver scenario, faster than real time.

Loads the vehicle (model: twin_track or seven_dof) and the scenario, starts the vehicle
straight ahead at the scenario's initial_speed_mps, and steps the model at the loop period
for the scenario's duration (or --duration). Each tick the scenario's driver computes the
per-wheel steering, drive and brake torque from the time and the measured speed over ground
and yaw rate, exactly as in the real-time simulator; the model then advances one period.

CSV (--out): one header line, then one row per logged tick (the state at time_s and the
inputs applied from time_s on). Columns, SI units, body axes x forward, y left, z up:
  time_s
  steer_rad_W, drive_cmd_Nm_W, brake_cmd_Nm_W         driver commands per wheel
  x_m, y_m, roll_rad, pitch_rad, yaw_rad               pose in earth axes
  vx_mps, vy_mps, vz_mps                               velocity of the CG, body axes
  roll_rate_radps, pitch_rate_radps, yaw_rate_radps    angular rates, body axes
  speed_mps                                            speed over ground
  imu_fx_mps2, imu_fy_mps2, imu_fz_mps2                accelerometer (specific force,
                                                       includes gravity: +9.81 on z at rest)
  omega_radps_W, wheel_speed_mps_W                     wheel spin and omega * rolling radius
  kappa_W, alpha_rad_W                                 slip ratio and slip angle (ISO-W)
  Fz_N_W, Fx_N_W, Fy_N_W, Mz_Nm_W                      tire load and forces, wheel axes
  drive_Nm_W, brake_Nm_W                               applied drive torque (after limits),
                                                       applied brake torque (signed)
with W one of fl, fr, rl, rr.

At the end a summary goes to stderr: time simulated, wall and CPU time of the run, wall time
of the model and driver alone (without the CSV output) and the real-time factor it gives
(simulated time / that wall time), and the count of steps the model rejected.)";

constexpr const char* kFooter = R"(EXIT STATUS
  0  run complete
  1  bad command line
  2  the vehicle or scenario file is unusable (the message names file, line and key)
  3  the model rejected steps (non-finite input or state); the CSV is not trustworthy
  4  the CSV could not be written

EXAMPLES
  hil-offline --vehicle config/vehicles/seven_dof.yaml \
              --scenario config/scenarios/sine_with_dwell.yaml --out swd.csv
  hil-offline --vehicle config/vehicles/ctu_twintrack.yaml \
              --scenario config/scenarios/launch.yaml --period-us 500 --duration 4

Scenario keys are documented in config/scenarios/README.md, the 7-DOF model in
docs/model-7dof.md.)";

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{kDescription, "hil-offline"};
  app.footer(kFooter);
  std::string vehicle_file;
  std::string scenario_file;
  std::string out_file;
  int period_us = 1000;
  double duration_s = 0.0;
  int log_every = 1;
  app.add_option("--vehicle", vehicle_file, "Vehicle YAML file (config/vehicles/*.yaml)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--scenario", scenario_file, "Scenario YAML file (config/scenarios/*.yaml)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--period-us", period_us, "Loop period in microseconds (default 1000)")
      ->check(CLI::Range(10, 100000));
  app.add_option("--duration", duration_s,
                 "Seconds to simulate (default: the scenario's duration_s)")
      ->check(CLI::PositiveNumber);
  app.add_option("--out", out_file, "CSV file to write ('-' for stdout; default: none)");
  app.add_option("--log-every", log_every, "Write every Nth tick to the CSV (default 1)")
      ->check(CLI::Range(1, 1000000));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;  // --help is a ParseError with status 0
  }

  try {
    const auto model = hil::model::load_vehicle_model(vehicle_file);
    hil::model::Manoeuvre driver(hil::model::load_scenario(scenario_file));
    const double period_s = period_us * 1e-6;
    const double seconds = duration_s > 0 ? duration_s : driver.duration_s();
    const auto ticks = static_cast<long>(std::llround(seconds / period_s));
    model->reset(hil::model::InitialCondition{driver.initial_speed_mps(), 0.0});

    std::unique_ptr<hil::offline::CsvLog> log;
    if (!out_file.empty()) log = std::make_unique<hil::offline::CsvLog>(out_file);

    using Clock = std::chrono::steady_clock;
    const auto run_start = Clock::now();
    const std::clock_t cpu_start = std::clock();
    Clock::duration compute{};  // driver and model only, without the CSV output
    hil::model::VehicleInputs inputs;
    for (long k = 0; k <= ticks; ++k) {
      const hil::model::VehicleOutputs& o = model->outputs();
      const auto t0 = Clock::now();
      // The driver sees the tick's time (k * period, exact) and the model's sensors.
      inputs = driver.inputs(static_cast<double>(k) * period_s,
                             {o.speed_over_ground_mps, o.angular_rate_body_radps.z()});
      const auto t1 = Clock::now();
      if (log && k % log_every == 0) log->write(inputs, o);
      if (k == ticks) {
        compute += t1 - t0;
        break;
      }
      const auto t2 = Clock::now();
      model->step(inputs, period_s);
      compute += (t1 - t0) + (Clock::now() - t2);
    }
    if (log) log->close();

    const double total_s = std::chrono::duration<double>(Clock::now() - run_start).count();
    const double cpu_s = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    const double compute_s = std::chrono::duration<double>(compute).count();
    const double simulated_s = static_cast<double>(ticks) * period_s;
    std::fprintf(stderr,
                 "hil-offline: %s, scenario %s: simulated %.3f s (%ld steps of %d us) in %.4f s "
                 "wall (%.4f s CPU); model and driver %.4f s wall, real-time factor %.0f; "
                 "rejected steps %llu\n",
                 std::string(model->name()).c_str(), driver.spec().name.c_str(), simulated_s, ticks,
                 period_us, total_s, cpu_s, compute_s,
                 compute_s > 0 ? simulated_s / compute_s : 0.0,
                 static_cast<unsigned long long>(model->rejected_steps()));
    return model->rejected_steps() == 0 ? 0 : kExitRejected;
  } catch (const hil::model::ConfigError& e) {
    std::fprintf(stderr, "hil-offline: %s\n", e.what());
    return kExitConfig;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hil-offline: %s\n", e.what());
    return kExitOutput;
  }
}
