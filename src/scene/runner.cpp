#include "scene/runner.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <unordered_map>

#include "dem/atomic_file.h"
#include "dem/bed_file.h"
#include "dem/state_archive.h"
#include "metrics/bed_metrics.h"
#include "metrics/tillage_metrics.h"
#include "scene/bed_preparation.h"
#include "scene/memory_estimate.h"
#include "scene/run_figures.h"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace tillage::scene {

using dem::ConfigError;

ScenarioRunner::ScenarioRunner(Scenario s, std::string bed_cache) : scenario_(std::move(s)), bed_cache_(std::move(bed_cache)) {
  series_.columns = {"time_s", "kinetic_energy_J", "mean_height_m", "max_speed_m_s"};
  if (scenario_.kind == "tillage")
    for (const char* c : {"draft_N", "vertical_N", "lateral_N", "depth_m", "power_W"}) series_.columns.push_back(c);
  if (draft_controlled()) series_.columns.push_back("draft_set_point_N");
}

bool ScenarioRunner::draft_controlled() const {
  return scenario_.kind == "tillage" && scenario_.machine && scenario_.machine->depth.mode == machine::DepthMode::draft;
}

ScenarioRunner::~ScenarioRunner() = default;

namespace {
// The run's OpenMP thread count for the length of one call, the caller's restored after it: a
// runner leaves the process's count as it found it (0: the caller's count).
class ScopedThreads {
 public:
  explicit ScopedThreads(int threads) {
#ifdef _OPENMP
    if (threads > 0 && threads != omp_get_max_threads()) {
      previous_ = omp_get_max_threads();
      omp_set_num_threads(threads);
    }
#endif
  }
  ~ScopedThreads() {
#ifdef _OPENMP
    if (previous_ > 0) omp_set_num_threads(previous_);
#endif
  }
  ScopedThreads(const ScopedThreads&) = delete;
  ScopedThreads& operator=(const ScopedThreads&) = delete;

 private:
  int previous_ = 0;
};
}  // namespace

void ScenarioRunner::prepare() {
  const auto started = std::chrono::steady_clock::now();
  threads_ = scenario_.run.threads;
  const ScopedThreads scoped(threads_);
  require_memory(scenario_, dem::omp_threads());  // before anything is allocated
  const BedSpec& bed = scenario_.bed;
  if (scenario_.kind == "repose") {
    sim_ = build_empty_simulation(scenario_);
    rig_ = std::make_unique<ReposeRig>(scenario_, *sim_);
    sim_->initialize();
  } else if (scenario_.kind == "tillage") {
    SceneWithBed scene = scene_with_bed(scenario_, bed_cache_, prepare_progress_);
    sim_ = std::move(scene.sim);
    bed_ = scene.report;
    std::optional<machine::HitchPose> first;
    if (first_pose_) first = first_pose_();
    pass_ = std::make_unique<TillagePass>(scenario_, *sim_, bed_.surface_height, first);
  } else if (bed.layers.empty() && bed.target_bulk_density == 0.0 && !bed.bonds) {
    sim_ = build_simulation(scenario_);
    sim_->initialize();
  } else {
    // Layers, compaction or bonds: the full preparation (the settle run is the preparation, so
    // it is not cached).
    sim_ = build_empty_simulation(scenario_);
    bed_ = prepare_bed(*sim_, scenario_, "", prepare_progress_);
  }
  preparation_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  record_row();
}

double ScenarioRunner::time() const { return sim_ ? sim_->time() : 0.0; }

void ScenarioRunner::record_row() {
  const dem::Particles& p = sim_->particles();
  double z = 0.0, vmax = 0.0;
  for (size_t i = 0; i < p.size(); ++i) {
    z += p.x[i].z();
    vmax = std::max(vmax, p.v[i].norm());
  }
  series_.rows.push_back({sim_->time(), sim_->kinetic_energy(), z / static_cast<double>(p.size()), vmax});
  if (pass_) {
    const LoadSample& l = pass_->samples().back();
    for (double v : {l.draft, l.vertical, l.lateral, l.depth, l.power}) series_.rows.back().push_back(v);
    // The set point the hitch works to at this machine time (the controller may be in another node).
    if (draft_controlled()) series_.rows.back().push_back(scenario_.machine->depth.set_point_at(l.time));
  }
  next_output_ = sim_->time() + scenario_.run.output_interval;
}

