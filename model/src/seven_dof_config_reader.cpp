#include "seven_dof_config_reader.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

namespace hil::model {
namespace {

std::string line_of(const YAML::Node& n) {
  const YAML::Mark mark = n.Mark();
  return mark.line >= 0 ? std::to_string(mark.line + 1) : std::string("?");
}

std::string range_text(double lo, double hi) {
  std::ostringstream s;
  s << "a number";
  if (std::isfinite(lo) && std::isfinite(hi)) {
    s << " in [" << lo << ", " << hi << "]";
  } else if (std::isfinite(lo)) {
    s << " >= " << lo;
  } else if (std::isfinite(hi)) {
    s << " <= " << hi;
  }
  return s.str();
}

}  // namespace

YAML::Node load_yaml_file(const std::filesystem::path& file) {
  try {
    return YAML::LoadFile(file.string());
  } catch (const YAML::BadFile&) {
    throw ConfigError(file.string() + ": cannot open the file");
  } catch (const YAML::Exception& e) {
    throw ConfigError(file.string() + ":" + std::to_string(e.mark.line + 1) + ":" +
                      std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
}

ConfigMap::ConfigMap(const YAML::Node& node, std::filesystem::path file, std::string path)
    : node_(node), file_(std::move(file)), path_(std::move(path)) {
  if (!node_.IsMap()) {
    throw ConfigError(file_.string() + ":" + line_of(node_) + ": " +
                      (path_.empty() ? std::string("the file") : "key '" + path_ + "'") +
                      ": expected a mapping of keys");
  }
}

std::string ConfigMap::key_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void ConfigMap::fail_at(const YAML::Node& where, const std::string& key,
                        const std::string& what) const {
  throw ConfigError(file_.string() + ":" + line_of(where) + ": key '" + key_path(key) +
                    "': " + what);
}

void ConfigMap::fail(const std::string& key, const std::string& what) const {
  const YAML::Node v = node_[key];
  fail_at(v ? v : node_, key, what);
}

bool ConfigMap::has(const std::string& key) const { return static_cast<bool>(node_[key]); }

YAML::Node ConfigMap::value(const std::string& key) const {
  const YAML::Node v = node_[key];
  if (!v) fail_at(node_, key, "missing");
  return v;
}

double ConfigMap::to_number(const YAML::Node& n, const std::string& key, double lo,
                            double hi) const {
  double v = 0.0;
  bool ok = n.IsScalar();
  if (ok) {
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      ok = false;
    }
  }
  if (!ok || !std::isfinite(v)) fail_at(n, key, "expected " + range_text(lo, hi));
  if (v < lo || v > hi) {
    std::ostringstream s;
    s << "expected " << range_text(lo, hi) << ", found " << v;
    fail_at(n, key, s.str());
  }
  return v;
}

double ConfigMap::number(const std::string& key, double lo, double hi) const {
  return to_number(value(key), key, lo, hi);
}

double ConfigMap::number_or(const std::string& key, double fallback, double lo, double hi) const {
  return has(key) ? number(key, lo, hi) : fallback;
}

double ConfigMap::positive(const std::string& key) const {
  const double v = number(key);
  if (!(v > 0)) fail(key, "expected a positive number");
  return v;
}

double ConfigMap::positive_or(const std::string& key, double fallback) const {
  return has(key) ? positive(key) : fallback;
}

std::string ConfigMap::text(const std::string& key) const {
  const YAML::Node v = value(key);
  if (!v.IsScalar()) fail_at(v, key, "expected a word");
  return v.as<std::string>();
}

std::string ConfigMap::text_or(const std::string& key, const std::string& fallback) const {
  return has(key) ? text(key) : fallback;
}

std::string ConfigMap::choice(const std::string& key,
                              std::initializer_list<const char*> words) const {
  const std::string v = text(key);
  std::string list;
  for (const char* w : words) {
    if (v == w) return v;
    list += (list.empty() ? "'" : ", '") + std::string(w) + "'";
  }
  fail(key, "expected one of " + list + ", found '" + v + "'");
}

bool ConfigMap::flag_or(const std::string& key, bool fallback) const {
  if (!has(key)) return fallback;
  const YAML::Node v = node_[key];
  try {
    if (v.IsScalar()) return v.as<bool>();
  } catch (const YAML::Exception&) {
  }
  fail_at(v, key, "expected true or false");
}

ConfigMap ConfigMap::map(const std::string& key) const {
  const YAML::Node v = value(key);
  if (!v.IsMap()) fail_at(v, key, "expected a mapping of keys");
  return ConfigMap(v, file_, key_path(key));
}

std::optional<ConfigMap> ConfigMap::map_if_present(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return map(key);
}

PerWheel ConfigMap::per_wheel(const std::string& key, double fallback, double lo, double hi) const {
  PerWheel out{fallback, fallback, fallback, fallback};
  const ConfigMap m = map(key);
  m.allow_only({"all", "front", "rear", "fl", "fr", "rl", "rr"});
  // Broad names first, single wheels override them.
  if (m.has("all")) out.fill(m.number("all", lo, hi));
  if (m.has("front")) out[kFrontLeft] = out[kFrontRight] = m.number("front", lo, hi);
  if (m.has("rear")) out[kRearLeft] = out[kRearRight] = m.number("rear", lo, hi);
  const char* names[kWheelCount] = {"fl", "fr", "rl", "rr"};
  for (std::size_t i = 0; i < kWheelCount; ++i) {
    if (m.has(names[i])) out[i] = m.number(names[i], lo, hi);
  }
  return out;
}

std::vector<std::pair<double, double>> ConfigMap::table(const std::string& key) const {
  const YAML::Node v = value(key);
  if (!v.IsSequence() || v.size() == 0) {
    fail_at(v, key, "expected a non-empty list of [time_s, value] pairs");
  }
  std::vector<std::pair<double, double>> points;
  for (const YAML::Node& row : v) {
    if (!row.IsSequence() || row.size() != 2) fail_at(row, key, "expected a [time_s, value] pair");
    const double t = to_number(row[0], key, 0.0, kInf);
    const double y = to_number(row[1], key, -kInf, kInf);
    if (!points.empty() && !(t > points.back().first)) {
      fail_at(row, key, "times must increase strictly");
    }
    points.emplace_back(t, y);
  }
  return points;
}

std::vector<double> ConfigMap::numbers(const std::string& key, std::size_t n) const {
  const YAML::Node v = value(key);
  if (!v.IsSequence() || v.size() != n) {
    fail_at(v, key, "expected a list of " + std::to_string(n) + " numbers");
  }
  std::vector<double> out;
  for (const YAML::Node& e : v) out.push_back(to_number(e, key, -kInf, kInf));
  return out;
}

void ConfigMap::allow_only(std::initializer_list<const char*> keys) const {
  for (const auto& entry : node_) {
    const std::string k = entry.first.as<std::string>();
    const bool known =
        std::any_of(keys.begin(), keys.end(), [&](const char* allowed) { return k == allowed; });
    if (!known) fail_at(entry.first, k, "unknown key");
  }
}

}  // namespace hil::model
