// tillage_doe: designed experiments over tillage_sim scenarios (replaces Design-Expert), with the
// subcommands design, fit, optimize, run, collect and calibrate-repose. Options: tillage_doe --help,
// tillage_doe SUBCOMMAND --help (docs/cli.md).
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <nlohmann/json.hpp>
#include <sstream>

#include "dem/atomic_file.h"
#include "dem/types.h"
#include "doe/doe_io.h"
#include "doe/launch.h"
#include "doe/optimize.h"
#include "config/overrides.h"
#include "scene/scenario.h"
#include "tools/cli.h"

namespace fs = std::filesystem;
using namespace tillage;
using dem::ConfigError;

namespace {

// The options of the subcommands that fit a response surface to a table of runs.
struct ModelOptions {
  std::string data, factors, model = "quadratic";
  std::optional<double> reduce;  // alpha of the backward elimination of terms
  bool all_at_once = false;
};
struct FitOptions : ModelOptions {
  std::string response;
  bool json = false, effects = false;
};
struct OptimizeOptions : ModelOptions {
  std::vector<std::string> goals;
  bool json = false;  // the optimum is always printed as JSON; accepted for symmetry with fit
};
struct DesignOptions {
  std::string factors, type, generators, out;
  int center = 0;
  std::optional<unsigned> seed;
};
struct RunOptions {
  std::string scenario, factors, design, response, profile, out, bed_cache = "results/bed_cache";
  std::string launcher = "local", job;
  std::vector<std::string> sbatch_options;
  int jobs = 1;
};
struct CalibrateOptions {
  std::string scenario, factors, profile, out, bed_cache = "results/bed_cache";
  double target = 0.0;
  int center = 5, jobs = 1;
  unsigned seed = 1;
};

std::vector<doe::Factor> factors_only(const std::vector<doe::FactorSpec>& specs) {
  std::vector<doe::Factor> f;
  for (const auto& s : specs) f.push_back(s.factor);
  return f;
}

void coded_and_response(const doe::Table& t, const std::vector<doe::Factor>& f, const std::string& response,
                        Eigen::MatrixXd& coded, Eigen::VectorXd& y) {
  const int rc = t.column(response);
  coded.resize(static_cast<Eigen::Index>(t.rows.size()), static_cast<Eigen::Index>(f.size()));
  y.resize(static_cast<Eigen::Index>(t.rows.size()));
  std::vector<int> cols;
  for (const auto& x : f) cols.push_back(t.column(x.name));
  for (size_t i = 0; i < t.rows.size(); ++i) {
    for (size_t j = 0; j < f.size(); ++j) coded(i, j) = f[j].coded(t.rows[i][cols[j]]);
    y(i) = t.rows[i][rc];
  }
}

// The runs of --data in coded units with one response, and the factor names.
struct Data {
  Eigen::MatrixXd coded;
  Eigen::VectorXd y;
  std::vector<std::string> names;
};

Data load_data(const ModelOptions& a, const std::vector<doe::Factor>& f, const std::string& response) {
  Data d;
  coded_and_response(doe::read_csv(a.data), f, response, d.coded, d.y);
  for (const auto& x : f) d.names.push_back(x.name);
  return d;
}

doe::Fit fit_from(const ModelOptions& a, const std::vector<doe::Factor>& f, const std::string& response) {
  const Data d = load_data(a, f, response);
  const auto& [coded, y, names] = d;
  const auto terms = doe::model_terms(doe::parse_model_kind(a.model), static_cast<int>(f.size()));
  if (a.reduce) {
    return doe::remove_non_significant(coded, y, terms, names, *a.reduce,
                                       a.all_at_once ? doe::Elimination::all_at_once : doe::Elimination::stepwise);
  }
  return doe::fit_model(coded, y, terms, names);
}

void print_fit(const doe::Fit& f, const std::string& response) {
  std::printf("response %s: %zu terms\n\n%-14s %14s %12s\n", response.c_str(), f.names.size(), "term", "coefficient",
              "std error");
  for (size_t t = 0; t < f.names.size(); ++t)
    std::printf("%-14s %14.6g %12.4g\n", f.names[t].c_str(), f.coefficients(t), f.standard_errors(t));
  std::printf("\n%-14s %12s %4s %12s %10s %10s\n", "source", "SS", "df", "MS", "F", "p");
  auto row = [](const doe::AnovaRow& r) {
    std::printf("%-14s %12.6g %4.0f %12.6g %10.4g %10.4g\n", r.source.c_str(), r.ss, r.df, r.ms, r.f, r.p);
  };
  row(f.model);
  for (const auto& r : f.term_anova) row(r);
  row(f.residual);
  row(f.lack_of_fit);
  row(f.pure_error);
  row(f.total);
  std::printf("\nR2 %.4f  adj R2 %.4f  pred R2 %.4f  CV %.3f %%  adeq precision %.3f  std dev %.4g  mean %.4g\n", f.r2,
              f.r2_adj, f.r2_pred, f.cv_pct, f.adequate_precision, f.std_dev, f.mean);
}

int cmd_design(const DesignOptions& a) {
  const auto specs = doe::load_factors(a.factors);
  const int k = static_cast<int>(specs.size());
  const std::string& type = a.type;
  const int centers = a.center;
  doe::Design d;
  if (type == "bbd") d = doe::box_behnken(k, centers);
  else if (type == "ccd") d = doe::central_composite(k, doe::CcdType::rotatable, centers);
  else if (type == "ccf") d = doe::central_composite(k, doe::CcdType::face_centred, centers);
  else if (type == "full") d = doe::full_factorial(k, centers);
  else if (type == "fractional") {
    std::vector<std::vector<int>> gens;
    if (a.generators.empty()) throw ConfigError("design: --type fractional needs --generators (e.g. ABC,ABD)");
    std::stringstream ss(a.generators);
    std::string g;
    while (std::getline(ss, g, ',')) {
      std::vector<int> idx;
      for (char c : g) idx.push_back(c - 'A');
      gens.push_back(idx);
    }
    d = doe::fractional_factorial(k, gens, centers);
  } else if (type.rfind("pb", 0) == 0) {
    d = doe::plackett_burman(std::stoi(type.substr(2)));
    if (k > d.coded.cols())
      throw ConfigError("design: " + std::to_string(k) + " factors do not fit a " + type + " design");
  } else {
    throw ConfigError("design: --type '" + type + "' unknown; allowed: bbd, ccd, ccf, full, fractional, pb12, pb20, pb24");
  }
  if (a.seed) doe::randomise(d, *a.seed);
  doe::Table t;
  t.columns = {"run", "std_order"};
  for (const auto& s : specs) t.columns.push_back(s.factor.name);
  for (Eigen::Index j = k; j < d.coded.cols(); ++j) t.columns.push_back("dummy" + std::to_string(j - k + 1));
  for (int r = 0; r < d.rows(); ++r) {
    const int i = d.order[r];
    std::vector<double> row{static_cast<double>(r + 1), static_cast<double>(i + 1)};
    for (int j = 0; j < k; ++j) row.push_back(specs[j].factor.natural(d.coded(i, j)));
    for (Eigen::Index j = k; j < d.coded.cols(); ++j) row.push_back(d.coded(i, j));
    t.rows.push_back(row);
  }
  doe::write_csv(a.out, t);
  std::printf("design: %s, %d runs (%d centre points%s) -> %s\n", d.kind.c_str(), d.rows(), d.center_points,
              d.alpha != 1.0 ? (", alpha " + std::to_string(d.alpha)).c_str() : "", a.out.c_str());
  return 0;
}

int cmd_fit(const FitOptions& a) {
  const auto f = factors_only(doe::load_factors(a.factors));
  const std::string& response = a.response;
  if (a.effects) {
    const Data d = load_data(a, f, response);
    const auto effects = doe::main_effects(d.coded, d.y, d.names);
    if (a.json) {
      nlohmann::ordered_json j;
      for (const auto& e : effects)
        j["effects"][e.factor] = {{"effect", e.effect}, {"coefficient", e.coefficient},
                                  {"ss", e.sum_of_squares}, {"contribution_pct", e.contribution_pct}};
      std::cout << j.dump(2) << "\n";
    } else {
      std::printf("%-12s %10s %12s %10s %14s\n", "factor", "effect", "coefficient", "SS", "contribution %");
      for (const auto& e : effects)
        std::printf("%-12s %10.4f %12.4f %10.4f %14.2f\n", e.factor.c_str(), e.effect, e.coefficient, e.sum_of_squares,
                    e.contribution_pct);
    }
    return 0;
  }
  const doe::Fit fit = fit_from(a, f, response);
  if (a.json) std::cout << doe::fit_to_json(fit, response, a.model).dump(2) << "\n";
  else print_fit(fit, response);
  return 0;
}

// --goal NAME:max | NAME:min | NAME:target=V, optionally followed by :lo:hi (the desirability's
// bounds; by default the range the fitted model predicts over the design box).
struct GoalSpec {
  std::string response;
  doe::Goal goal;
  bool bounds_given = false;
};

double goal_number(const std::string& text, const std::string& spec) {
  size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(v))
    throw std::invalid_argument("'" + spec + "': '" + text + "' is not a number");
  return v;
}

