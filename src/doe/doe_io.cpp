#include "doe/doe_io.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "dem/atomic_file.h"
#include "dem/types.h"

namespace tillage::doe {

using dem::ConfigError;

std::vector<FactorSpec> load_factors(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ": cannot read factors YAML: " + e.what());
  }
  if (!root.IsSequence() || root.size() == 0) throw ConfigError(path + ": expected a list of {name, low, high}");
  std::vector<FactorSpec> out;
  for (size_t i = 0; i < root.size(); ++i) {
    const YAML::Node n = root[i];
    const std::string where = path + "[" + std::to_string(i) + "]";
    if (!n.IsMap()) throw ConfigError(where + ": expected a map {name, low, high}");
    for (auto it = n.begin(); it != n.end(); ++it) {
      const std::string k = it->first.as<std::string>();
      if (k != "name" && k != "low" && k != "high" && k != "key")
        throw ConfigError(where + ": unknown key '" + k + "'; allowed keys: name, low, high, key");
    }
    if (!n["name"] || !n["low"] || !n["high"]) throw ConfigError(where + ": name, low and high are required");
    FactorSpec f;
    f.factor.name = n["name"].as<std::string>();
    try {
      f.factor.low = n["low"].as<double>();
      f.factor.high = n["high"].as<double>();
    } catch (const YAML::Exception&) {
      throw ConfigError(where + ": low and high must be numbers");
    }
    if (!std::isfinite(f.factor.low) || !std::isfinite(f.factor.high) || !(f.factor.high > f.factor.low))
      throw ConfigError(where + " (" + f.factor.name + "): need finite low < high");
    if (n["key"]) f.scenario_key = n["key"].as<std::string>();
    for (const auto& o : out)
      if (o.factor.name == f.factor.name) throw ConfigError(where + ": duplicate factor name '" + f.factor.name + "'");
    out.push_back(f);
  }
  return out;
}

int Table::column(const std::string& name) const {
  std::string list;
  for (size_t c = 0; c < columns.size(); ++c) {
    if (columns[c] == name) return static_cast<int>(c);
    list += (list.empty() ? "" : ", ") + columns[c];
  }
  throw ConfigError("column '" + name + "' is not in the runs CSV; columns: " + list);
}

Table read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError("cannot open runs CSV '" + path + "'");
  Table t;
  std::string line;
  int line_no = 0;
  auto split = [](const std::string& s) {
    std::vector<std::string> cells;
    std::stringstream ss(s);
    std::string cell;
    while (std::getline(ss, cell, ',')) {
      const size_t a = cell.find_first_not_of(" \t\r"), b = cell.find_last_not_of(" \t\r");
      cells.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
    }
    return cells;
  };
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto cells = split(line);
    if (t.columns.empty()) {
      t.columns = cells;
      continue;
    }
    if (cells.size() != t.columns.size())
      throw ConfigError(path + ":" + std::to_string(line_no) + ": " + std::to_string(cells.size()) + " values, header has " +
                        std::to_string(t.columns.size()));
    std::vector<double> row;
    for (size_t c = 0; c < cells.size(); ++c) {
      char* end = nullptr;
      const double v = std::strtod(cells[c].c_str(), &end);
      if (cells[c].empty() || *end != '\0' || !std::isfinite(v))
        throw ConfigError(path + ":" + std::to_string(line_no) + ": column " + t.columns[c] + " = '" + cells[c] +
                          "' is not a finite number");
      row.push_back(v);
    }
    t.rows.push_back(row);
  }
  if (t.columns.empty()) throw ConfigError(path + ": empty CSV");
  return t;
}

void write_csv(const std::string& path, const Table& t) {
  dem::write_file_atomically(path, [&t](std::ostream& out) {
    out << std::setprecision(12);
    for (size_t c = 0; c < t.columns.size(); ++c) out << (c ? "," : "") << t.columns[c];
    out << "\n";
    for (const auto& r : t.rows) {
      for (size_t c = 0; c < r.size(); ++c) out << (c ? "," : "") << r[c];
      out << "\n";
    }
  });
}

namespace {
nlohmann::ordered_json row_json(const AnovaRow& r) {
  auto num = [](double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr); };
  return {{"ss", num(r.ss)}, {"df", num(r.df)}, {"ms", num(r.ms)}, {"f", num(r.f)}, {"p", num(r.p)}};
}
}  // namespace

nlohmann::ordered_json fit_to_json(const Fit& f, const std::string& response, const std::string& model) {
  nlohmann::ordered_json j;
  j["response"] = response;
  j["model"] = model;
  for (size_t t = 0; t < f.names.size(); ++t) {
    j["coefficients"][f.names[t]] = f.coefficients(static_cast<Eigen::Index>(t));
    j["standard_errors"][f.names[t]] = f.standard_errors(static_cast<Eigen::Index>(t));
  }
  j["anova"]["model"] = row_json(f.model);
  for (const AnovaRow& r : f.term_anova) j["anova"][r.source] = row_json(r);
  j["anova"]["residual"] = row_json(f.residual);
  j["anova"]["lack_of_fit"] = row_json(f.lack_of_fit);
  j["anova"]["pure_error"] = row_json(f.pure_error);
  j["anova"]["total"] = row_json(f.total);
  j["r2"] = f.r2;
  j["r2_adj"] = f.r2_adj;
  j["r2_pred"] = f.r2_pred;
  j["cv_pct"] = f.cv_pct;
  j["adequate_precision"] = f.adequate_precision;
  j["std_dev"] = f.std_dev;
  j["mean"] = f.mean;
  j["press"] = f.press;
  return j;
}

}  // namespace tillage::doe
