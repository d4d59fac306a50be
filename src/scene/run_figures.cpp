#include "scene/run_figures.h"

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <unordered_map>

#include "doe/launch.h"
#include "metrics/tillage_metrics.h"
#include "scene/runner.h"

namespace tillage::scene {

namespace {

using Json = nlohmann::ordered_json;

// NaN is no JSON number: an empty sample is written as null.
Json numbers(const std::vector<double>& v) {
  Json a = Json::array();
  for (double x : v) a.push_back(std::isfinite(x) ? Json(x) : Json(nullptr));
  return a;
}

// The pass's loads window (pass time): its first and last sample.
Json load_window(const TillagePass& pass) {
  double first = -1.0, last = -1.0;
  for (const LoadSample& s : pass.samples())
    if (pass.in_load_window(s)) {
      if (first < 0.0) first = s.time;
      last = s.time;
    }
  return first < 0.0 ? Json(nullptr) : Json::array({first, last});
}

// The surface profiles the flatness and hilling metrics read, at each station, on the bed as
// prepared (every grain at its x0) and as the pass left it; the strip's walls where
// strip_width_mm reads them (TillagePass::strip_walls).
Json surface_profiles(const Scenario& s, const TillagePass& pass, const dem::Simulation& sim) {
  const MetricsSpec::Profiles& pr = *s.metrics.surface;
  const dem::Particles& p = sim.particles();
  dem::Particles prepared = p;
  prepared.x = p.x0;
  const auto on_bed = metrics::resting_on_bed(p, 0.0, 0.01, sim.config().periodic_y);
  const auto on_prepared_bed = metrics::resting_on_bed(prepared, 0.0, 0.01, sim.config().periodic_y);
  const auto walls = pass.strip_walls(p);
  const double spacing = pr.sample_spacing();
  Json y = Json::array();
  for (int k = 0; k < pr.samples; ++k) y.push_back(pr.y_lo + k * spacing);
  Json stations = Json::array();
  for (int k = 0; k < pr.stations; ++k) {
    const double x = pr.station_x(k);
    const auto before = metrics::surface_profile(prepared, x, 2.0 * spacing, pr.y_lo, pr.y_hi, pr.samples, &on_prepared_bed);
    const auto after = metrics::surface_profile(p, x, 2.0 * spacing, pr.y_lo, pr.y_hi, pr.samples, &on_bed);
    Json strip = nullptr;
    if (k < static_cast<int>(walls.size()) && walls[k]) strip = Json::array({walls[k]->left, walls[k]->right});
    stations.push_back({{"x", x}, {"before", numbers(before)}, {"after", numbers(after)}, {"strip", strip}});
  }
  return {{"y", y}, {"flatness_y", {pr.flat_y_lo, pr.flat_y_hi}}, {"wall_depth", pr.wall_depth}, {"stations", stations}};
}

// Where the pass broke bonds: the crushing rate of each of the five slabs of the work zone along
// the travel whose scatter is crushing_rate_pct_sem (the metric's own count: bonds whose grains
// both started in the slab), and the number of bonds that broke, by where they broke, in 50 bins
// along the bin.
Json bonds_broken(const Scenario& s, const dem::Simulation& sim, double surface, double pass_start) {
  const dem::Particles& p = sim.particles();
  const std::unordered_map<uint32_t, size_t> index = p.index_by_id();
  std::vector<metrics::IndexPair> broken, intact;
  const int bins = 50;
  std::vector<int> where(bins, 0);
  for (const dem::BondBreak& b : sim.bonds()->breaks()) {
    if (b.time < pass_start) continue;  // broken while the bed was prepared
    broken.push_back({index.at(b.id_i), index.at(b.id_j)});
    const int k = static_cast<int>(std::floor(b.position.x() / s.bin.length * bins));
    if (k >= 0 && k < bins) ++where[k];
  }
  for (const dem::Bond& b : sim.bonds()->bonds()) intact.push_back({b.i, b.j});
  const metrics::Box zone = region_box(*s.metrics.crushing_zone, surface);
  const int slabs = 5;
  Json rates = Json::array(), edges = Json::array();
  for (int k = 0; k <= slabs; ++k) edges.push_back(zone.lo.x() + (zone.hi.x() - zone.lo.x()) * k / slabs);
  for (int k = 0; k < slabs; ++k) {
    metrics::Box slab = zone;
    slab.lo.x() = edges[k].get<double>();
    slab.hi.x() = edges[k + 1].get<double>();
    try {
      rates.push_back(metrics::bond_breakage_pct(p, intact, broken, slab));
    } catch (const dem::ConfigError&) {
      rates.push_back(nullptr);  // no bond started in this slab
    }
  }
  Json counts = Json::array(), bin_edges = Json::array();
  for (int k = 0; k <= bins; ++k) bin_edges.push_back(s.bin.length * k / bins);
  for (int c : where) counts.push_back(c);
  return {{"zone_x", {zone.lo.x(), zone.hi.x()}},
          {"slab_x", edges},
          {"slab_crushing_rate_pct", rates},
          {"break_x", bin_edges},
          {"breaks", counts},
          {"broken_in_pass", broken.size()}};
}

Json heap_profiles(const ReposeRig& rig) {
  const auto m = rig.measure();
  if (!m) return nullptr;
  Json azimuths = Json::array();
  for (const metrics::AzimuthProfile& a : m->profiles)
    azimuths.push_back({{"azimuth_deg", a.azimuth_deg},
                        {"r", numbers(a.r)},
                        {"z", numbers(a.z)},
                        {"slope", a.slope},
                        {"intercept", a.intercept}});
  return {{"foot_radius", m->foot_radius},
          {"fit_r", {0.25 * m->foot_radius, 0.75 * m->foot_radius}},
          {"heap_height", m->heap_height},
          {"angle_deg", m->angle_deg},
          {"azimuths", azimuths}};
}

}  // namespace

nlohmann::ordered_json figure_data(const ScenarioRunner& runner) {
  const Scenario& s = runner.scenario();
  Json j{{"scenario", s.name}, {"kind", s.kind}, {"profile", s.profile}, {"run_start_s", runner.start_time()}};
  j["bin"] = {{"length", s.bin.length}, {"width", s.bin.width}, {"depth", s.bin.depth}};
  j["layers"] = Json::array();  // the bed's layers by tag: 1, 2, ... (0: no layer)
  for (const LayerSpec& l : s.bed.layers) j["layers"].push_back(l.name);
  if (const TillagePass* pass = runner.pass()) {
    const double surface = runner.bed().surface_height;
    j["surface_height"] = surface;
    j["load_window_s"] = load_window(*pass);
    if (s.metrics.surface) j["surface_profiles"] = surface_profiles(s, *pass, runner.simulation());
    if (s.metrics.ridge) {
      const RegionSpec& r = *s.metrics.ridge;
      j["ridge"] = {{"x", {r.x_lo, r.x_hi}}, {"y", {r.y_lo, r.y_hi}}};
    }
    if (s.metrics.crushing_zone && runner.simulation().bonds())
      j["bonds"] = bonds_broken(s, runner.simulation(), surface, runner.start_time());
  }
  if (const ReposeRig* rig = runner.rig()) j["heap"] = heap_profiles(*rig);
  return j;
}

int render_run_figures(const std::string& dir, std::string* log) {
  const char* override_script = std::getenv("TILLAGE_PLOT_SCRIPT");
  const std::string script = override_script && *override_script ? override_script : TILLAGE_PLOT_SCRIPT;
  const std::string cmd = std::string(TILLAGE_PYTHON) + " '" + script + "' " + doe::shell_quote(dir) + " 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> p(popen(cmd.c_str(), "r"), pclose);
  if (!p) return -1;
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, p.get()))
    if (log) log->append(buf, n);
  const int status = pclose(p.release());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace tillage::scene