GoalSpec parse_goal(const std::string& spec) {
  std::vector<std::string> parts;
  std::stringstream ss(spec);
  for (std::string p; std::getline(ss, p, ':');) parts.push_back(p);
  if ((parts.size() != 2 && parts.size() != 4) || parts[0].empty())
    throw std::invalid_argument("'" + spec + "': expected NAME:max|min|target=V[:lo:hi]");
  GoalSpec g;
  g.response = parts[0];
  if (parts[1] == "max") g.goal.kind = doe::Goal::Kind::maximize;
  else if (parts[1] == "min") g.goal.kind = doe::Goal::Kind::minimize;
  else if (parts[1].rfind("target=", 0) == 0) {
    g.goal.kind = doe::Goal::Kind::target;
    g.goal.target = goal_number(parts[1].substr(7), spec);
  } else {
    throw std::invalid_argument("'" + spec + "': the goal must be max, min or target=V");
  }
  if (parts.size() == 4) {
    g.bounds_given = true;
    g.goal.lower = goal_number(parts[2], spec);
    g.goal.upper = goal_number(parts[3], spec);
  }
  return g;
}

int cmd_optimize(const OptimizeOptions& a) {
  const auto f = factors_only(doe::load_factors(a.factors));
  std::vector<doe::Fit> fits;
  std::vector<doe::Goal> goals;
  std::vector<std::string> responses;
  for (const std::string& spec : a.goals) {
    const GoalSpec goal = parse_goal(spec);
    fits.push_back(fit_from(a, f, goal.response));
    const auto [lo, hi] = doe::predicted_range(fits.back(), static_cast<int>(f.size()));
    doe::Goal g = goal.goal;
    if (!goal.bounds_given) {
      g.lower = lo;
      g.upper = hi;
    }
    goals.push_back(g);
    responses.push_back(goal.response);
  }
  const doe::Optimum o = doe::optimise(fits, goals, static_cast<int>(f.size()));
  nlohmann::ordered_json j;
  for (size_t i = 0; i < f.size(); ++i) {
    j["optimum"][f[i].name] = f[i].natural(o.coded(i));
    j["optimum_coded"][f[i].name] = o.coded(i);
  }
  for (size_t r = 0; r < responses.size(); ++r) j["predicted"][responses[r]] = o.responses[r];
  j["desirability"] = o.desirability;
  std::cout << j.dump(2) << "\n";
  return 0;
}

