// Throughput benchmark of the DEM core (a benchmark, never a timed test). Options: tillage_bench
// --help (docs/cli.md).
// Scene "settled_bed": monodisperse spheres d = 10 mm, 2650 kg/m3, G = 1e6 Pa, nu = 0.3, e = 0.3,
// mu = 0.6, no rolling friction, no cohesion, gravity, a 0.5 x 0.25 m box with steel side and
// bottom walls (e and mu as between spheres), dt = 1e-4 s. The bed is settled untimed first, then
// `--steps` steps are timed. Prints one JSON object.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <nlohmann/json.hpp>
#include <string>
#include <unistd.h>
#include <algorithm>
#include <vector>

#include "dem/bed_file.h"
#include "dem/mesh.h"
#include "scene/runner.h"
#include "tools/cli.h"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace {

long peak_rss_bytes() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stol(line.substr(6)) * 1024;
  return -1;
}

// Seconds of each part of the timed steps (Simulation::step_costs), and the share of the whole.
nlohmann::ordered_json step_costs(const tillage::dem::Simulation& sim) {
  double total = 0.0;
  for (const auto& [part, seconds] : sim.step_costs()) total += seconds;
  nlohmann::ordered_json j;
  for (const auto& [part, seconds] : sim.step_costs())
    if (seconds > 0.0) j[part] = {{"s", seconds}, {"share_pct", total > 0.0 ? 100.0 * seconds / total : 0.0}};
  return j;
}

tillage::scene::Scenario settled_bed_scene(int particles) {
  using namespace tillage;
  scene::Scenario s;
  s.name = "settled_bed";
  dem::Material soil{"soil", 2650.0, 1e6, 0.3};
  dem::Material steel{"steel", 7850.0, 7.9e10, 0.3};
  s.materials = {{soil}, {steel}};
  dem::PairParameters pp;
  pp.set("restitution", 0.3).set("friction", 0.6);
  s.interactions = {{"soil", "soil", pp}, {"soil", "steel", pp}};
  s.sim.dt = 1e-4;
  s.sim.time_step.max_impact_speed = 3.0;
  s.bin = {0.5, 0.25, 1.0, "steel", true};
  s.particles.count = particles;
  s.particles.radius_mean = 0.005;
  s.particles.radius_min = s.particles.radius_max = 0.005;
  s.run.settle_time = 2.0;
  s.run.rest_kinetic_energy = 1e-6;
  // Spheres this soft (G = 1 MPa) landing from a 0.27 m batch, or deep in a 1.4 m bed, overlap
  // deeply by the model, not by an instability, so the guard's overlap bound is raised.
  s.sim.guard.max_overlap_fraction = 0.4;
  return s;
}

// Scene "tool_pass": the settled-bed material in a 0.8 x 0.4 m bin (50 000 spheres make a bed
// about 0.14 m deep); a flat blade 0.3 m wide, 10 mm thick, 100 mm into the bed, pulled at 1.6 m/s,
// steel (bench/liggghts/tool_pass.in runs the same blade in LIGGGHTS).
const tillage::dem::Vec3 kBladeSize(0.01, 0.3, 0.15);
const tillage::dem::Vec3 kBladeVelocity(1.6, 0.0, 0.0);
constexpr double kBladeDepth = 0.1;
constexpr long kBladeEntrySteps = 200;  // untimed: the blade enters the bed

// The blade's pose at the start: its front face just behind the bin's rear wall (x = 0), its bottom
// edge kBladeDepth under the bed's surface.
Eigen::Isometry3d blade_start(double surface) {
  Eigen::Isometry3d start = Eigen::Isometry3d::Identity();
  start.translation() = tillage::dem::Vec3(-0.6 * kBladeSize.x(), 0.0, surface - kBladeDepth + 0.5 * kBladeSize.z());
  return start;
}

struct ToolPassResult {
  double wall_s, tool_s, particle_steps_per_second;
  long contacts;
  double mean_draft_n;  // the soil's force against the pull, mean over the timed steps
  long neighbor_rebuilds;  // in the timed steps
  nlohmann::ordered_json step_costs;
};

