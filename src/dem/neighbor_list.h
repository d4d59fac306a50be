// Half neighbour list (each pair once, j listed under the lower index i) built from a cell grid
// with a Verlet skin, rebuilt when any sphere has moved more than half the skin. Contact history
// lives beside the list entries and is carried across rebuilds and spatial re-sorting.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "dem/particles.h"

namespace tillage::dem {

class StateWriter;
class StateReader;

// Lateral (y) periodicity: particles live in [lo, lo + width); distances use the nearest image.
struct PeriodicY {
  bool enabled = false;
  double lo = 0.0, width = 0.0;
  // Nearest-image correction of a y difference.
  double wrap(double dy) const { return enabled ? dy - width * std::nearbyint(dy / width) : dy; }
  // The image of a y position inside [lo, lo + width) (enabled or not: the caller decides).
  double inside(double y) const { return y - width * std::floor((y - lo) / width); }
};

class NeighborList {
 public:
  // history_swap_sign: one entry per contact-history double, its factor when the pair's owner
  // changes at a rebuild (i and j trade places): -1 for a quantity of i relative to j, 1 for a
  // scalar (ContactModelSpec::history_swap_sign). Empty: no contact history.
  NeighborList(double skin, std::vector<double> history_swap_sign, PeriodicY periodic = {});
  const PeriodicY& periodic() const { return periodic_; }

  double skin() const { return skin_; }
  // Extra reach beyond touching (cohesive models); set before the first build.
  void set_interaction_range(double range) { range_ = range; }
  bool needs_rebuild(const Particles& p) const;
  // Order that sorts particles by cell (spatial locality). Cheap; call before a rebuild.
  std::vector<uint32_t> spatial_order(const Particles& p) const;
  // Builds the list. old_of_new maps each current index to its index at the previous build
  // (nullptr: unchanged order), so that contact history follows the particles.
  void build(const Particles& p, const std::vector<uint32_t>* old_of_new);

  size_t size() const { return offsets_.empty() ? 0 : offsets_.size() - 1; }
  const std::vector<uint32_t>& offsets() const { return offsets_; }
  const std::vector<uint32_t>& neighbors() const { return neighbors_; }
  std::vector<double>& history() { return history_; }
  int history_stride() const { return stride_; }
  long builds() const { return builds_; }
  size_t bytes() const;
  // Checkpoints: the pairs, their contact history and the positions of the last build (which
  // decide when the next one comes).
  void save_state(StateWriter& w) const;
  void load_state(const StateReader& r, size_t particles);

 private:
  struct Grid {
    Vec3 origin;
    double cell = 1.0;
    double cell_y = 1.0;  // = cell, or the period / ny when y is periodic
    int nx = 1, ny = 1, nz = 1;
    int cell_of(const Vec3& x) const;
  };
  // Cells no smaller than one contact's reach, grown until there are at most cells_per_particle
  // cells a particle (a sparse, spread-out scene must not ask for a grid the size of its box).
  Grid make_grid(const Particles& p, double cells_per_particle) const;
  // The steps of build(): the particles sorted into the grid's cells (cell_start_, cell_items_,
  // cell_index_, cell_spheres_); every pair within reach, as offsets and sorted neighbours; the
  // history of the pairs that were in the old list, carried to their new places.
  void bin_particles(const Particles& p, const Grid& g);
  void find_pairs(const Particles& p, const Grid& g, std::vector<uint32_t>& offsets, std::vector<uint32_t>& neighbors);
  void carry_history(const std::vector<uint32_t>& offsets, const std::vector<uint32_t>& neighbors,
                     const std::vector<uint32_t>* old_of_new, std::vector<double>& history) const;

  double skin_;
  PeriodicY periodic_;
  double range_ = 0.0;
  std::vector<double> swap_sign_;
  int stride_;
  long builds_ = 0;
  std::vector<uint32_t> offsets_, neighbors_;
  std::vector<double> history_;
  std::vector<Vec3> x_at_build_;
  // scratch reused between builds: the cells, the pairs each thread found, and the arrays of the
  // list before last (the next list is built in them)
  std::vector<uint32_t> cell_start_, cell_items_, cell_index_, pair_count_;
  // Each cell item's centre and radius beside it, in cell order: the pair search reads a row of
  // three cells as one run of memory instead of gathering x, radius and clump from the particles.
  struct CellSphere {
    double x, y, z, r;
  };
  std::vector<CellSphere> cell_spheres_;
  std::vector<std::vector<uint32_t>> thread_pairs_;
  std::vector<uint32_t> spare_offsets_, spare_neighbors_;
  std::vector<double> spare_history_;
};

}  // namespace tillage::dem