std::string self_dir() { return fs::read_symlink("/proc/self/exe").parent_path().string(); }

// The scenario a point runs: the base (scene::resolve_scenario_yaml: profile merged, file names
// absolute, since the point's copy lives elsewhere) with each factor's key set by the one override
// rule, and read by the scenario loader before it is written: a factor naming a key the loader
// does not know is refused at the start, naming it.
YAML::Node point_scenario(const YAML::Node& base, const std::vector<doe::FactorSpec>& specs, const std::vector<double>& values,
                          const std::string& where) {
  std::vector<config::Override> sets;
  for (size_t f = 0; f < specs.size(); ++f) sets.push_back({specs[f].scenario_key, YAML::Node(values[f])});
  const YAML::Node sc = config::apply_overrides(base, sets, where);
  std::ostringstream text;
  text << sc;
  scene::parse_scenario(text.str(), "", where);
  return sc;
}

// A design's runs on disk: point k (1-based) in out/point_k/ (scenario.yaml, run.log,
// metrics.json once finished) and out/points.json naming the factors, the responses and the points,
// so that `collect` assembles the table from the folder alone.
struct DesignRuns {
  fs::path out;
  std::vector<std::string> factors, responses;
  std::vector<std::vector<double>> points;  // natural values, columns in factor order
  fs::path dir(size_t i) const { return out / ("point_" + std::to_string(i + 1)); }
  bool finished(size_t i) const { return fs::exists(dir(i) / "metrics.json"); }
};

DesignRuns design_runs(const fs::path& out, const std::vector<doe::FactorSpec>& specs,
                       const std::vector<std::vector<double>>& points, const std::vector<std::string>& responses) {
  DesignRuns d{fs::absolute(out).lexically_normal(), {}, responses, points};
  for (const auto& s : specs) d.factors.push_back(s.factor.name);
  return d;
}

