#include "scene/scene_builder.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "dem/clumps.h"

namespace tillage::scene {

std::unique_ptr<dem::Simulation> build_simulation(const Scenario& s) {
  auto sim = std::make_unique<dem::Simulation>(build_material_table(s), s.sim);
  const int wall = sim->materials().index_of(s.bin.wall_material);
  const double L = s.bin.length, W = s.bin.width;
  auto add = [&](const std::string& name, const dem::Vec3& p, const dem::Vec3& n) {
    dem::PlaneWall w;
    w.name = name;
    w.point = p;
    w.normal = n;
    w.material = wall;
    sim->walls().add(w);
  };
  add("floor", dem::Vec3(0, 0, 0), dem::Vec3::UnitZ());
  add("rear", dem::Vec3(0, 0, 0), dem::Vec3::UnitX());
  add("front", dem::Vec3(L, 0, 0), -dem::Vec3::UnitX());
  add("right", dem::Vec3(0, -0.5 * W, 0), dem::Vec3::UnitY());
  add("left", dem::Vec3(0, 0.5 * W, 0), -dem::Vec3::UnitY());
  insert_particles(*sim, s);
  return sim;
}

void insert_particles(dem::Simulation& sim, const Scenario& s) {
  const ParticleSpec& ps = s.particles;
  const int mat = sim.materials().index_of(ps.material);
  const double density = sim.materials().material(mat).density;
  std::mt19937_64 rng(ps.seed);
  std::normal_distribution<double> normal(ps.radius_mean, ps.radius_std);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  // Shape of each particle, in exact proportions, then shuffled.
  std::vector<int> shape_of(static_cast<size_t>(ps.count));
  {
    size_t k = 0;
    for (size_t sh = 0; sh < ps.shapes.size(); ++sh) {
      const size_t n = sh + 1 == ps.shapes.size() ? shape_of.size() - k
                                                   : static_cast<size_t>(std::llround(ps.shapes[sh].share * ps.count));
      for (size_t c = 0; c < n && k < shape_of.size(); ++c) shape_of[k++] = static_cast<int>(sh);
    }
    std::shuffle(shape_of.begin(), shape_of.end(), rng);
  }
  // Unit templates (base radius 1) scaled per particle.
  std::vector<dem::ClumpTemplate> unit;
  double bound = 1.0;
  for (const auto& sh : ps.shapes) {
    unit.push_back(dem::standard_clump(sh.shape, 1.0));
    bound = std::max(bound, unit.back().bounding_radius);
  }
  const double spacing = 2.2 * bound * ps.radius_max;
  const int nx = std::max(1, static_cast<int>(std::floor(s.bin.length / spacing)));
  const int ny = std::max(1, static_cast<int>(std::floor(s.bin.width / spacing)));
  const double x0 = 0.5 * (s.bin.length - (nx - 1) * spacing);
  const double y0 = -0.5 * s.bin.width + 0.5 * (s.bin.width - (ny - 1) * spacing);
  auto& p = sim.particles();
  p.reserve(p.size() + static_cast<size_t>(ps.count));
  for (int k = 0; k < ps.count; ++k) {
    double r = ps.radius_mean;
    if (ps.radius_std > 0.0) {
      do r = normal(rng);
      while (r < ps.radius_min || r > ps.radius_max);
    }
    const int layer = k / (nx * ny), cell = k % (nx * ny);
    const double slack = 0.5 * (spacing - 2.0 * bound * r);
    const dem::Vec3 pos(x0 + (cell % nx) * spacing + slack * (2 * uni(rng) - 1),
                        y0 + (cell / nx) * spacing + slack * (2 * uni(rng) - 1),
                        0.5 * spacing + layer * spacing);
    const dem::ClumpTemplate& t = unit[static_cast<size_t>(shape_of[k])];
    if (t.offsets.size() == 1) {
      p.add_sphere(pos, r, density, mat, 0);
    } else {
      dem::ClumpTemplate scaled = t;
      for (auto& o : scaled.offsets) o *= r;
      for (auto& rr : scaled.radii) rr *= r;
      scaled.volume *= r * r * r;
      scaled.inertia_per_density *= std::pow(r, 5);
      scaled.bounding_radius *= r;
      // Uniform random orientation (Shoemake), from the scene's own generator.
      const double u1 = uni(rng), u2 = 2 * dem::kPi * uni(rng), u3 = 2 * dem::kPi * uni(rng);
      const dem::Quat q(std::sqrt(u1) * std::cos(u3), std::sqrt(1 - u1) * std::sin(u2), std::sqrt(1 - u1) * std::cos(u2),
                        std::sqrt(u1) * std::sin(u3));
      dem::add_clump(p, sim.clumps(), scaled, pos, q, density, mat, 0);
    }
  }
}

bool settle(dem::Simulation& sim, const Scenario& s, const std::function<void(double)>& progress) {
  const double n = static_cast<double>(sim.particles().size());
  bool rested = false;
  const double t0 = sim.time();
  sim.run_until(t0 + s.run.settle_time, [&] {
    if (progress) progress(sim.time() - t0);
    // Not at rest before the particles have had time to fall to the floor.
    rested = sim.time() - t0 > 0.05 && sim.kinetic_energy() / n < s.run.rest_kinetic_energy;
    return rested;
  });
  return rested;
}

}  // namespace tillage::scene
