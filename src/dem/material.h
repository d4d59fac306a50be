// Particle-level materials and the interaction parameters of each material pair. Which parameters
// exist is decided by the contact sub-models (contact_models.h), each listing the ones it reads;
// the sub-models also turn a pair's parameters into their own per-pair coefficients
// (MaterialTable::coefficient_table), once per pair instead of once per contact.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "dem/types.h"

namespace tillage::dem {

struct Material {
  std::string name;
  double density = 2650.0;       // kg/m3
  double shear_modulus = 1e6;    // Pa
  double poisson = 0.3;          // -
  double youngs_modulus() const { return 2.0 * shear_modulus * (1.0 + poisson); }
  void validate() const;
};

// One interaction parameter a contact sub-model reads from a material pair.
struct ParameterSpec {
  const char* key;
  double default_value;  // used when a pair does not give it
  double min, max;       // allowed range, inclusive
  bool required;         // a scene's `interactions` entry must give it
  const char* meaning;   // one line, with the unit
};

// Every parameter of the registered sub-models, each key once (contact_registry.cpp).
const std::vector<ParameterSpec>& registered_parameters();
// The spec of `key`; throws ConfigError naming the key and the known ones.
const ParameterSpec& registered_parameter(const std::string& key, const std::string& where = "interactions");

// The interaction parameters of one material pair, by name. A parameter not set reads as its
// registered default; a name no registered sub-model reads is refused.
class PairParameters {
 public:
  double get(const std::string& key) const;
  PairParameters& set(const std::string& key, double value);
  const std::map<std::string, double>& values() const { return values_; }
  // The registered parameters whose value here is not their default, in registry order: what
  // tells two pairs apart (bed keys and hashes), unchanged when a sub-model is added.
  std::vector<std::pair<std::string, double>> differing_from_defaults() const;
  void validate(const std::string& where) const;  // each value within its registered range

 private:
  std::map<std::string, double> values_;
};

class MaterialTable {
 public:
  // Adds a material and returns its index. Pairs default to nothing: every pair that can touch
  // must be set with set_pair, otherwise lookup throws naming the pair.
  int add(const Material& m);
  void set_pair(int a, int b, const PairParameters& p);
  int index_of(const std::string& name) const;  // throws ConfigError listing known names
  int size() const { return static_cast<int>(materials_.size()); }
  const Material& material(int i) const { return materials_.at(i); }
  const PairParameters& pair_parameters(int a, int b) const;
  bool has_pair(int a, int b) const;
  // A contact model's coefficients of every pair, flat [a * size + b] (a pair not set gets the
  // parameters' defaults).
  template <class Model>
  std::vector<typename Model::Coefficients> coefficient_table() const {
    const int n = size();
    std::vector<typename Model::Coefficients> t(static_cast<size_t>(n * n));
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b) t[a * n + b] = Model::mix(materials_[a], materials_[b], pairs_[a * n + b]);
    return t;
  }
  template <class Model>
  typename Model::Coefficients coefficients(int a, int b) const {
    return Model::mix(materials_.at(a), materials_.at(b), pairs_.at(a * size() + b));
  }
  // Grows whenever a material or pair changes: engines that cache per-pair coefficients re-derive them.
  long version() const { return version_; }

 private:
  std::vector<Material> materials_;
  std::vector<PairParameters> pairs_;
  std::vector<bool> pair_set_;
  long version_ = 0;
};

// A force engine's per-pair coefficients of its contact model, derived again whenever the
// materials change. Call refresh() outside the parallel loops.
template <class Model>
class CoefficientCache {
 public:
  explicit CoefficientCache(const MaterialTable& materials) : materials_(materials) {}
  const typename Model::Coefficients* refresh() {
    if (version_ != materials_.version()) {
      table_ = materials_.coefficient_table<Model>();
      version_ = materials_.version();
    }
    return table_.data();
  }
  int materials() const { return materials_.size(); }

 private:
  const MaterialTable& materials_;
  std::vector<typename Model::Coefficients> table_;
  long version_ = -1;
};

}  // namespace tillage::dem
