#include "hil/model/tire_factory.hpp"

#include <yaml-cpp/yaml.h>

#include "hil/model/simplified_pacejka.hpp"
#include "tire_section.hpp"
#include "yaml_section.hpp"

namespace hil::model {
namespace detail {
namespace {

MagicFormulaCoefficients read_coefficients(YamlSection& tire, const std::string& key) {
  YamlSection s = tire.section(key);
  MagicFormulaCoefficients c;
  c.B = s.number("B");
  if (c.B == 0.0) s.fail("B", "expected a non-zero stiffness factor");
  c.C = s.number("C", Range::kPositive);
  c.D = s.number("D", Range::kPositive);
  c.E = s.number("E");
  if (c.E > 1.0) s.fail("E", "expected E <= 1 (the Magic Formula is not monotone above)");
  s.reject_unknown_keys();
  return c;
}

std::unique_ptr<TireModel> load_simplified(YamlSection& tire) {
  SimplifiedPacejkaParams p;
  p.nominal_load_N = tire.number("nominal_load_N", Range::kPositive);
  p.Fx = read_coefficients(tire, "Fx");
  p.Fy = read_coefficients(tire, "Fy");
  p.Mz = read_coefficients(tire, "Mz");
  tire.reject_unknown_keys();
  return std::make_unique<SimplifiedPacejka>(p);
}

}  // namespace

std::unique_ptr<TireModel> load_tire_section(const YAML::Node& tire_node,
                                             const std::filesystem::path& yaml_file,
                                             const std::string& key_path) {
  YamlSection tire(tire_node, yaml_file, key_path);
  const std::string type = tire.text("type");
  if (type == "simplified") return load_simplified(tire);
  if (type == "pac2002") {
    const std::filesystem::path file = tire.text("file");
    tire.reject_unknown_keys();
    return load_tir_file(file.is_absolute() ? file : yaml_file.parent_path() / file);
  }
  tire.fail("type", "expected 'simplified' or 'pac2002', found '" + type + "'");
}

}  // namespace detail

std::unique_ptr<TireModel> load_tire_model(const YAML::Node& tire_node,
                                           const std::filesystem::path& yaml_file) {
  return detail::load_tire_section(tire_node, yaml_file, "tire");
}

}  // namespace hil::model
