#pragma once
// Private: typed reading of one mapping of a YAML config file with errors that
// name the file, the line and the key ("vehicle.yaml:12: key 'body.mass_kg': ...").
// Unknown keys are errors too (typos must not silently fall back to defaults).
// Load time only.
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <filesystem>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace hil::model::detail {

enum class Range { kAny, kPositive, kNonNegative };

class YamlSection {
 public:
  // node must be a mapping; path is the key path shown in errors ("" for the root).
  YamlSection(const YAML::Node& node, std::filesystem::path file, std::string path);

  bool has(const std::string& key) const;
  double number(const std::string& key, Range range = Range::kAny);
  double number_or(const std::string& key, double fallback, Range range = Range::kAny);
  std::string text(const std::string& key);
  std::vector<std::string> text_list(const std::string& key);
  Eigen::Vector3d vector3_or(const std::string& key, const Eigen::Vector3d& fallback);
  // 3 numbers (diagonal) or 3 rows of 3 numbers.
  Eigen::Matrix3d matrix3(const std::string& key);
  YamlSection section(const std::string& key);
  const YAML::Node& node() const { return node_; }
  // Marks key as read by someone else (e.g. the tire factory).
  void accept(const std::string& key) { used_.insert(key); }
  // Throws for any key that was not read.
  void reject_unknown_keys() const;

  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

 private:
  YAML::Node child(const std::string& key);
  [[noreturn]] void fail_at(const YAML::Node& at, const std::string& key,
                            const std::string& message) const;
  std::string full_key(const std::string& key) const;

  YAML::Node node_;
  std::filesystem::path file_;
  std::string path_;
  std::set<std::string> used_;
};

}  // namespace hil::model::detail