ToolPassResult tool_pass(tillage::dem::Simulation& sim, const std::string& broad_phase, double surface, long steps) {
  using namespace tillage;
  dem::ToolSet& tools = sim.enable_tools(broad_phase);
  tools.set_query_cell(0.012);
  dem::ToolLinkSpec blade;
  blade.name = "blade";
  blade.mesh = dem::make_box(kBladeSize);
  blade.material = sim.materials().index_of("steel");
  tools.add(blade, std::make_shared<dem::LinearTrajectory>(blade_start(surface), kBladeVelocity, 0.0));
  sim.initialize();
  sim.run(kBladeEntrySteps);
  tools.seconds_in_tools = 0.0;
  sim.reset_step_costs();
  const long builds0 = sim.neighbor_list().builds();
  const auto t0 = std::chrono::steady_clock::now();
  long contacts = 0;
  double draft = 0.0;
  for (long k = 0; k < steps; ++k) {
    sim.step();
    contacts += tools.link(0).loads().contacts;
    draft -= tools.link(0).loads().force.x();
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return {wall, tools.seconds_in_tools, static_cast<double>(sim.particles().size()) * steps / wall, contacts / steps,
          draft / static_cast<double>(steps), sim.neighbor_list().builds() - builds0, step_costs(sim)};
}

// Scene "trimming": a scenario as written (only the sub-models it lists) against the same scenario
// with every slot switched on - JKR cohesion and rolling resistance where it had none (at zero
// strength, so the grains move alike), and bonds formed in the bed where it had none - timing the
// same number of steps of the run part from the same prepared bed. Costs, not metrics, compare.
void switch_everything_on(tillage::scene::Scenario& s) {
  auto& m = s.sim.model;
  if (m.cohesion == "none") m.cohesion = "jkr";
  if (m.rolling == "none") m.rolling = "constant_torque";
  if (!s.bed.bonds) s.bed.bonds = true;  // the default parameters: seed 001's bond
}

nlohmann::ordered_json time_run_part(const tillage::scene::Scenario& s, const std::string& bed_cache, long steps) {
  tillage::scene::ScenarioRunner r(s, bed_cache);
  r.prepare();
  const double dt = r.simulation().dt();
  const long start_steps = r.simulation().step_count();
  r.simulation().reset_step_costs();
  const auto t0 = std::chrono::steady_clock::now();
  r.advance_to(r.time() + static_cast<double>(steps) * dt);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const long done = r.simulation().step_count() - start_steps;
  nlohmann::ordered_json j;
  j["active_modules"] = r.active_modules();
  j["particles"] = r.simulation().particles().size();
  j["steps"] = done;
  j["wall_s"] = wall;
  j["particle_steps_per_second"] = static_cast<double>(r.simulation().particles().size()) * done / wall;
  j["core_bytes_per_particle"] = static_cast<double>(r.simulation().bytes()) / r.simulation().particles().size();
  j["step_cost"] = step_costs(r.simulation());
  return j;
}

int trimming(const std::string& path, const std::string& profile, const std::string& bed_cache, long steps, int threads) {
  tillage::scene::Scenario trimmed = tillage::scene::load_scenario(path, profile);
  if (threads > 0) trimmed.run.threads = threads;
  tillage::scene::Scenario full = trimmed;
  switch_everything_on(full);
  nlohmann::ordered_json j;
  j["scene"] = "trimming";
  j["scenario"] = trimmed.name;
  j["profile"] = trimmed.profile;
  j["trimmed"] = time_run_part(trimmed, bed_cache, steps);
  j["everything_on"] = time_run_part(full, bed_cache, steps);
  j["trimmed_speedup"] = j["trimmed"]["particle_steps_per_second"].get<double>() /
                         j["everything_on"]["particle_steps_per_second"].get<double>();
  j["peak_rss_bytes"] = peak_rss_bytes();
  std::cout << j.dump() << std::endl;
  return 0;
}

// Scene "bed_preparation": a scenario's bed prepared from nothing (no cache), each stage timed as
// the preparation names it to its progress line (a stage met again adds to its time).
int bed_preparation(const std::string& path, const std::string& profile, int threads) {
  using Clock = std::chrono::steady_clock;
  const tillage::scene::Scenario s = tillage::scene::load_scenario(path, profile);
  nlohmann::ordered_json stages = nlohmann::ordered_json::object();
  std::string current;
  const auto t0 = Clock::now();
  auto since = t0;
  const auto close_stage = [&](Clock::time_point now) {
    if (current.empty()) return;
    const double took = std::chrono::duration<double>(now - since).count();
    stages[current] = stages.value(current, 0.0) + took;
  };
  const auto progress = [&](const std::string& stage, double) {
    if (stage == current) return;
    const auto now = Clock::now();
    close_stage(now);
    if (!current.empty()) since = now;  // the first stage runs from the start
    current = stage;
  };
  const tillage::scene::SceneWithBed bed = tillage::scene::scene_with_bed(s, "", progress);
  const auto end = Clock::now();
  close_stage(end);
  nlohmann::ordered_json j;
  j["scene"] = "bed_preparation";
  j["scenario"] = s.name;
  j["profile"] = s.profile;
  j["particles"] = bed.sim->particles().size();
  j["threads"] = threads;
  j["wall_s"] = std::chrono::duration<double>(end - t0).count();
  j["stages_s"] = stages;
  j["settled"] = bed.report.settled;
  j["surface_height_mm"] = 1e3 * bed.report.surface_height;
  j["bulk_density_kg_m3"] = bed.report.bulk_density;
  j["bonds"] = bed.report.bonds;
  j["peak_rss_bytes"] = peak_rss_bytes();
  std::cout << j.dump() << std::endl;
  return 0;
}

// A bed as a LAMMPS/LIGGGHTS data file (atom_style granular: id type diameter density x y z), all
// spheres type 1, so the peer code times exactly the same configuration; type 2, declared with no
// atoms, is the walls' and the tool's steel. The box spans lo..hi.
void write_lammps_data(const tillage::dem::Simulation& sim, const std::string& path, const tillage::dem::Vec3& lo,
                       const tillage::dem::Vec3& hi) {
  std::ofstream f(path);
  f.precision(17);
  const auto& p = sim.particles();
  f << "tillage_bench bed\n\n" << p.size() << " atoms\n2 atom types\n\n"
    << lo.x() << " " << hi.x() << " xlo xhi\n" << lo.y() << " " << hi.y() << " ylo yhi\n"
    << lo.z() << " " << hi.z() << " zlo zhi\n\nAtoms\n\n";
  for (size_t i = 0; i < p.size(); ++i)
    f << i + 1 << " 1 " << 2 * p.radius[i] << " " << p.mass[i] / (4.0 / 3.0 * tillage::dem::kPi * std::pow(p.radius[i], 3))
      << " " << p.x[i].x() << " " << p.x[i].y() << " " << p.x[i].z() << "\n";
  if (!f) throw std::runtime_error("could not write " + path);
}

// The fields every benchmark result starts with, in this order (bench/run_bench.sh reads them).
nlohmann::ordered_json result_head(const std::string& scene, size_t particles, long steps, int threads) {
  nlohmann::ordered_json j;
  j["scene"] = scene;
  j["particles"] = particles;
  j["steps"] = steps;
  j["threads"] = threads;
  return j;
}

}  // namespace

