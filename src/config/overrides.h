// The one override rule of every configuration file: a scenario's profiles, `tillage_run --set`,
// `tillage_implement_gen --set`, tillage_doe's factors, and the Python tools (which read the result
// through --print-resolved instead of merging YAML themselves). A map laid over a map merges key
// by key; anything else replaces what it lands on. A dotted key creates the maps it names that are
// missing (the strict loader then refuses a key it does not know, naming it) and indexes a list
// with a whole number, which must be one of the list's entries.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace tillage::config {

// `over` laid on `base` by the rule above; neither is changed.
YAML::Node merge_yaml(const YAML::Node& base, const YAML::Node& over);

// `root` with its profile `profile` (an entry of its `profiles:` map) laid over it, and without the
// profiles map. "" and "default" name the base. ConfigError naming `source` and the profiles there
// are for a profile that is not defined.
YAML::Node apply_profile(const YAML::Node& root, const std::string& profile, const std::string& source);

struct Override {
  std::string key;   // dotted path: machine.speed_kmh, interactions.0.restitution
  YAML::Node value;  // a number, a string, a [list] or a {map}
};

// "KEY=VALUE" with VALUE read as YAML; ConfigError naming the text for anything else.
Override parse_override(const std::string& assignment);

// `root` with each override set in turn; ConfigError naming `source` and the key for a path that
// runs through a value or past the end of a list.
YAML::Node apply_overrides(const YAML::Node& root, const std::vector<Override>& overrides, const std::string& source);

}  // namespace tillage::config