void write_manifest(const DesignRuns& d) {
  const nlohmann::ordered_json j = {{"factors", d.factors}, {"responses", d.responses}, {"points", d.points}};
  dem::write_file_atomically(d.out / "points.json", j.dump(1) + "\n");
}

DesignRuns read_manifest(const fs::path& out) {
  const fs::path file = out / "points.json";
  std::ifstream in(file);
  if (!in) throw ConfigError("collect: " + file.string() + " does not exist (written by tillage_doe run)");
  try {
    const auto j = nlohmann::json::parse(in);
    DesignRuns d{fs::absolute(out).lexically_normal(), j.at("factors").get<std::vector<std::string>>(),
                 j.at("responses").get<std::vector<std::string>>(), j.at("points").get<std::vector<std::vector<double>>>()};
    for (const auto& p : d.points)
      if (p.size() != d.factors.size()) throw ConfigError("a point has " + std::to_string(p.size()) + " values");
    return d;
  } catch (const std::exception& e) {
    throw ConfigError("collect: " + file.string() + " is not a design's points.json: " + e.what());
  }
}

// Writes the scenario of every point of `share` that has not finished; returns those points.
std::vector<size_t> prepare_points(const DesignRuns& d, const std::vector<size_t>& share, const YAML::Node& base,
                                   const std::vector<doe::FactorSpec>& specs) {
  std::vector<size_t> todo;
  for (size_t i : share) {
    if (d.finished(i)) continue;
    fs::create_directories(d.dir(i));
    std::ostringstream text;
    text << point_scenario(base, specs, d.points[i], (d.dir(i) / "scenario.yaml").string()) << "\n";
    dem::write_file_atomically(d.dir(i) / "scenario.yaml", text.str());
    todo.push_back(i);
  }
  return todo;
}

struct PointRunner {
  std::string tillage_run;
  std::string bed_cache;
  std::string prefix;  // of the progress lines: "" or "rank r/n: "
};
std::string tillage_run_path() { return self_dir() + "/tillage_run"; }
PointRunner point_runner(const std::string& bed_cache, const std::string& prefix = "") {
  return PointRunner{tillage_run_path(), bed_cache, prefix};
}

// Runs the points of `todo` with tillage_run, up to `jobs` at once; returns how many failed.
size_t run_pool(const DesignRuns& d, const std::vector<size_t>& todo, int jobs, const PointRunner& pr) {
  size_t next = 0, running = 0, failed = 0;
  std::map<pid_t, size_t> active;
  while (next < todo.size() || running > 0) {
    while (running < static_cast<size_t>(jobs) && next < todo.size()) {
      const size_t i = todo[next++];
      const fs::path dir = d.dir(i);
      std::fflush(stdout);
      const pid_t pid = fork();
      if (pid == 0) {
        const std::string log = (dir / "run.log").string();
        std::freopen(log.c_str(), "w", stdout);
        std::freopen(log.c_str(), "a", stderr);
        execl(pr.tillage_run.c_str(), pr.tillage_run.c_str(), (dir / "scenario.yaml").c_str(), "--out", dir.c_str(),
              "--threads", "1", "--bed-cache", pr.bed_cache.c_str(), "--quiet", static_cast<char*>(nullptr));
        _exit(127);
      }
      active[pid] = i;
      ++running;
    }
    int status = 0;
    const pid_t done = wait(&status);
    if (done < 0) break;
    --running;
    const size_t i = active[done];
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    if (!ok) ++failed;
    std::printf("%s  point %zu %s\n", pr.prefix.c_str(), i + 1, ok ? "done" : "FAILED (see its run.log)");
    std::fflush(stdout);
  }
  return failed;
}

// out/results.csv from the finished points (in design order); returns the points not finished.
std::vector<size_t> write_table(const DesignRuns& d) {
  doe::Table results;
  results.columns = {"run"};
  for (const auto& f : d.factors) results.columns.push_back(f);
  for (const auto& r : d.responses) results.columns.push_back(r);
  std::vector<size_t> missing;
  for (size_t i = 0; i < d.points.size(); ++i) {
    const fs::path m = d.dir(i) / "metrics.json";
    if (!fs::exists(m)) {
      missing.push_back(i + 1);
      continue;
    }
    const auto j = nlohmann::json::parse(std::ifstream(m));
    std::vector<double> row{static_cast<double>(i + 1)};
    for (double v : d.points[i]) row.push_back(v);
    for (const auto& r : d.responses) {
      if (!j["metrics"].contains(r) || !j["metrics"][r].is_number())
        throw ConfigError("run: metric '" + r + "' missing or not a number in " + m.string());
      row.push_back(j["metrics"][r].get<double>());
    }
    results.rows.push_back(row);
  }
  doe::write_csv((d.out / "results.csv").string(), results);
  std::printf("run: %zu of %zu points finished -> %s\n", results.rows.size(), d.points.size(),
              (d.out / "results.csv").c_str());
  if (!missing.empty()) std::printf("run: not finished: points %s\n", doe::index_ranges(missing).c_str());
  return missing;
}

