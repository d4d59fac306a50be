#include "dem/material.h"

#include <cmath>
#include <sstream>

namespace tillage::dem {

void Material::validate() const {
  const std::string k = "materials." + name + ".";
  require_range(k + "density", density, 1.0, 1e5);
  require_range(k + "shear_modulus", shear_modulus, 1e3, 1e12);
  require_range(k + "poisson", poisson, 0.0, 0.499);
}

const ParameterSpec& registered_parameter(const std::string& key, const std::string& where) {
  std::string known;
  for (const ParameterSpec& s : registered_parameters()) {
    if (key == s.key) return s;
    known += (known.empty() ? "" : ", ") + std::string(s.key);
  }
  throw ConfigError(where + "." + key + ": no contact sub-model reads '" + key + "'; interaction parameters: " + known);
}

double PairParameters::get(const std::string& key) const {
  const auto it = values_.find(key);
  return it != values_.end() ? it->second : registered_parameter(key).default_value;
}

PairParameters& PairParameters::set(const std::string& key, double value) {
  registered_parameter(key);
  values_[key] = value;
  return *this;
}

std::vector<std::pair<std::string, double>> PairParameters::differing_from_defaults() const {
  std::vector<std::pair<std::string, double>> out;
  for (const ParameterSpec& s : registered_parameters()) {
    const double v = get(s.key);
    if (v != s.default_value) out.emplace_back(s.key, v);
  }
  return out;
}

void PairParameters::validate(const std::string& where) const {
  for (const auto& [key, value] : values_) {
    const ParameterSpec& s = registered_parameter(key, where);
    require_range(where + "." + key, value, s.min, s.max);
  }
}

int MaterialTable::add(const Material& m) {
  m.validate();
  for (const auto& existing : materials_) {
    if (existing.name == m.name) throw ConfigError("materials: duplicate material name '" + m.name + "'");
  }
  const int old_n = size();
  std::vector<PairParameters> pairs(static_cast<size_t>((old_n + 1) * (old_n + 1)));
  std::vector<bool> set(pairs.size(), false);
  for (int a = 0; a < old_n; ++a)
    for (int b = 0; b < old_n; ++b) {
      pairs[a * (old_n + 1) + b] = pairs_[a * old_n + b];
      set[a * (old_n + 1) + b] = pair_set_[a * old_n + b];
    }
  materials_.push_back(m);
  pairs_ = std::move(pairs);
  pair_set_ = std::move(set);
  ++version_;
  return old_n;
}

void MaterialTable::set_pair(int a, int b, const PairParameters& p) {
  if (a < 0 || b < 0 || a >= size() || b >= size()) throw ConfigError("material pair index out of range");
  p.validate("interactions." + materials_[a].name + "-" + materials_[b].name);
  pairs_[a * size() + b] = p;
  pairs_[b * size() + a] = p;
  pair_set_[a * size() + b] = true;
  pair_set_[b * size() + a] = true;
  ++version_;
}

int MaterialTable::index_of(const std::string& name) const {
  std::string known;
  for (int i = 0; i < size(); ++i) {
    if (materials_[i].name == name) return i;
    known += (known.empty() ? "" : ", ") + materials_[i].name;
  }
  throw ConfigError("unknown material '" + name + "'; known materials: " + known);
}

bool MaterialTable::has_pair(int a, int b) const { return pair_set_.at(a * size() + b); }

const PairParameters& MaterialTable::pair_parameters(int a, int b) const {
  if (!has_pair(a, b))
    throw ConfigError("interactions: no parameters for material pair " + materials_.at(a).name + "-" +
                      materials_.at(b).name);
  return pairs_[a * size() + b];
}

}  // namespace tillage::dem
