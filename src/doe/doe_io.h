// File formats of the tillage_doe command line: factors YAML (a list of {name, low, high} and,
// for `run`, the scenario key each factor sets) and runs CSV (a header row of names).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "doe/design.h"
#include "doe/model.h"

namespace tillage::doe {

struct FactorSpec {
  Factor factor;
  std::string scenario_key;  // dotted path into the scenario YAML, e.g. interactions.0.restitution
};

std::vector<FactorSpec> load_factors(const std::string& path);

struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  int column(const std::string& name) const;  // throws ConfigError listing the columns
};
Table read_csv(const std::string& path);
void write_csv(const std::string& path, const Table& t);  // atomically (temporary name, then rename)

// The JSON of `tillage_doe fit --json`.
nlohmann::ordered_json fit_to_json(const Fit& f, const std::string& response, const std::string& model);

}  // namespace tillage::doe
