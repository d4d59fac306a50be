// Strict YAML access: every key a loader reads is recorded, and finish() refuses any key that was
// not read, naming it, its path and the keys that are allowed there.
#pragma once

#include <yaml-cpp/yaml.h>

#include <set>
#include <string>
#include <vector>

#include "dem/types.h"

namespace tillage::config {

class YamlReader {
 public:
  YamlReader(YAML::Node node, std::string path);
  const std::string& path() const { return path_; }
  bool has(const std::string& key) const;
  std::vector<std::string> keys() const;  // of a map, in file order (none read by this)
  double number(const std::string& key, double lo, double hi);                    // required
  double number(const std::string& key, double fallback, double lo, double hi);   // optional
  int integer(const std::string& key, long fallback, long lo, long hi);
  bool boolean(const std::string& key, bool fallback);
  std::string text(const std::string& key);
  std::string text(const std::string& key, const std::string& fallback);
  std::string choice(const std::string& key, const std::string& fallback, const std::vector<std::string>& allowed);
  dem::Vec3 vec3(const std::string& key, const dem::Vec3& fallback);
  std::vector<double> numbers(const std::string& key);
  YamlReader child(const std::string& key);             // required map
  std::vector<YamlReader> list(const std::string& key);  // required sequence of maps
  YAML::Node raw(const std::string& key);  // marks the key read; caller validates the content
  // An optional map: when given, read(child) fills from it and its unknown keys are refused;
  // when absent, the key is marked read. Returns whether it was given.
  template <class Read>
  bool optional_child(const std::string& key, Read&& read) {
    if (!has(key)) {
      read_.insert(key);
      return false;
    }
    YamlReader c = child(key);
    read(c);
    c.finish();
    return true;
  }
  // Throws ConfigError naming each unknown key and the allowed ones.
  void finish() const;

 private:
  YAML::Node get(const std::string& key);
  YAML::Node node_;
  std::string path_;
  std::set<std::string> read_;
};

// Parses a YAML file; ConfigError naming the file for a missing or malformed one.
YAML::Node load_yaml_file(const std::string& path);

}  // namespace tillage::config
