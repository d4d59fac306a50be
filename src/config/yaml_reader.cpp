#include "config/yaml_reader.h"

#include <cmath>
#include <sstream>

namespace tillage::config {

using dem::ConfigError;

YamlReader::YamlReader(YAML::Node node, std::string path) : node_(std::move(node)), path_(std::move(path)) {
  if (!node_.IsMap()) throw ConfigError(path_ + ": expected a map of keys");
}

std::vector<std::string> YamlReader::keys() const {
  std::vector<std::string> out;
  if (node_.IsMap())
    for (auto it = node_.begin(); it != node_.end(); ++it) out.push_back(it->first.as<std::string>());
  return out;
}

bool YamlReader::has(const std::string& key) const { return node_[key].IsDefined() && !node_[key].IsNull(); }

YAML::Node YamlReader::get(const std::string& key) {
  read_.insert(key);
  return node_[key];
}

namespace {
double to_double(const YAML::Node& n, const std::string& where) {
  if (!n.IsScalar()) throw ConfigError(where + ": expected a number");
  const std::string s = n.Scalar();
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end == s.c_str() || *end != '\0') throw ConfigError(where + " = '" + s + "': expected a number");
  return v;
}
}  // namespace

double YamlReader::number(const std::string& key, double lo, double hi) {
  if (!has(key)) {
    std::ostringstream m;
    m << path_ << "." << key << " is required (allowed [" << lo << ", " << hi << "])";
    throw ConfigError(m.str());
  }
  const double v = to_double(get(key), path_ + "." + key);
  dem::require_range(path_ + "." + key, v, lo, hi);
  return v;
}

double YamlReader::number(const std::string& key, double fallback, double lo, double hi) {
  if (!has(key)) {
    read_.insert(key);
    return fallback;
  }
  return number(key, lo, hi);
}

int YamlReader::integer(const std::string& key, long fallback, long lo, long hi) {
  const double v = number(key, static_cast<double>(fallback), static_cast<double>(lo), static_cast<double>(hi));
  if (v != std::floor(v)) throw ConfigError(path_ + "." + key + " must be a whole number");
  return static_cast<int>(v);
}

bool YamlReader::boolean(const std::string& key, bool fallback) {
  if (!has(key)) {
    read_.insert(key);
    return fallback;
  }
  const std::string s = get(key).Scalar();
  if (s == "true" || s == "True" || s == "yes") return true;
  if (s == "false" || s == "False" || s == "no") return false;
  throw ConfigError(path_ + "." + key + " = '" + s + "': expected true or false");
}

std::string YamlReader::text(const std::string& key) {
  if (!has(key)) throw ConfigError(path_ + "." + key + " is required");
  const YAML::Node n = get(key);
  if (!n.IsScalar()) throw ConfigError(path_ + "." + key + ": expected a string");
  return n.Scalar();
}

std::string YamlReader::text(const std::string& key, const std::string& fallback) {
  if (!has(key)) {
    read_.insert(key);
    return fallback;
  }
  return text(key);
}

std::string YamlReader::choice(const std::string& key, const std::string& fallback,
                               const std::vector<std::string>& allowed) {
  const std::string v = text(key, fallback);
  for (const auto& a : allowed)
    if (a == v) return v;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  throw ConfigError(path_ + "." + key + " = '" + v + "' is not allowed; allowed: " + list);
}

dem::Vec3 YamlReader::vec3(const std::string& key, const dem::Vec3& fallback) {
  if (!has(key)) {
    read_.insert(key);
    return fallback;
  }
  const std::vector<double> v = numbers(key);
  if (v.size() != 3) throw ConfigError(path_ + "." + key + ": expected a list of 3 numbers");
  return dem::Vec3(v[0], v[1], v[2]);
}

std::vector<double> YamlReader::numbers(const std::string& key) {
  const YAML::Node n = get(key);
  if (!n.IsSequence()) throw ConfigError(path_ + "." + key + ": expected a list of numbers");
  std::vector<double> out;
  for (size_t i = 0; i < n.size(); ++i) {
    const double v = to_double(n[i], path_ + "." + key + "[" + std::to_string(i) + "]");
    if (!std::isfinite(v)) throw ConfigError(path_ + "." + key + ": values must be finite");
    out.push_back(v);
  }
  return out;
}

YamlReader YamlReader::child(const std::string& key) {
  if (!has(key)) throw ConfigError(path_ + "." + key + " is required");
  return YamlReader(get(key), path_ + "." + key);
}

std::vector<YamlReader> YamlReader::list(const std::string& key) {
  if (!has(key)) throw ConfigError(path_ + "." + key + " is required");
  const YAML::Node n = get(key);
  if (!n.IsSequence()) throw ConfigError(path_ + "." + key + ": expected a list");
  std::vector<YamlReader> out;
  for (size_t i = 0; i < n.size(); ++i) out.emplace_back(n[i], path_ + "." + key + "[" + std::to_string(i) + "]");
  return out;
}

YAML::Node YamlReader::raw(const std::string& key) { return get(key); }

void YamlReader::finish() const {
  std::string unknown;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string k = it->first.as<std::string>();
    if (!read_.count(k)) unknown += (unknown.empty() ? "" : ", ") + k;
  }
  if (unknown.empty()) return;
  std::string allowed;
  for (const auto& k : read_) allowed += (allowed.empty() ? "" : ", ") + k;
  throw ConfigError(path_ + ": unknown key(s) " + unknown + "; allowed keys here: " + allowed);
}

YAML::Node load_yaml_file(const std::string& path) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ": not valid YAML: " + e.what());
  }
}

}  // namespace tillage::config
