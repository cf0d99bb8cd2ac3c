#include <iostream>

#include "hil/model/pac2002.hpp"
#include "hil/model/tir_file.hpp"
#include "hil/model/tire_factory.hpp"

namespace hil::model {

std::unique_ptr<TireModel> load_tir_file(const std::filesystem::path& tir_file,
                                         std::vector<std::string>* warnings) {
  TirFile file = read_tir_file(tir_file);
  if (warnings != nullptr) {
    warnings->insert(warnings->end(), file.warnings.begin(), file.warnings.end());
  } else {
    for (const std::string& w : file.warnings) std::clog << "warning: " << w << '\n';
  }
  return std::make_unique<Pac2002Tire>(file.parameters, "pac2002:" + tir_file.stem().string());
}

}  // namespace hil::model