std::vector<size_t> all_points(size_t n) {
  std::vector<size_t> all(n);
  for (size_t i = 0; i < n; ++i) all[i] = i;
  return all;
}

// Runs every design point on this machine in up to `jobs` processes; resumable: a point whose
// metrics.json exists is not run again. Writes out/results.csv; returns the number of failed points.
size_t run_points(const YAML::Node& base, const std::vector<doe::FactorSpec>& specs,
                  const std::vector<std::vector<double>>& points, const std::vector<std::string>& responses,
                  const fs::path& out, int jobs, const std::string& bed_cache) {
  fs::create_directories(out);
  const DesignRuns d = design_runs(out, specs, points, responses);
  write_manifest(d);
  const std::vector<size_t> todo = prepare_points(d, all_points(points.size()), base, specs);
  std::printf("run: %zu points, %zu to run, %d jobs\n", points.size(), todo.size(), jobs);
  const size_t failed = run_pool(d, todo, jobs, point_runner(bed_cache));
  write_table(d);
  return failed;
}

// One rank of an MPI job: runs its share of the points, leaves a marker when it is done, and rank 0
// waits for every rank's marker and writes the table. Ranks other than 0 end with status 0 even
// when a point failed (a non-zero rank would make mpirun stop rank 0 before it writes the table);
// rank 0's status says whether every point finished.
int run_mpi_rank(const DesignRuns& d, const doe::Rank& rank, int jobs, const std::string& bed_cache,
                 const YAML::Node& base, const std::vector<doe::FactorSpec>& specs) {
  if (rank.job.empty())
    throw ConfigError("--launcher mpi: this MPI launcher sets no job id (PMIX_NAMESPACE or SLURM_JOB_ID); give --job NAME");
  const std::string prefix = "rank " + std::to_string(rank.rank) + "/" + std::to_string(rank.size) + ": ";
  if (rank.rank == 0) write_manifest(d);
  const std::vector<size_t> share = doe::share_of(d.points.size(), rank);
  const std::vector<size_t> todo = prepare_points(d, share, base, specs);
  std::printf("%s%zu of %zu points, %zu to run, %d jobs\n", prefix.c_str(), share.size(), d.points.size(), todo.size(),
              jobs);
  const size_t failed = run_pool(d, todo, jobs, point_runner(bed_cache, prefix));
  const fs::path markers = d.out / ".ranks" / rank.job;
  fs::create_directories(markers);
  dem::write_file_atomically(markers / ("rank_" + std::to_string(rank.rank) + ".done"), std::to_string(failed) + "\n");
  if (rank.rank != 0) {
    std::printf("%sdone (%zu failed); rank 0 writes the table\n", prefix.c_str(), failed);
    return 0;
  }
  for (int r = 1; r < rank.size; ++r)
    while (!fs::exists(markers / ("rank_" + std::to_string(r) + ".done"))) usleep(200000);
  fs::remove_all(markers);
  return write_table(d).empty() ? 0 : 1;
}