bool ScenarioRunner::advance_to(double t) {
  if (finished_) return false;
  const ScopedThreads scoped(threads_);
  const auto start = std::chrono::steady_clock::now();
  const double n = static_cast<double>(sim_->particles().size());
  const double end = std::min(t, end_time());
  interrupted_ = false;
  while (sim_->time() < end - 0.5 * sim_->dt()) {
    if (interrupt_ && interrupt_()) {
      interrupted_ = true;
      break;
    }
    if (pass_) pass_->before_step();
    sim_->step();
    if (pass_) pass_->after_step();
    if (pass_ && pass_->finished()) {
      rested_ = true;  // the soil came to rest after the pass
      break;
    }
    if (rig_ && rig_->after_step()) {
      rested_ = true;
      break;
    }
    if (sim_->time() >= next_output_ - 0.5 * sim_->dt()) record_row();
    if (!pass_ && !rig_ && sim_->step_count() % 100 == 0 && sim_->time() > 0.05 &&
        sim_->kinetic_energy() / n < scenario_.run.rest_kinetic_energy) {
      rested_ = true;
      break;
    }
  }
  wall_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (rested_ || sim_->time() >= end_time() - 0.5 * sim_->dt()) {
    finished_ = true;
    record_row();
  }
  return !finished_;
}

std::vector<Metric> ScenarioRunner::metrics() const {
  const ScopedThreads scoped(threads_);
  if (rig_) {
    std::vector<Metric> m{{"steps", static_cast<double>(sim_->step_count())},
                          {"time_step_s", sim_->dt()},
                          {"sim_time_s", sim_->time()},
                          {"wall_time_s", wall_seconds_},
                          {"real_time_factor", wall_seconds_ > 0 ? sim_->time() / wall_seconds_ : 0.0},
                          {"max_overlap_pct", 100.0 * sim_->max_overlap_seen()},
                          {"tool_time_s", sim_->tools()->seconds_in_tools}};
    for (const Metric& x : rig_->metrics()) m.push_back(x);
    return m;
  }
  if (pass_) {
    const double pass_time = sim_->time() - pass_->start_time();
    std::vector<Metric> m{{"particles", static_cast<double>(sim_->particles().size())},
                          {"steps", static_cast<double>(sim_->step_count())},
                          {"time_step_s", sim_->dt()},
                          {"sim_time_s", pass_time},
                          {"wall_time_s", wall_seconds_},
                          {"real_time_factor", wall_seconds_ > 0 ? pass_time / wall_seconds_ : 0.0},
                          {"bed_surface_height_mm", 1000.0 * bed_.surface_height},
                          {"bed_bulk_density_kg_m3", bed_.bulk_density},
                          {"bed_from_cache", bed_.from_cache ? 1.0 : 0.0},
                          {"bed_bonds", static_cast<double>(bed_.bonds)},
                          {"bed_preparation_wall_s", preparation_seconds_}};
    for (const Metric& x : pass_->metrics()) m.push_back(x);
    return m;
  }
  const dem::Particles& p = sim_->particles();
  const BinSpec& b = scenario_.bin;
  double r_max = 0.0, r_min = 1e9;
  for (double r : p.radius) {
    r_max = std::max(r_max, r);
    r_min = std::min(r_min, r);
  }
  const double margin = 4.0 * r_max;
  metrics::Box foot{dem::Vec3(margin, -0.5 * b.width + margin, 0.0),
                    dem::Vec3(b.length - margin, 0.5 * b.width - margin, 0.0)};
  const double surface = metrics::surface_height(p, foot, 2.0 * r_max);
  metrics::Box core{dem::Vec3(margin, -0.5 * b.width + margin, margin),
                    dem::Vec3(b.length - margin, 0.5 * b.width - margin, std::max(margin * 1.5, surface - margin))};
  const double phi = metrics::packing_fraction(p, core, 0.25 * r_min);
  return {
      {"particles", static_cast<double>(p.size())},
      {"steps", static_cast<double>(sim_->step_count())},
      {"time_step_s", sim_->dt()},
      {"sim_time_s", sim_->time()},
      {"wall_time_s", wall_seconds_},
      {"real_time_factor", wall_seconds_ > 0 ? sim_->time() / wall_seconds_ : 0.0},
      {"kinetic_energy_J", sim_->kinetic_energy()},
      {"settled", rested_ ? 1.0 : 0.0},
      {"bed_surface_height_mm", 1000.0 * surface},
      {"packing_fraction", phi},
  };
}

