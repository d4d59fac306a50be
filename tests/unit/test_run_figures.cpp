// The pictures of a run show what its metrics measured: the steady window the loads are averaged
// over, the surface profiles and strip edges behind the flatness and strip width, the slabs behind
// the crushing rate's error, the heap profiles behind the angle of repose; and every run folder
// gets its PNGs.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "metrics/tillage_metrics.h"
#include "scene/run_figures.h"
#include "scene/runner.h"

namespace fs = std::filesystem;

namespace tillage::scene {
namespace {

const std::string kRoot = TILLAGE_SOURCE_DIR;

std::map<std::string, double> by_key(const std::vector<Metric>& m) {
  std::map<std::string, double> out;
  for (const Metric& x : m) out[x.key] = x.value;
  return out;
}

std::vector<double> finite(const nlohmann::ordered_json& a) {
  std::vector<double> v;
  for (const auto& x : a)
    if (!x.is_null()) v.push_back(x.get<double>());
  return v;
}

// A PNG file: the eight-byte signature and an IHDR of a picture at least 300 pixels wide.
bool is_picture(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  unsigned char h[24] = {};
  in.read(reinterpret_cast<char*>(h), sizeof h);
  const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  const unsigned width = (h[16] << 24) | (h[17] << 16) | (h[18] << 8) | h[19];
  return in && std::equal(signature, signature + 8, h) && width >= 300;
}

void run_to_end(ScenarioRunner& run) {
  run.prepare();
  while (run.advance_to(run.end_time())) {
  }
}

// The blade pass with the surface and crushing metrics switched on over a bonded bed.
Scenario bonded_blade_pass() {
  Scenario s = load_scenario(kRoot + "/tests/unit/fixtures/scenarios/blade_pass.yaml");
  s.bed.bonds = true;
  s.bed.bond.formation_ratio = 1.05;
  s.bed.bond.ends_with_contact = true;
  MetricsSpec::Profiles pr;
  pr.x_lo = 0.06;
  pr.x_hi = 0.14;
  pr.y_lo = -0.05;
  pr.y_hi = 0.05;
  pr.stations = 3;
  pr.samples = 21;
  pr.wall_depth = 0.01;  // the walls read at 10 mm, within the blade's cut
  pr.flat_y_lo = -0.03;
  pr.flat_y_hi = 0.03;
  s.metrics.surface = pr;
  s.metrics.crushing_zone = RegionSpec{0.03, 0.18, -0.04, 0.04, 0.0, 0.03};
  return s;
}

TEST(RunFigures, TheTillagePicturesShowWhatTheMetricsMeasured) {
  const Scenario s = bonded_blade_pass();
  ScenarioRunner run(s);
  run_to_end(run);
  const auto metrics = run.metrics();
  const auto m = by_key(metrics);
  const nlohmann::ordered_json f = figure_data(run);

  // The steady window: from the first control tick at or after (1 - steady_fraction) of the pass
  // (the blade stays clear of the front wall's clearance), as long as load_window_s.
  const double from = (1.0 - s.metrics.steady_fraction) * s.run.tillage_time;
  const double first = f["load_window_s"][0].get<double>(), last = f["load_window_s"][1].get<double>();
  EXPECT_GE(first, from - 1e-9);
  EXPECT_LT(first, from + s.run.control_period);
  EXPECT_DOUBLE_EQ(last - first, m.at("load_window_s"));

  // Flatness: the sample standard deviation of each station's profile after the pass over
  // flatness_y, averaged; strip width: between the walls each station read.
  const auto& sp = f["surface_profiles"];
  const auto& pr = *s.metrics.surface;
  const double spacing = (pr.y_hi - pr.y_lo) / (pr.samples - 1);
  std::vector<double> flat, widths;
  for (const auto& st : sp["stations"]) {
    std::vector<double> core;
    for (int k = 0; k < pr.samples; ++k) {
      const double y = pr.y_lo + k * spacing;
      if (y >= pr.flat_y_lo - 1e-12 && y <= pr.flat_y_hi + 1e-12 && !st["after"][k].is_null()) core.push_back(st["after"][k].get<double>());
    }
    if (core.size() >= 2) flat.push_back(metrics::sample_std(core));
    if (!st["strip"].is_null()) widths.push_back(st["strip"][1].get<double>() - st["strip"][0].get<double>());
    // Before the pass the profile is the prepared bed's: its samples stand within a grain
    // diameter of the prepared surface.
    for (double h : finite(st["before"])) EXPECT_NEAR(h, run.bed().surface_height, 4.0 * s.particles.radius_mean);
  }
  ASSERT_FALSE(flat.empty());
  EXPECT_NEAR(1000.0 * metrics::mean(flat), m.at("surface_flatness_mm"), 1e-9);
  // The stations whose walls the metric could not read are the pictures' stations without a strip.
  EXPECT_EQ(static_cast<double>(sp["stations"].size() - widths.size()), m.at("strip_width_stations_unread"));
  if (!widths.empty()) {
    EXPECT_NEAR(1000.0 * metrics::mean(widths), m.at("strip_width_mm"), 1e-9);
  }

  // Bonds: every break of the pass is in the histogram along the bin, and the zone's slab rates
  // are those whose scatter is the crushing rate's error.
  const auto& b = f["bonds"];
  double counted = 0.0;
  for (double c : finite(b["breaks"])) counted += c;
  EXPECT_EQ(b["broken_in_pass"].get<double>(), m.at("bonds_broken"));
  EXPECT_EQ(counted, m.at("bonds_broken")) << "every bond broke inside the bin";
  const std::vector<double> rates = finite(b["slab_crushing_rate_pct"]);
  ASSERT_EQ(rates.size(), 5u);
  EXPECT_NEAR(metrics::standard_error(rates), m.at("crushing_rate_pct_sem"), 1e-9);

  // The PNGs, drawn from the folder's own files.
  const fs::path dir = fs::temp_directory_path() / ("tillage_figures_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  write_run_outputs(dir.string(), run, metrics);
  // particles.csv: each bond the pass broke is lost by both its grains.
  write_particles_csv(dir.string(), run);
  std::ifstream csv(dir / "particles.csv");
  std::string line;
  std::getline(csv, line);
  ASSERT_EQ(line.substr(line.rfind(',') + 1), "bonds_lost");
  double lost = 0.0;
  size_t rows = 0;
  while (std::getline(csv, line)) lost += std::stod(line.substr(line.rfind(',') + 1)), ++rows;
  EXPECT_EQ(rows, run.simulation().particles().size());
  EXPECT_EQ(lost, 2.0 * m.at("bonds_broken"));
  EXPECT_GT(lost, 0.0);
  std::ofstream(dir / "heap.png") << "left by an earlier run";
  std::string log;
  ASSERT_EQ(render_run_figures(dir.string(), &log), 0) << log;
  for (const char* png : {"loads.png", "surface.png", "bonds.png"}) EXPECT_TRUE(is_picture(dir / png)) << png << "\n" << log;
  EXPECT_FALSE(fs::exists(dir / "heap.png")) << "a picture this run does not draw is removed";
  EXPECT_FALSE(fs::exists(dir / "history.png"));
  fs::remove(dir / "figure_data.json");
  EXPECT_NE(render_run_figures(dir.string(), &log), 0) << "a folder without its figure data is refused";
  fs::remove_all(dir);
}

TEST(RunFigures, TheHeapPictureShowsTheFittedFlanks) {
  ScenarioRunner run(load_scenario(kRoot + "/tests/unit/fixtures/doe/tiny_repose.yaml"));
  run_to_end(run);
  const auto metrics = run.metrics();
  const auto m = by_key(metrics);
  ASSERT_TRUE(std::isfinite(m.at("angle_of_repose_deg"))) << "the tiny rig formed no heap";
  const nlohmann::ordered_json f = figure_data(run);
  const auto& azimuths = f["heap"]["azimuths"];
  ASSERT_EQ(azimuths.size(), 3u);
  for (size_t a = 0; a < azimuths.size(); ++a) {
    const double slope = azimuths[a]["slope"].get<double>();
    EXPECT_NEAR(std::atan(std::fabs(slope)) * 180.0 / M_PI, m.at("angle_of_repose_deg_azimuth_" + std::to_string(a + 1)), 1e-9);
  }
  EXPECT_DOUBLE_EQ(f["heap"]["angle_deg"].get<double>(), m.at("angle_of_repose_deg"));
  const fs::path dir = fs::temp_directory_path() / ("tillage_heap_figures_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  write_run_outputs(dir.string(), run, metrics);
  std::string log;
  ASSERT_EQ(render_run_figures(dir.string(), &log), 0) << log;
  EXPECT_TRUE(is_picture(dir / "heap.png")) << log;
  EXPECT_TRUE(is_picture(dir / "history.png")) << log;
  EXPECT_FALSE(fs::exists(dir / "loads.png"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tillage::scene
