#pragma once
#include <stdexcept>
#include <string>

namespace hil::model {

// A vehicle YAML or tire file that cannot be used. what() names the file, the
// line (where known) and the key, e.g. "vehicle.yaml:12: key 'mass_kg': expected a positive number".
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace hil::model
