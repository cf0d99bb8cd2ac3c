#pragma once
// Private: reads keys of the 7-DOF vehicle file and of scenario files with errors that name the
// file, the line and the key ("seven_dof.yaml:12: key 'tire.lateral.B': expected a number").
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "hil/model/config_error.hpp"
#include "hil/model/vehicle_model.hpp"

namespace hil::model {

// Loads a YAML file; ConfigError with file and line when it cannot be read or parsed.
YAML::Node load_yaml_file(const std::filesystem::path& file);

// One YAML mapping and where it sits (file and dotted key path).
class ConfigMap {
 public:
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  // Throws unless node is a mapping; path is its dotted key path ("" for the root).
  ConfigMap(const YAML::Node& node, std::filesystem::path file, std::string path);

  bool has(const std::string& key) const;
  // A finite number within [lo, hi]; the first form requires the key.
  double number(const std::string& key, double lo = -kInf, double hi = kInf) const;
  double number_or(const std::string& key, double fallback, double lo = -kInf,
                   double hi = kInf) const;
  // A number > 0.
  double positive(const std::string& key) const;
  double positive_or(const std::string& key, double fallback) const;
  std::string text(const std::string& key) const;
  std::string text_or(const std::string& key, const std::string& fallback) const;
  // One of the given words.
  std::string choice(const std::string& key, std::initializer_list<const char*> words) const;
  bool flag_or(const std::string& key, bool fallback) const;
  ConfigMap map(const std::string& key) const;
  std::optional<ConfigMap> map_if_present(const std::string& key) const;
  // A mapping of wheel names (fl, fr, rl, rr, front, rear, all) to numbers; wheels not named
  // keep the fallback.
  PerWheel per_wheel(const std::string& key, double fallback, double lo = -kInf,
                     double hi = kInf) const;
  // A sequence of [t, value] pairs with strictly increasing t.
  std::vector<std::pair<double, double>> table(const std::string& key) const;
  // A sequence of exactly n numbers.
  std::vector<double> numbers(const std::string& key, std::size_t n) const;
  // Rejects keys not in the list (catches misspelt keys that would silently take a default).
  void allow_only(std::initializer_list<const char*> keys) const;

  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  [[noreturn]] void fail_at(const YAML::Node& where, const std::string& key,
                            const std::string& what) const;
  std::string key_path(const std::string& key) const;
  const YAML::Node& node() const { return node_; }
  const std::filesystem::path& file() const { return file_; }

 private:
  YAML::Node value(const std::string& key) const;
  double to_number(const YAML::Node& n, const std::string& key, double lo, double hi) const;

  YAML::Node node_;
  std::filesystem::path file_;
  std::string path_;
};

}  // namespace hil::model
