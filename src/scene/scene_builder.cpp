#include "scene/scene_builder.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "dem/clumps.h"

namespace tillage::scene {

std::unique_ptr<dem::Simulation> build_empty_simulation(const Scenario& s) {
  Scenario no_particles = s;
  no_particles.particles.count = 0;
  return build_simulation(no_particles);
}

std::unique_ptr<dem::Simulation> build_simulation(const Scenario& s) {
  dem::SimulationConfig cfg = s.sim;
  if (s.bin.periodic_y) cfg.periodic_y = {true, -0.5 * s.bin.width, s.bin.width};
  auto sim = std::make_unique<dem::Simulation>(build_material_table(s), cfg);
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
  if (!s.bin.periodic_y) {  // a periodic strip has no side walls
    add("right", dem::Vec3(0, -0.5 * W, 0), dem::Vec3::UnitY());
    add("left", dem::Vec3(0, 0.5 * W, 0), -dem::Vec3::UnitY());
  }
  insert_particles(*sim, s);
  return sim;
}

ParticleSource::ParticleSource(const Scenario& s, const dem::MaterialTable& materials)
    : spec_(s.particles), bin_(s.bin), rng_(s.particles.seed), normal_(spec_.radius_mean, spec_.radius_std) {
  // Unset limits truncate the normal distribution at two standard deviations.
  if (spec_.radius_min <= 0.0) spec_.radius_min = std::max(1e-6, spec_.radius_mean - 2.0 * spec_.radius_std);
  if (spec_.radius_max <= 0.0) spec_.radius_max = spec_.radius_mean + 2.0 * spec_.radius_std;
  if (!(spec_.radius_min <= spec_.radius_mean && spec_.radius_mean <= spec_.radius_max))
    throw dem::ConfigError("particles: need radius_min <= radius_mean <= radius_max");
  material_ = materials.index_of(spec_.material);
  density_ = materials.material(material_).density;
  // Shape of each particle, in exact proportions, then shuffled.
  shape_of_.resize(static_cast<size_t>(spec_.count));
  size_t k = 0;
  for (size_t sh = 0; sh < spec_.shapes.size(); ++sh) {
    const size_t n = sh + 1 == spec_.shapes.size() ? shape_of_.size() - k
                                                    : static_cast<size_t>(std::llround(spec_.shapes[sh].share * spec_.count));
    for (size_t c = 0; c < n && k < shape_of_.size(); ++c) shape_of_[k++] = static_cast<int>(sh);
  }
  std::shuffle(shape_of_.begin(), shape_of_.end(), rng_);
  // Unit templates (base radius 1) scaled per particle.
  double bound = 1.0;
  for (const auto& sh : spec_.shapes) {
    unit_.push_back(dem::standard_clump(sh.shape, 1.0));
    bound = std::max(bound, unit_.back().bounding_radius);
  }
  bound_ = bound;
  spacing_ = 2.2 * bound * spec_.radius_max;
  nx_ = std::max(1, static_cast<int>(std::floor(bin_.length / spacing_)));
  ny_ = std::max(1, static_cast<int>(std::floor(bin_.width / spacing_)));
}

int ParticleSource::insert(dem::Simulation& sim, int count, double z_bottom) {
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  const double x0 = 0.5 * (bin_.length - (nx_ - 1) * spacing_);
  const double y0 = -0.5 * bin_.width + 0.5 * (bin_.width - (ny_ - 1) * spacing_);
  auto& p = sim.particles();
  count = std::min(count, remaining());
  p.reserve(p.size() + static_cast<size_t>(count));
  for (int n = 0; n < count; ++n, ++next_) {
    double r = spec_.radius_mean;
    if (spec_.radius_std > 0.0) {
      do r = normal_(rng_);
      while (r < spec_.radius_min || r > spec_.radius_max);
    }
    const int layer = n / (nx_ * ny_), cell = n % (nx_ * ny_);
    const double slack = 0.5 * (spacing_ - 2.0 * bound_ * r);
    const dem::Vec3 pos(x0 + (cell % nx_) * spacing_ + slack * (2 * uni(rng_) - 1),
                        y0 + (cell / nx_) * spacing_ + slack * (2 * uni(rng_) - 1),
                        z_bottom + 0.5 * spacing_ + layer * spacing_);
    const dem::ClumpTemplate& t = unit_[static_cast<size_t>(shape_of_[static_cast<size_t>(next_)])];
    if (t.offsets.size() == 1) {
      p.add_sphere(pos, r, density_, material_, 0);
    } else {
      dem::ClumpTemplate scaled = t;
      for (auto& o : scaled.offsets) o *= r;
      for (auto& rr : scaled.radii) rr *= r;
      scaled.volume *= r * r * r;
      scaled.inertia_per_density *= std::pow(r, 5);
      scaled.bounding_radius *= r;
      // Uniform random orientation (Shoemake), from the scene's own generator.
      const double u1 = uni(rng_), u2 = 2 * dem::kPi * uni(rng_), u3 = 2 * dem::kPi * uni(rng_);
      const dem::Quat q(std::sqrt(u1) * std::cos(u3), std::sqrt(1 - u1) * std::sin(u2), std::sqrt(1 - u1) * std::cos(u2),
                        std::sqrt(u1) * std::sin(u3));
      dem::add_clump(p, sim.clumps(), scaled, pos, q, density_, material_, 0);
    }
  }
  return count;
}

void insert_particles(dem::Simulation& sim, const Scenario& s) {
  ParticleSource source(s, sim.materials());
  source.insert(sim, source.remaining(), 0.0);
}

bool pour(dem::Simulation& sim, const Scenario& s, int layers_per_batch, const PrepareProgress& progress) {
  if (layers_per_batch < 1) throw dem::ConfigError("pour: layers_per_batch must be >= 1");
  ParticleSource source(s, sim.materials());
  bool rested = true;
  while (source.remaining() > 0) {
    double top = 0.0;
    for (size_t i = 0; i < sim.particles().size(); ++i)
      top = std::max(top, sim.particles().x[i].z() + sim.particles().radius[i]);
    source.insert(sim, layers_per_batch * source.per_layer(), top);
    sim.initialize();
    const double energy = source.remaining() > 0 ? kLandedEnergyFactor * s.run.rest_kinetic_energy : s.run.rest_kinetic_energy;
    rested = settle_below(sim, s, energy) && rested;
    if (progress) progress("pouring", 1.0 - static_cast<double>(source.remaining()) / std::max(1, s.particles.count));
  }
  return rested;
}

bool settle(dem::Simulation& sim, const Scenario& s, const std::function<void(double)>& progress) {
  return settle_below(sim, s, s.run.rest_kinetic_energy, progress);
}

bool settle_below(dem::Simulation& sim, const Scenario& s, double kinetic_energy_per_particle,
                  const std::function<void(double)>& progress) {
  const double n = static_cast<double>(sim.particles().size());
  bool rested = false;
  const double t0 = sim.time();
  sim.run_until(t0 + s.run.settle_time, [&] {
    if (progress) progress(sim.time() - t0);
    // Not at rest before the particles have had time to fall to the floor.
    rested = sim.time() - t0 > 0.05 && sim.kinetic_energy() / n < kinetic_energy_per_particle;
    return rested;
  });
  return rested;
}

}  // namespace tillage::scene