template <class Archive>
void ScenarioRunner::carry_state(Archive& a) {
  a.value("run.next_output", next_output_);
  a.value("run.finished", finished_);
  a.value("run.rested", rested_);
  a.value("run.wall_seconds", wall_seconds_);
  a.value("run.preparation_seconds", preparation_seconds_);
  a.value("run.bed.from_cache", bed_.from_cache);
  a.text("run.bed.cache_file", bed_.cache_file);
  a.value("run.bed.settled", bed_.settled);
  a.value("run.bed.surface_height", bed_.surface_height);
  a.value("run.bed.bulk_density", bed_.bulk_density);
  a.value("run.bed.plate_bulk_density", bed_.plate_bulk_density);
  a.value("run.bed.bonds", bed_.bonds);
  // The time series, row by row (every row has the columns' count of values).
  std::vector<double> flat;
  if constexpr (!Archive::kLoading)
    for (const auto& row : series_.rows) flat.insert(flat.end(), row.begin(), row.end());
  a.array("run.series", flat);
  if constexpr (Archive::kLoading) {
    const size_t width = series_.columns.size();
    if (flat.size() % width != 0) throw ConfigError(a.what() + ": the time series does not fit its " + std::to_string(width) + " columns");
    series_.rows.clear();
    for (size_t k = 0; k < flat.size(); k += width) series_.rows.emplace_back(flat.begin() + k, flat.begin() + k + width);
  }
}

