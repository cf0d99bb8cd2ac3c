#pragma once
// Private: reads the `powertrain:` section of a vehicle file, the same keys for the
// twin-track and the 7-DOF model (config/vehicles/ctu_twintrack.yaml documents them).
#include "hil/model/powertrain.hpp"
#include "yaml_section.hpp"

namespace hil::model::detail {

// Throws ConfigError naming the file, line and key.
PowertrainParams read_powertrain_section(YamlSection s);

}  // namespace hil::model::detail