// Prepares the points and writes the job array's script; `collect` assembles the table afterwards.
int write_slurm_job(const DesignRuns& d, const RunOptions& a, const YAML::Node& base,
                    const std::vector<doe::FactorSpec>& specs) {
  write_manifest(d);
  const std::vector<size_t> todo = prepare_points(d, all_points(d.points.size()), base, specs);
  std::printf("run: %zu points, %zu to run\n", d.points.size(), todo.size());
  if (todo.empty()) return write_table(d).empty() ? 0 : 1;
  doe::SlurmJob job;
  job.runner = tillage_run_path();
  job.out = d.out.string();
  job.bed_cache = a.bed_cache.empty() ? "" : fs::absolute(a.bed_cache).lexically_normal().string();
  for (size_t i : todo) job.points.push_back(i + 1);
  job.extra = a.sbatch_options;
  const fs::path script = d.out / "tillage_doe.sbatch";
  dem::write_file_atomically(script, doe::sbatch_script(job));
  fs::permissions(script, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
  std::printf("run: wrote %s (array %s)\nrun: submit it with `sbatch %s`; when it has ended: tillage_doe collect --out %s\n",
              script.c_str(), doe::index_ranges(job.points).c_str(), script.c_str(), d.out.c_str());
  return 0;
}

int cmd_collect(const std::string& out) {
  const DesignRuns d = read_manifest(out);
  return write_table(d).empty() ? 0 : 1;
}

int cmd_run(const RunOptions& a) {
  const auto specs = doe::load_factors(a.factors);
  for (const auto& s : specs)
    if (s.scenario_key.empty()) throw ConfigError("run: factor '" + s.factor.name + "' has no key: (scenario path it sets)");
  const doe::Table design = doe::read_csv(a.design);
  std::vector<std::string> responses;
  {
    std::stringstream ss(a.response);
    std::string r;
    while (std::getline(ss, r, ',')) responses.push_back(r);
  }
  std::vector<int> cols;
  for (const auto& s : specs) cols.push_back(design.column(s.factor.name));
  std::vector<std::vector<double>> points;
  for (const auto& row : design.rows) {
    points.emplace_back();
    for (int c : cols) points.back().push_back(row[c]);
  }
  const YAML::Node base = scene::resolve_scenario_yaml(a.scenario, a.profile);
  switch (doe::parse_launcher(a.launcher)) {
    case doe::Launcher::local:
      return run_points(base, specs, points, responses, a.out, a.jobs, a.bed_cache) == 0 ? 0 : 1;
    case doe::Launcher::mpi: {
      std::optional<doe::Rank> rank = doe::rank_from_environment(::getenv);
      if (!rank)
        throw ConfigError("--launcher mpi: not started by an MPI launcher (no OMPI_COMM_WORLD_RANK, PMI_RANK or "
                          "SLURM_PROCID); start it as `mpirun -np N tillage_doe run ...`");
      if (!a.job.empty()) rank->job = a.job;
      fs::create_directories(a.out);
      return run_mpi_rank(design_runs(a.out, specs, points, responses), *rank, a.jobs, a.bed_cache, base,
                          specs);
    }
    case doe::Launcher::slurm:
      fs::create_directories(a.out);
      return write_slurm_job(design_runs(a.out, specs, points, responses), a, base, specs);
  }
  return 1;
}

// Seed 000's calibration end to end: Box-Behnken over the factors on the repose scene, quadratic
// fit, the factor setting the (deterministic) desirability search finds for the target angle, a
// re-simulation there, and the calibrated soil (materials and interactions) as YAML.
int cmd_calibrate_repose(const CalibrateOptions& a) {
  const std::string& scenario = a.scenario;
  const auto specs = doe::load_factors(a.factors);
  for (const auto& s : specs)
    if (s.scenario_key.empty()) throw ConfigError("calibrate-repose: factor '" + s.factor.name + "' has no key:");
  const double target = a.target;
  const int k = static_cast<int>(specs.size());
  if (k < 3 || k > 7) throw ConfigError("calibrate-repose: Box-Behnken needs 3 to 7 factors, the file has " + std::to_string(k));
  const int centre = a.center;
  const int jobs = a.jobs;
  const fs::path out = a.out;
  const std::string response = "angle_of_repose_deg";
  const YAML::Node base = scene::resolve_scenario_yaml(scenario, a.profile);
  if (!base["kind"] || base["kind"].as<std::string>() != "repose")
    throw ConfigError("calibrate-repose: " + scenario + " is not a repose scene (kind: repose)");
  fs::create_directories(out);

  doe::Design d = doe::box_behnken(k, centre);
  doe::randomise(d, a.seed);
  std::vector<std::vector<double>> points;
  for (int r : d.order) {
    points.emplace_back();
    for (int f = 0; f < k; ++f) points.back().push_back(specs[f].factor.natural(d.coded(r, f)));
  }
  if (run_points(base, specs, points, {response}, out / "design", jobs, a.bed_cache) > 0)
    throw ConfigError("calibrate-repose: some design points failed (see " + (out / "design").string() + ")");

  const std::vector<doe::Factor> factors = factors_only(specs);
  Eigen::MatrixXd coded;
  Eigen::VectorXd y;
  coded_and_response(doe::read_csv((out / "design" / "results.csv").string()), factors, response, coded, y);
  for (Eigen::Index i = 0; i < y.size(); ++i)
    if (!std::isfinite(y(i))) throw ConfigError("calibrate-repose: a design point formed no heap (angle NaN); widen the ranges");
  std::vector<std::string> names;
  for (const auto& f : factors) names.push_back(f.name);
  const doe::Fit fit = doe::fit_model(coded, y, doe::model_terms(doe::ModelKind::quadratic, k), names);
  print_fit(fit, response);
  dem::write_file_atomically(out / "fit.json", doe::fit_to_json(fit, response, "quadratic").dump(2) + "\n");
  const auto [lo, hi] = doe::predicted_range(fit, k);
  if (target < lo || target > hi) {
    std::ostringstream m;
    m << "calibrate-repose: the target " << target << " deg is outside what the fitted model reaches in the design box ["
      << lo << ", " << hi << "] deg; widen the factor ranges";
    throw ConfigError(m.str());
  }
  doe::Goal g;
  g.kind = doe::Goal::Kind::target;
  g.target = target;
  g.lower = lo;
  g.upper = hi;
  const doe::Optimum o = doe::optimise({fit}, {g}, k);
  std::vector<double> solution;
  for (int f = 0; f < k; ++f) solution.push_back(factors[f].natural(o.coded(f)));

  // Re-simulate the solution: the model's answer is checked by the simulation itself.
  if (run_points(base, specs, {solution}, {response}, out / "verify", 1, a.bed_cache) > 0)
    throw ConfigError("calibrate-repose: the re-simulation failed (see " + (out / "verify").string() + ")");
  const doe::Table v = doe::read_csv((out / "verify" / "results.csv").string());
  const double achieved = v.rows.at(0).at(v.column(response));

  YAML::Node calibrated;
  const YAML::Node sc = point_scenario(base, specs, solution, scenario);
  calibrated["target_angle_deg"] = target;
  calibrated["predicted_angle_deg"] = o.responses[0];
  calibrated["achieved_angle_deg"] = achieved;
  for (int f = 0; f < k; ++f) calibrated["factors"][factors[f].name] = solution[f];
  calibrated["materials"] = sc["materials"];
  calibrated["interactions"] = sc["interactions"];
  dem::write_file_atomically(out / "calibrated_soil.yaml", [&](std::ostream& f) {
    f << "# Calibrated by tillage_doe calibrate-repose on " << scenario << ": Box-Behnken (" << d.rows()
      << " runs), quadratic fit R2 " << fit.r2 << ", solved for " << target << " deg and re-simulated.\n"
      << calibrated << "\n";
  });
  std::printf("\ncalibrate-repose: target %.3f deg, predicted %.3f deg, achieved %.3f deg (re-simulated)\n", target,
              o.responses[0], achieved);
  for (int f = 0; f < k; ++f) std::printf("  %-20s %.6g\n", factors[f].name.c_str(), solution[f]);
  std::printf("calibrate-repose: %s\n", (out / "calibrated_soil.yaml").c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  tools::Cli cli("tillage_doe", "Designed experiments over tillage_sim scenarios: designs, response-surface fits with "
                                "ANOVA, desirability optimisation, running the design points, seed 000's repose calibration.");
  CLI::App& app = cli.app();
  app.require_subcommand(1);

  DesignOptions design;
  CLI::App* d = cli.subcommand("design", "Writes a design's runs (natural units, factors in the order of the factors YAML).");
  d->add_option("--factors", design.factors, "factors YAML: a list of {name, low, high[, key]}")->required();
  d->add_option("--type", design.type, "design type")
      ->required()
      ->check(CLI::IsMember({"bbd", "ccd", "ccf", "full", "fractional", "pb12", "pb20", "pb24"}));
  d->add_option("--center", design.center, "centre points")->check(CLI::Range(0, 100));
  d->add_option("--generators", design.generators, "fractional: generator words, e.g. ABC,ABD");
  d->add_option("--seed", design.seed, "randomise the run order with this seed (default: standard order)");
  d->add_option("--out", design.out, "runs CSV")->required();

  const auto model_options = [](CLI::App* c, ModelOptions& m) {
    c->add_option("--data", m.data, "runs CSV with the factors' and responses' columns")->required();
    c->add_option("--factors", m.factors, "factors YAML")->required();
    c->add_option("--model", m.model, "model terms")->check(CLI::IsMember({"linear", "interaction", "quadratic"}));
    c->add_option("--reduce", m.reduce, "drop terms with p above this alpha, one at a time (backward elimination)")
        ->check(CLI::Range(0.0, 1.0));
    c->add_flag("--all-at-once", m.all_at_once, "with --reduce: drop every such term in one go");
  };
  FitOptions fit;
  CLI::App* f = cli.subcommand("fit", "Fits a response surface with ANOVA (or two-level main effects) to a table of runs.");
  model_options(f, fit);
  f->add_option("--response", fit.response, "response column")->required();
  f->add_flag("--json", fit.json, "print JSON (coefficients, anova, r2, r2_adj, r2_pred, cv_pct)");
  f->add_flag("--effects", fit.effects, "two-level main effects instead of a model");

  OptimizeOptions optimize;
  CLI::App* o = cli.subcommand("optimize", "The factor setting of greatest desirability over the fitted responses (JSON).");
  model_options(o, optimize);
  o->add_option("--goal", optimize.goals, "NAME:max | NAME:min | NAME:target=V, optionally :lo:hi (repeatable)")
      ->required()
      ->check(CLI::Validator(
          [](const std::string& spec) {
            try {
              parse_goal(spec);
              return std::string();
            } catch (const std::invalid_argument& e) {
              return std::string(e.what());
            }
          },
          "GOAL"));
  o->add_flag("--json", optimize.json, "accepted; the optimum is always JSON");

  RunOptions run;
  CLI::App* r = cli.subcommand("run", "Runs every design point with tillage_run (resumable) and writes DIR/results.csv.");
  r->add_option("--scenario", run.scenario, "base scenario YAML")->required();
  r->add_option("--factors", run.factors, "factors YAML, each with the scenario key it sets")->required();
  r->add_option("--design", run.design, "runs CSV from design")->required();
  r->add_option("--response", run.response, "metric keys to collect, comma-separated")->required();
  r->add_option("--profile", run.profile, "profile of the scenario");
  r->add_option("--out", run.out, "folder of the points' runs")->required();
  r->add_option("--jobs", run.jobs, "points run at once")->check(CLI::Range(1, 256));
  r->add_option("--bed-cache", run.bed_cache, "folder of prepared beds ('' = none)");
  r->add_option("--launcher", run.launcher,
                "local: a pool of --jobs processes here; mpi: started by mpirun, each rank runs every N-th point and "
                "rank 0 writes the table; slurm: writes DIR/tillage_doe.sbatch (a job array, one point per task) "
                "for `sbatch`, then `tillage_doe collect`")
      ->check(CLI::IsMember({"local", "mpi", "slurm"}));
  r->add_option("--job", run.job, "mpi: the job's name shared by its ranks (default: the launcher's job id)");
  r->add_option("--sbatch-option", run.sbatch_options, "slurm: a further #SBATCH line, e.g. --time=02:00:00 (repeatable)");

  std::string collect_out;
  CLI::App* col = cli.subcommand("collect", "Writes DIR/results.csv from the finished points of a run (after a Slurm job array).");
  col->add_option("--out", collect_out, "the run's folder (holds points.json)")->required();

  CalibrateOptions cal;
  CLI::App* c = cli.subcommand("calibrate-repose",
                               "Seed 000's calibration: Box-Behnken on the repose rig, quadratic fit, the setting for the "
                               "target angle, its re-simulation, the calibrated soil YAML.");
  c->add_option("--scenario", cal.scenario, "repose scenario YAML (kind: repose)")->required();
  c->add_option("--factors", cal.factors, "factors YAML (3 to 7), each with the scenario key it sets")->required();
  c->add_option("--target", cal.target, "target angle of repose, deg")->required()->check(CLI::Range(0.0, 90.0));
  c->add_option("--center", cal.center, "centre points")->check(CLI::Range(0, 100));
  c->add_option("--seed", cal.seed, "run-order seed");
  c->add_option("--profile", cal.profile, "profile of the scenario");
  c->add_option("--out", cal.out, "output folder")->required();
  c->add_option("--jobs", cal.jobs, "points run at once")->check(CLI::Range(1, 256));
  c->add_option("--bed-cache", cal.bed_cache, "folder of prepared beds ('' = none)");

  if (const auto code = cli.parse(argc, argv)) return *code;
  return cli.run([&]() {
    if (d->parsed()) return cmd_design(design);
    if (f->parsed()) return cmd_fit(fit);
    if (o->parsed()) return cmd_optimize(optimize);
    if (r->parsed()) return cmd_run(run);
    if (col->parsed()) return cmd_collect(collect_out);
    return cmd_calibrate_repose(cal);
  });
}
