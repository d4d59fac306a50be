// Turns a Scenario into a ready Simulation: materials, bin walls and the generated particle mix.
#pragma once

#include <functional>
#include <memory>
#include <random>
#include <vector>

#include "dem/clumps.h"

#include "scene/scenario.h"

namespace tillage::scene {

std::unique_ptr<dem::Simulation> build_simulation(const Scenario& s);
// The same scene with no particles: materials and bin only, for a bed that is poured, loaded from
// a cache or decoded into it afterwards.
std::unique_ptr<dem::Simulation> build_empty_simulation(const Scenario& s);
// Hands out the scenario's particle mix (sizes, clump shapes in their shares, orientations) on a
// jittered lattice over the bin, deterministically per seed, in as many batches as wanted.
class ParticleSource {
 public:
  ParticleSource(const Scenario& s, const dem::MaterialTable& materials);
  // Adds up to `count` particles in lattice layers starting at z_bottom; returns how many.
  int insert(dem::Simulation& sim, int count, double z_bottom);
  int remaining() const { return spec_.count - next_; }
  int per_layer() const { return nx_ * ny_; }

 private:
  ParticleSpec spec_;
  BinSpec bin_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_;
  std::vector<int> shape_of_;
  std::vector<dem::ClumpTemplate> unit_;
  int material_ = 0, nx_ = 1, ny_ = 1, next_ = 0;
  double density_ = 0.0, bound_ = 1.0, spacing_ = 0.0;
};

// Inserts the whole particle mix at once above the bin floor.
void insert_particles(dem::Simulation& sim, const Scenario& s);
// What a long preparation says as it goes: the stage ("pouring", "settling", ...) and the share
// of it done, 0 to 1.
using PrepareProgress = std::function<void(const std::string& stage, double done)>;
// Pluviation: inserts layers_per_batch lattice layers just above the current bed, lets them land,
// and repeats, so no particle falls further than one batch height; the last batch settles to rest.
// A batch has landed when the mean kinetic energy per particle is below kLandedEnergyFactor x
// run.rest_kinetic_energy. Returns true if every batch landed and the last came to rest.
// `progress` hears the share of the particles poured after each batch.
bool pour(dem::Simulation& sim, const Scenario& s, int layers_per_batch, const PrepareProgress& progress = nullptr);
// Its grains have stopped falling and bouncing; what is left is the slow creep of a pile finding
// rest, which the next batch's landing would stir up again (docs/performance.md, "Beds").
inline constexpr double kLandedEnergyFactor = 100.0;
// Runs until the mean kinetic energy per particle drops below run.rest_kinetic_energy or
// run.settle_time passes; returns true if the bed came to rest.
bool settle(dem::Simulation& sim, const Scenario& s, const std::function<void(double)>& progress = nullptr);
// The same with another energy per particle (J) for rest.
bool settle_below(dem::Simulation& sim, const Scenario& s, double kinetic_energy_per_particle,
                  const std::function<void(double)>& progress = nullptr);

}  // namespace tillage::scene
