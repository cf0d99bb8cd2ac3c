#pragma once
// Private: the names hil.yaml uses for model inputs and outputs, with the
// physical dimension each carries and the range an output is expected to span
// (what the DBC signal must be able to hold).
#include <optional>
#include <span>
#include <string_view>

#include "hil/rt/sim_config.hpp"
#include "hil/rt/units.hpp"

namespace hil::rt {

struct InputInfo {
  InputTarget target;
  std::string_view name;
  Dimension dimension;
};

enum class Encoding : std::uint8_t {
  kSaturate,  // physical value, clamped by the codec at the signal's range
  kWrap,      // an integer count taken modulo the signal's raw range (counters)
};

// A measurement is what a sensor on the car would report: it may get bias,
// noise and delay. A diagnostic reports the simulator itself (state, counters,
// loop timing); its saturation is counted apart, as it says nothing of the car.
enum class OutputKind : std::uint8_t { kMeasurement, kDiagnostic };

struct OutputInfo {
  OutputSource source;
  std::string_view name;
  Dimension dimension;
  double expected_min_si;  // range the signal must hold (after unit conversion)
  double expected_max_si;
  Encoding encoding;
  OutputKind kind;
};

std::span<const InputInfo> input_catalog();
std::span<const OutputInfo> output_catalog();
const InputInfo* find_input(std::string_view name);
const OutputInfo* find_output(std::string_view name);
const InputInfo& info(InputTarget target);
const OutputInfo& info(OutputSource source);

}  // namespace hil::rt