std::string inputs_fingerprint(const std::string& scenario_path, const Scenario& s) {
  std::vector<std::string> files{scenario_path};
  if (s.machine) {
    files.push_back(s.machine->tractor_file);
    files.push_back(s.machine->implement_file);
  }
  uint64_t h = dem::fnv1a(s.profile.data(), s.profile.size());
  for (const std::string& f : files) {
    const std::string bytes = dem::read_file_bytes(f, "input file");
    h = dem::fnv1a(bytes.data(), bytes.size(), h);
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

void ScenarioRunner::save_checkpoint(const std::string& file, const std::map<std::string, std::string>& labels) const {
  if (!sim_) throw std::logic_error("save_checkpoint before prepare()");
  if (source_.empty()) throw std::logic_error("save_checkpoint: set_source() names the scenario file first");
  dem::StateWriter w;
  w.text("run.scenario", scenario_.name);
  w.text("run.kind", scenario_.kind);
  w.text("run.profile", scenario_.profile);
  w.text("run.source", std::filesystem::absolute(source_).lexically_normal().string());
  w.text("run.inputs", inputs_fingerprint(source_, scenario_));
  w.value("run.end_time", end_time());
  std::string names;
  for (const auto& [k, v] : labels) {
    if (k.find('\n') != std::string::npos) throw std::logic_error("checkpoint label with a newline");
    names += k + "\n";
    w.text("label." + k, v);
  }
  w.text("run.labels", names);
  const_cast<ScenarioRunner*>(this)->carry_state(w);  // the writer only reads
  sim_->save_state(w);
  if (pass_) pass_->save_state(w);
  if (rig_) rig_->save_state(w);
  std::filesystem::create_directories(std::filesystem::path(file).parent_path().empty() ? "." : std::filesystem::path(file).parent_path());
  dem::write_file_atomically(file, w.encode());
}

CheckpointInfo read_checkpoint_info(const std::string& file) {
  const dem::StateReader r(dem::read_file_bytes(file, "checkpoint"), "checkpoint " + file);
  CheckpointInfo info;
  info.scenario_path = r.text("run.source");
  info.profile = r.text("run.profile");
  info.scenario = r.text("run.scenario");
  info.threads = r.get<int32_t>("sim.threads");
  info.time = r.get<double>("sim.time");
  info.end_time = r.get<double>("run.end_time");
  std::istringstream names(r.text("run.labels"));
  for (std::string k; std::getline(names, k);) info.labels[k] = r.text("label." + k);
  return info;
}

void ScenarioRunner::resume(const std::string& file) {
  const auto started = std::chrono::steady_clock::now();
  const dem::StateReader r(dem::read_file_bytes(file, "checkpoint"), "checkpoint " + file);
  const std::string what = r.what();
  if (first_pose_) throw ConfigError(what + ": a run on external hitch poses (the node set) cannot be resumed");
  if (source_.empty()) throw std::logic_error("resume: set_source() names the scenario file first");
  if (r.text("run.scenario") != scenario_.name || r.text("run.kind") != scenario_.kind || r.text("run.profile") != scenario_.profile)
    throw ConfigError(what + " is of scenario " + r.text("run.scenario") + " (profile " + r.text("run.profile") + "), not " +
                      scenario_.name + " (profile " + scenario_.profile + ")");
  if (r.text("run.inputs") != inputs_fingerprint(source_, scenario_))
    throw ConfigError(what + ": " + source_ + (scenario_.machine ? " or the machine files it names" : "") +
                      " changed since the checkpoint was written; a resumed run must read the same inputs");
  const int threads = r.get<int32_t>("sim.threads");
  if (scenario_.run.threads > 0 && scenario_.run.threads != threads)
    throw ConfigError(what + " was written by a run on " + std::to_string(threads) + " threads, not " +
                      std::to_string(scenario_.run.threads) + " (the same results need the same thread count)");
  threads_ = threads;
  const ScopedThreads scoped(threads_);
  require_memory(scenario_, threads);
  try {
    restore(r);
  } catch (const ConfigError& e) {
    // The reader's own refusals name the file; a check of the state it restored does not.
    const std::string m = e.what();
    throw m.find(file) == std::string::npos ? ConfigError(what + " cannot be resumed: " + m) : e;
  }
  preparation_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
}

void ScenarioRunner::restore(const dem::StateReader& r) {
  carry_state(r);
  sim_ = build_empty_simulation(scenario_);
  if (scenario_.bed.bonds && scenario_.kind != "repose") sim_->enable_bonds(scenario_.bed.bond);
  if (scenario_.kind == "repose") {
    rig_ = std::make_unique<ReposeRig>(scenario_, *sim_);
  } else if (scenario_.kind == "tillage") {
    // The pass sizes its tool queries by the grains, so they come first; the rest of its state
    // (and of the grains) is the checkpoint's below.
    sim_->particles() = dem::load_particles(r);
    pass_ = std::make_unique<TillagePass>(scenario_, *sim_, bed_.surface_height);
  }
  sim_->load_state(r);
  if (pass_) pass_->load_state(r);
  if (rig_) rig_->load_state(r);
}

std::vector<std::string> ScenarioRunner::active_modules() const {
  std::vector<std::string> m = sim_->active_engines();
  if (pass_)
    for (const auto& x : pass_->modules()) m.push_back(x);
  return m;
}

namespace {
// Seed 003's markers before and after the pass, with their fates (TillagePass::marker_fates).
std::string markers_csv(const TillagePass& pass, const dem::Simulation& sim) {
  const dem::Particles& p = sim.particles();
  const std::unordered_map<uint32_t, size_t> index = p.index_by_id();
  const std::vector<metrics::Fate> fates = pass.marker_fates();
  std::ostringstream csv;
  csv << std::setprecision(9) << "kind,id,x0,y0,z0,x,y,z,struck,fate\n";
  for (size_t k = 0; k < pass.markers().size(); ++k) {
    const TillagePass::Marker& m = pass.markers()[k];
    const dem::Vec3& x = p.x[index.at(m.id)];
    csv << (m.seedling ? "seedling" : "weed") << "," << m.id << "," << m.start.x() << "," << m.start.y() << "," << m.start.z() << ","
        << x.x() << "," << x.y() << "," << x.z() << "," << (m.struck ? 1 : 0) << "," << metrics::fate_name(fates[k]) << "\n";
  }
  return csv.str();
}
}  // namespace

void write_particles_csv(const std::string& dir, const ScenarioRunner& runner) {
  const dem::Particles& p = runner.simulation().particles();
  // The bonds each grain lost in the pass (EDEM's broken-bond export), where the scene has bonds.
  std::vector<int> lost;
  if (runner.pass() && runner.simulation().bonds()) {
    lost.assign(p.size(), 0);
    for (const metrics::IndexPair& b : runner.pass()->bonds_broken_in_pass(p)) ++lost[b.first], ++lost[b.second];
  }
  std::filesystem::create_directories(dir);
  std::ostringstream csv;
  csv << std::setprecision(9) << "id,x,y,z,x0,y0,z0,radius,layer" << (lost.empty() ? "" : ",bonds_lost") << "\n";
  for (size_t i = 0; i < p.size(); ++i) {
    csv << p.id[i] << "," << p.x[i].x() << "," << p.x[i].y() << "," << p.x[i].z() << "," << p.x0[i].x() << "," << p.x0[i].y()
        << "," << p.x0[i].z() << "," << p.radius[i] << "," << int(p.layer[i]);
    if (!lost.empty()) csv << "," << lost[i];
    csv << "\n";
  }
  dem::write_file_atomically(std::filesystem::path(dir) / "particles.csv", csv.str());
}

void write_run_outputs(const std::string& dir, const ScenarioRunner& runner, const std::vector<Metric>& metrics) {
  std::filesystem::create_directories(dir);
  nlohmann::ordered_json j;
  j["scenario"] = runner.scenario().name;
  j["kind"] = runner.scenario().kind;
  j["profile"] = runner.scenario().profile;
  for (const Metric& m : metrics) j["metrics"][m.key] = m.value;
  j["active_modules"] = runner.active_modules();
  j["time_step_check"] = runner.simulation().time_step_report().message;
  for (const InteractionSpec& is : runner.scenario().interactions)
    if (is.surface_energy_radius > 0.0)
      j["surface_energy_scaled"].push_back({{"pair", {is.a, is.b}},
                                            {"given_J_m2", is.surface_energy_given},
                                            {"calibrated_at_radius_m", is.surface_energy_radius},
                                            {"used_J_m2", is.params.get("surface_energy")}});
  std::ostringstream csv;
  csv << std::setprecision(10);
  const TimeSeries& ts = runner.timeseries();
  for (size_t c = 0; c < ts.columns.size(); ++c) csv << (c ? "," : "") << ts.columns[c];
  csv << "\n";
  for (const auto& row : ts.rows) {
    for (size_t c = 0; c < row.size(); ++c) csv << (c ? "," : "") << row[c];
    csv << "\n";
  }
  const std::filesystem::path d(dir);
  dem::write_file_atomically(d / "timeseries.csv", csv.str());
  if (runner.pass() && !runner.pass()->markers().empty())
    dem::write_file_atomically(d / "markers.csv", markers_csv(*runner.pass(), runner.simulation()));
  dem::write_file_atomically(d / "figure_data.json", figure_data(runner).dump(1) + "\n");
  dem::write_file_atomically(d / "metrics.json", j.dump(2) + "\n");  // last: its presence means a complete run
}

}  // namespace tillage::scene
