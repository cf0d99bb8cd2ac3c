#include "yaml_section.hpp"

#include <cmath>

#include "hil/model/config_error.hpp"

namespace hil::model::detail {
namespace {

int line_of(const YAML::Node& node) { return node.Mark().line + 1; }

}  // namespace

YamlSection::YamlSection(const YAML::Node& node, std::filesystem::path file, std::string path)
    : node_(node), file_(std::move(file)), path_(std::move(path)) {
  if (!node_.IsMap()) {
    throw ConfigError(file_.string() + ":" + std::to_string(line_of(node_)) + ": " +
                      (path_.empty() ? std::string("the file") : "key '" + path_ + "'") +
                      ": expected a mapping of keys");
  }
}

std::string YamlSection::full_key(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void YamlSection::fail_at(const YAML::Node& at, const std::string& key,
                          const std::string& message) const {
  throw ConfigError(file_.string() + ":" + std::to_string(line_of(at)) + ": key '" + full_key(key) +
                    "': " + message);
}

void YamlSection::fail(const std::string& key, const std::string& message) const {
  const YAML::Node value = node_[key];
  fail_at(value ? value : node_, key, message);
}

bool YamlSection::has(const std::string& key) const { return static_cast<bool>(node_[key]); }

YAML::Node YamlSection::child(const std::string& key) {
  used_.insert(key);
  const YAML::Node value = node_[key];
  if (!value || value.IsNull()) fail_at(node_, key, "missing");
  return value;
}

double YamlSection::number(const std::string& key, Range range) {
  const YAML::Node value = child(key);
  double result = 0.0;
  try {
    if (!value.IsScalar()) throw YAML::Exception(value.Mark(), "not a scalar");
    result = value.as<double>();
  } catch (const YAML::Exception&) {
    fail_at(value, key, "expected a number");
  }
  if (!std::isfinite(result)) fail_at(value, key, "expected a finite number");
  if (range == Range::kPositive && !(result > 0.0))
    fail_at(value, key, "expected a positive number");
  if (range == Range::kNonNegative && !(result >= 0.0)) {
    fail_at(value, key, "expected a number >= 0");
  }
  return result;
}

double YamlSection::number_or(const std::string& key, double fallback, Range range) {
  if (!has(key)) {
    used_.insert(key);
    return fallback;
  }
  return number(key, range);
}

std::string YamlSection::text(const std::string& key) {
  const YAML::Node value = child(key);
  if (!value.IsScalar()) fail_at(value, key, "expected a text value");
  return value.as<std::string>();
}

std::vector<std::string> YamlSection::text_list(const std::string& key) {
  const YAML::Node value = child(key);
  if (!value.IsSequence()) fail_at(value, key, "expected a list");
  std::vector<std::string> out;
  for (const auto& item : value) {
    if (!item.IsScalar()) fail_at(item, key, "expected a list of names");
    out.push_back(item.as<std::string>());
  }
  return out;
}

Eigen::Vector3d YamlSection::vector3_or(const std::string& key, const Eigen::Vector3d& fallback) {
  if (!has(key)) {
    used_.insert(key);
    return fallback;
  }
  const YAML::Node value = child(key);
  if (!value.IsSequence() || value.size() != 3) fail_at(value, key, "expected [x, y, z]");
  Eigen::Vector3d out;
  for (std::size_t i = 0; i < 3; ++i) {
    try {
      out[static_cast<Eigen::Index>(i)] = value[i].as<double>();
    } catch (const YAML::Exception&) {
      fail_at(value[i], key, "expected a number");
    }
    if (!std::isfinite(out[static_cast<Eigen::Index>(i)]))
      fail_at(value[i], key, "expected a finite number");
  }
  return out;
}

Eigen::Matrix3d YamlSection::matrix3(const std::string& key) {
  const YAML::Node value = child(key);
  const auto as_number = [&](const YAML::Node& n) {
    double out = 0.0;
    try {
      out = n.as<double>();
    } catch (const YAML::Exception&) {
      fail_at(n, key, "expected a number");
    }
    if (!std::isfinite(out)) fail_at(n, key, "expected a finite number");
    return out;
  };
  Eigen::Matrix3d out = Eigen::Matrix3d::Zero();
  if (value.IsSequence() && value.size() == 3 && value[0].IsScalar()) {
    for (std::size_t i = 0; i < 3; ++i) {
      out(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i)) = as_number(value[i]);
    }
    return out;
  }
  if (!value.IsSequence() || value.size() != 3) {
    fail_at(value, key, "expected [Jxx, Jyy, Jzz] or three rows of three numbers");
  }
  for (std::size_t i = 0; i < 3; ++i) {
    const YAML::Node row = value[i];
    if (!row.IsSequence() || row.size() != 3) fail_at(row, key, "expected a row of three numbers");
    for (std::size_t j = 0; j < 3; ++j) {
      out(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = as_number(row[j]);
    }
  }
  return out;
}

YamlSection YamlSection::section(const std::string& key) {
  const YAML::Node value = child(key);
  if (!value.IsMap()) fail_at(value, key, "expected a mapping of keys");
  return YamlSection(value, file_, full_key(key));
}

void YamlSection::reject_unknown_keys() const {
  for (const auto& entry : node_) {
    const std::string key = entry.first.as<std::string>();
    if (!used_.count(key)) fail_at(entry.first, key, "unknown key");
  }
}

}  // namespace hil::model::detail
