#pragma once
#include <stdexcept>

namespace hil::rt {

// A hil.yaml that cannot be used. what() reads "file:line: what is wrong".
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace hil::rt
