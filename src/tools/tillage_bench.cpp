// Throughput benchmark of the DEM core (a benchmark, never a timed test).
//   tillage_bench [--scene settled_bed] [--particles N] [--steps S] [--threads T]
// Scene "settled_bed": monodisperse spheres d = 10 mm, 2650 kg/m3, G = 1e6 Pa, nu = 0.3, e = 0.3,
// mu = 0.6, no rolling friction, no cohesion, gravity, a 0.5 x 0.25 m box with side and bottom
// walls, dt = 1e-4 s. The bed is settled untimed first, then `--steps` steps are timed.
// Prints one JSON object.
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "scene/runner.h"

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

tillage::scene::Scenario settled_bed_scene(int particles) {
  using namespace tillage;
  scene::Scenario s;
  s.name = "settled_bed";
  dem::Material soil{"soil", 2650.0, 1e6, 0.3};
  dem::Material steel{"steel", 7850.0, 7.9e10, 0.3};
  s.materials = {{soil}, {steel}};
  dem::PairParameters pp;
  pp.restitution = 0.3;
  pp.friction = 0.6;
  s.interactions = {{"soil", "soil", pp}, {"soil", "steel", pp}};
  s.sim.dt = 1e-4;
  s.sim.time_step.max_impact_speed = 3.0;
  s.bin = {0.5, 0.25, 1.0, "steel", true};
  s.particles.count = particles;
  s.particles.radius_mean = 0.005;
  s.particles.radius_min = s.particles.radius_max = 0.005;
  s.run.settle_time = 2.0;
  s.run.rest_kinetic_energy = 1e-6;
  // Spheres this soft (G = 1 MPa) landing from a 0.27 m batch, or deep in a 1.4 m bed, overlap by
  // up to ~20 %; that is the model, not an instability, so the guard's overlap bound is raised.
  s.sim.guard.max_overlap_fraction = 0.4;
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  std::string scene_name = "settled_bed";
  int particles = 50000, threads = 0;
  long steps = 1000;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) {
      std::cerr << "tillage_bench: " << a << " needs a value\n";
      return 2;
    }
    if (a == "--particles") particles = std::stoi(argv[++i]);
    else if (a == "--steps") steps = std::stol(argv[++i]);
    else if (a == "--threads") threads = std::stoi(argv[++i]);
    else if (a == "--scene") scene_name = argv[++i];
    else {
      std::cerr << "tillage_bench: unknown option " << a << "\n";
      return 2;
    }
  }
  if (scene_name != "settled_bed") {
    std::cerr << "tillage_bench: unknown scene '" << scene_name << "'; scenes: settled_bed\n";
    return 2;
  }
#ifdef _OPENMP
  if (threads > 0) omp_set_num_threads(threads);
  threads = omp_get_max_threads();
#else
  threads = 1;
#endif
  try {
    tillage::scene::Scenario s = settled_bed_scene(particles);
    // Pour in batches of 25 lattice layers (0.27 m) so tall beds do not land at several m/s.
    tillage::scene::Scenario empty = s;
    empty.particles.count = 0;
    auto sim = tillage::scene::build_simulation(empty);
    const auto t_settle = std::chrono::steady_clock::now();
    const bool rested = tillage::scene::pour(*sim, s, 25);
    const double settle_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_settle).count();
    const long builds0 = sim->neighbor_list().builds();
    const auto t0 = std::chrono::steady_clock::now();
    sim->run(steps);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    nlohmann::ordered_json j;
    j["scene"] = scene_name;
    j["particles"] = sim->particles().size();
    j["steps"] = steps;
    j["threads"] = threads;
    j["wall_s"] = wall;
    j["particle_steps_per_second"] = static_cast<double>(sim->particles().size()) * steps / wall;
    j["peak_rss_bytes"] = peak_rss_bytes();
    j["peak_rss_bytes_per_particle"] = static_cast<double>(peak_rss_bytes()) / sim->particles().size();
    j["core_bytes_per_particle"] = static_cast<double>(sim->bytes()) / sim->particles().size();
    j["neighbor_rebuilds"] = sim->neighbor_list().builds() - builds0;
    j["settled"] = rested;
    j["settle_wall_s"] = settle_s;
    j["settle_sim_s"] = sim->time() - steps * sim->dt();
    std::cout << j.dump() << std::endl;
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "tillage_bench: " << e.what() << "\n";
    return 1;
  }
}