int main(int argc, char** argv) {
  std::string scene_name = "settled_bed", broad_phase = "both", lammps_data, scenario_path, profile = "quick",
              bed_cache = "results/bed_cache", bed_file;
  int particles = 50000, threads = 0;
  long steps = 1000;
  tillage::tools::Cli cli("tillage_bench", "Throughput benchmarks of the DEM core; prints one JSON object (make bench).");
  CLI::App& app = cli.app();
  app.add_option("--scene", scene_name,
                 "settled_bed: monodisperse bed in a box; tool_pass: a blade through it; trimming: --scenario as written "
                 "against every sub-model on; bed_preparation: --scenario's bed prepared from nothing, stage by stage")
      ->check(CLI::IsMember({"settled_bed", "tool_pass", "trimming", "bed_preparation"}));
  app.add_option("--particles", particles, "spheres of the settled_bed and tool_pass scenes")->check(CLI::Range(1, 50000000));
  app.add_option("--steps", steps, "timed steps")->check(CLI::Range(1L, 1000000000L));
  app.add_option("--threads", threads, "OpenMP threads (0: all)")->check(CLI::Range(0, 1024));
  app.add_option("--broad-phase", broad_phase, "tool_pass: the tool broad phase timed")
      ->check(CLI::IsMember({"both", "bullet_bvh", "grid"}));
  app.add_option("--write-lammps-data", lammps_data,
                 "settled_bed, tool_pass: also write the settled bed as a LAMMPS data file (tool_pass: and the blade "
                 "at its start as FILE.blade.stl)");
  app.add_option("--bed", bed_file,
                 "settled_bed, tool_pass: the settled bed from this file when it exists (else poured and written "
                 "there), so that two builds time the same bed");
  app.add_option("--scenario", scenario_path, "trimming, bed_preparation: the scenario YAML");
  app.add_option("--profile", profile, "trimming, bed_preparation: the scenario's profile");
  app.add_option("--bed-cache", bed_cache, "trimming: folder of prepared beds ('' = none)");
  if (const auto code = cli.parse(argc, argv)) return *code;
  const bool of_scenario = scene_name == "trimming" || scene_name == "bed_preparation";
  if (of_scenario != !scenario_path.empty())
    return cli.usage_error("--scenario FILE goes with --scene trimming or bed_preparation (and only with them)");
#ifdef _OPENMP
  if (threads > 0) omp_set_num_threads(threads);
  threads = omp_get_max_threads();
#else
  threads = 1;
#endif
  return cli.run([&]() {
    if (scene_name == "trimming") return trimming(scenario_path, profile, bed_cache, steps, threads);
    if (scene_name == "bed_preparation") return bed_preparation(scenario_path, profile, threads);
    tillage::scene::Scenario s = settled_bed_scene(particles);
    if (scene_name == "tool_pass") {
      s.bin.length = 0.8;
      s.bin.width = 0.4;
    }
    // Pour in batches of 25 lattice layers (0.27 m) so tall beds do not land at several m/s.
    auto sim = tillage::scene::build_empty_simulation(s);
    const auto t_settle = std::chrono::steady_clock::now();
    const bool reuse = !bed_file.empty() && std::ifstream(bed_file).good();
    bool rested = true;
    if (reuse) {
      tillage::dem::load_bed(*sim, bed_file);
      if (sim->particles().size() != static_cast<size_t>(particles))
        throw tillage::dem::ConfigError("--bed " + bed_file + " holds " + std::to_string(sim->particles().size()) +
                                        " particles, not the --particles " + std::to_string(particles) + " of this scene");
      double x_max = 0.0;
      for (const auto& x : sim->particles().x) x_max = std::max(x_max, x.x());
      if (x_max < 0.9 * s.bin.length)  // a settled_bed bed (0.5 m) given to tool_pass (0.8 m)
        throw tillage::dem::ConfigError("--bed " + bed_file + " fills its bin to x = " + std::to_string(x_max) +
                                        " m, not this scene's " + std::to_string(s.bin.length) + " m: it is another scene's bed");
    } else {
      rested = tillage::scene::pour(*sim, s, 25);
      if (!bed_file.empty()) tillage::dem::save_bed(*sim, bed_file);
    }
    const double settle_s = reuse ? 0.0 : std::chrono::duration<double>(std::chrono::steady_clock::now() - t_settle).count();
    if (scene_name == "tool_pass") {
      // Both broad phases on the same settled bed (saved once, loaded for each).
      const std::string bed = "/tmp/tillage_bench_tool_pass_" + std::to_string(::getpid()) + ".tsbed";
      tillage::dem::save_bed(*sim, bed);
      double r_max = 0.0;
      for (double r : sim->particles().radius) r_max = std::max(r_max, r);
      double top = 0.0;
      {
        std::vector<double> z;
        for (size_t i = 0; i < sim->particles().size(); ++i) z.push_back(sim->particles().x[i].z() + r_max);
        std::sort(z.begin(), z.end());
        top = z[static_cast<size_t>(0.98 * (z.size() - 1))];
      }
      nlohmann::ordered_json j = result_head(scene_name, sim->particles().size(), steps, threads);
      j["bed_surface_m"] = top;
      j["bin"] = {{"length_m", s.bin.length}, {"width_m", s.bin.width}};
      const Eigen::Isometry3d start = blade_start(top);
      j["blade"] = {{"start_x_m", start.translation().x()}, {"bottom_z_m", top - kBladeDepth},
                    {"speed_m_s", kBladeVelocity.x()}, {"entry_steps", kBladeEntrySteps}};
      if (!lammps_data.empty()) {
        // The bed, and the blade at its start as an ASCII STL (LIGGGHTS' fix mesh/surface reads it).
        // LIGGGHTS refuses a mesh outside its box: the box holds the blade's travel, and reaches
        // below the floor when the bed is shallower than the blade's depth.
        const double z_lo = std::min(0.0, top - kBladeDepth - kBladeSize.x());
        write_lammps_data(*sim, lammps_data, tillage::dem::Vec3(-2.0 * kBladeSize.x(), -0.5 * s.bin.width, z_lo),
                          tillage::dem::Vec3(s.bin.length, 0.5 * s.bin.width, top + kBladeSize.z()));
        tillage::dem::TriangleMesh mesh = tillage::dem::make_box(kBladeSize);
        for (auto& v : mesh.vertices) v = start * v;
        tillage::dem::save_stl_ascii(mesh, lammps_data + ".blade.stl", "blade");
      }
      std::vector<std::string> phases =
          broad_phase == "both" ? std::vector<std::string>{"bullet_bvh", "grid"} : std::vector<std::string>{broad_phase};
      for (const auto& bp : phases) {
        auto run = tillage::scene::build_empty_simulation(s);
        tillage::dem::load_bed(*run, bed);
        const ToolPassResult r = tool_pass(*run, bp, top, steps);
        j[bp] = {{"wall_s", r.wall_s},
                 {"tool_s", r.tool_s},
                 {"tool_share_pct", 100.0 * r.tool_s / r.wall_s},
                 {"particle_steps_per_second", r.particle_steps_per_second},
                 {"mean_tool_contacts", r.contacts},
                 {"mean_draft_N", r.mean_draft_n},
                 {"neighbor_rebuilds", r.neighbor_rebuilds},
                 {"step_cost", r.step_costs}};
      }
      std::remove(bed.c_str());
      j["peak_rss_bytes"] = peak_rss_bytes();
      std::cout << j.dump() << std::endl;
      return 0;
    }
    if (!lammps_data.empty()) {
      double zmax = 0.0;
      for (size_t i = 0; i < sim->particles().size(); ++i)
        zmax = std::max(zmax, sim->particles().x[i].z() + sim->particles().radius[i]);
      write_lammps_data(*sim, lammps_data, tillage::dem::Vec3(0.0, -0.5 * s.bin.width, 0.0),
                        tillage::dem::Vec3(s.bin.length, 0.5 * s.bin.width, zmax + 0.05));
    }
    const long builds0 = sim->neighbor_list().builds();
    sim->reset_step_costs();
    const auto t0 = std::chrono::steady_clock::now();
    sim->run(steps);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    nlohmann::ordered_json j = result_head(scene_name, sim->particles().size(), steps, threads);
    j["wall_s"] = wall;
    j["particle_steps_per_second"] = static_cast<double>(sim->particles().size()) * steps / wall;
    j["peak_rss_bytes"] = peak_rss_bytes();
    j["peak_rss_bytes_per_particle"] = static_cast<double>(peak_rss_bytes()) / sim->particles().size();
    j["core_bytes_per_particle"] = static_cast<double>(sim->bytes()) / sim->particles().size();
    j["neighbor_rebuilds"] = sim->neighbor_list().builds() - builds0;
    j["settled"] = rested;
    j["settle_wall_s"] = settle_s;
    j["settle_sim_s"] = sim->time() - steps * sim->dt();
    j["step_cost"] = step_costs(*sim);
    std::cout << j.dump() << std::endl;
    return 0;
  });
}
