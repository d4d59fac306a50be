#include "config/overrides.h"

#include <algorithm>
#include <cctype>
#include <sstream>

#include "dem/types.h"

namespace tillage::config {

using dem::ConfigError;

YAML::Node merge_yaml(const YAML::Node& base, const YAML::Node& over) {
  if (!base.IsMap() || !over.IsMap()) return YAML::Clone(over);
  YAML::Node out = YAML::Clone(base);
  for (auto it = over.begin(); it != over.end(); ++it) {
    const std::string k = it->first.as<std::string>();
    out[k] = (out[k].IsDefined() && out[k].IsMap()) ? merge_yaml(out[k], it->second) : YAML::Clone(it->second);
  }
  return out;
}

YAML::Node apply_profile(const YAML::Node& root, const std::string& profile, const std::string& source) {
  if (!root.IsMap()) throw ConfigError(source + ": expected a map of keys");
  const YAML::Node profiles = root["profiles"];
  const bool given = profiles.IsDefined() && !profiles.IsNull();  // (an undefined node throws on any other query)
  if (given && !profiles.IsMap()) throw ConfigError(source + ": profiles must be a map of profile names");
  YAML::Node out = YAML::Clone(root);
  out.remove("profiles");
  if (profile.empty() || profile == "default") return out;
  if (!given || !profiles[profile].IsDefined()) {
    std::string known;
    if (given)
      for (auto it = profiles.begin(); it != profiles.end(); ++it) known += (known.empty() ? "" : ", ") + it->first.Scalar();
    throw ConfigError(source + ": profile '" + profile + "' is not defined; profiles: " + (known.empty() ? "(none)" : known));
  }
  if (!profiles[profile].IsMap()) throw ConfigError(source + ": profiles." + profile + " must be a map");
  return merge_yaml(out, profiles[profile]);
}

Override parse_override(const std::string& assignment) {
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError("override '" + assignment + "': expected KEY=VALUE (e.g. machine.speed_kmh=4.5)");
  Override o{assignment.substr(0, eq), {}};
  try {
    o.value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw ConfigError("override '" + assignment + "': the value is not YAML: " + e.what());
  }
  if (!o.value.IsDefined()) o.value = YAML::Node(YAML::NodeType::Null);
  return o;
}

namespace {

bool is_index(const std::string& part) {
  return !part.empty() && part.size() < 10 && std::all_of(part.begin(), part.end(), [](unsigned char c) { return std::isdigit(c); });
}

// `node` with parts[i..] set to value; `where` names the override in refusals.
YAML::Node with_path(const YAML::Node& node, const std::vector<std::string>& parts, size_t i, const YAML::Node& value,
                     const std::string& where) {
  if (i == parts.size()) return merge_yaml(node, value);
  const bool missing = !node.IsDefined() || node.IsNull();
  YAML::Node out = missing ? YAML::Node(YAML::NodeType::Map) : YAML::Clone(node);
  std::string reached;
  for (size_t k = 0; k < i; ++k) reached += (k ? "." : "") + parts[k];
  const std::string& part = parts[i];
  if (out.IsSequence()) {
    if (!is_index(part))
      throw ConfigError(where + ": '" + reached + "' is a list; index it with a number, not '" + part + "'");
    const size_t k = std::stoul(part);
    if (k >= out.size())
      throw ConfigError(where + ": '" + reached + "' has " + std::to_string(out.size()) + " entries (0 to " +
                        std::to_string(out.size() - 1) + "), not " + part);
    out[k] = with_path(out[k], parts, i + 1, value, where);
  } else if (out.IsMap()) {
    out[part] = with_path(out[part], parts, i + 1, value, where);
  } else {
    throw ConfigError(where + ": '" + reached + "' is a value, not a map");
  }
  return out;
}

}  // namespace

YAML::Node apply_overrides(const YAML::Node& root, const std::vector<Override>& overrides, const std::string& source) {
  YAML::Node out = YAML::Clone(root);
  for (const Override& o : overrides) {
    const std::string where = source + ": override " + o.key;
    std::vector<std::string> parts;
    std::stringstream ss(o.key);
    for (std::string p; std::getline(ss, p, '.');) {
      if (p.empty()) throw ConfigError(where + ": an empty part in the key");
      parts.push_back(p);
    }
    if (parts.empty() || o.key.back() == '.') throw ConfigError(where + ": an empty part in the key");
    out = with_path(out, parts, 0, o.value, where);
  }
  return out;
}

}  // namespace tillage::config
