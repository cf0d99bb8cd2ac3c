// libFuzzer target: any byte string given to the .tir reader either parses into a
// tire whose forces are finite, or fails with ConfigError. Nothing else (no crash,
// hang, other exception, NaN force) is acceptable.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "hil/model/config_error.hpp"
#include "hil/model/pac2002.hpp"
#include "hil/model/tir_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hil::model;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const Pac2002Tire tire(parse_tir_text(text, "fuzz.tir").parameters);
    const double Fz0 = tire.parameters().FNOMIN;
    for (double kappa : {-2.0, 0.0, 0.1}) {
      for (double Fz : {0.01 * Fz0, Fz0, 3.0 * Fz0}) {
        TireInput in;
        in.Fz_N = Fz;
        in.alpha_rad = 0.05;
        in.kappa = kappa;
        in.gamma_rad = 0.05;
        in.Vx_mps = 10.0;
        const TireForces f = tire.evaluate(in);
        if (!std::isfinite(f.Fx_N) || !std::isfinite(f.Fy_N) || !std::isfinite(f.Mz_Nm) ||
            !std::isfinite(f.Mx_Nm) || !std::isfinite(f.My_Nm)) {
          std::abort();
        }
      }
    }
  } catch (const ConfigError&) {
    // the expected answer to a malformed file
  }
  return 0;
}
