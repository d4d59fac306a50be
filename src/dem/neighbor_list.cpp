#include "dem/neighbor_list.h"

#include "dem/state_archive.h"

#include <algorithm>
#include <cmath>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace tillage::dem {

namespace {
int thread_count() {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}
// Room for n elements in a reused array: one too small is released before the larger one is
// taken (never both at once), with an eighth to spare so that a list growing a little keeps it.
template <class T>
void make_room(std::vector<T>& v, size_t n) {
  if (v.capacity() >= n) return;
  std::vector<T>().swap(v);
  v.reserve(n + n / 8);
}
int thread_id() {
#ifdef _OPENMP
  return omp_get_thread_num();
#else
  return 0;
#endif
}
}  // namespace

NeighborList::NeighborList(double skin, std::vector<double> history_swap_sign, PeriodicY periodic)
    : skin_(skin),
      periodic_(periodic),
      swap_sign_(std::move(history_swap_sign)),
      stride_(static_cast<int>(swap_sign_.size())) {
  require_positive("neighbor_skin", skin);
  if (periodic_.enabled) require_positive("periodic width", periodic_.width);
}

bool NeighborList::needs_rebuild(const Particles& p) const {
  if (x_at_build_.size() != p.size()) return true;
  const double limit2 = 0.25 * skin_ * skin_;
  const long n = static_cast<long>(p.size());
  int moved = 0;
#pragma omp parallel for reduction(| : moved) schedule(static)
  for (long i = 0; i < n; ++i) {
    Vec3 d = p.x[i] - x_at_build_[i];
    d.y() = periodic_.wrap(d.y());  // a wrap across the boundary is not a displacement
    moved |= (d.squaredNorm() > limit2) ? 1 : 0;
  }
  return moved != 0;
}

int NeighborList::Grid::cell_of(const Vec3& x) const {
  const int ix = std::clamp(static_cast<int>((x.x() - origin.x()) / cell), 0, nx - 1);
  const int iy = std::clamp(static_cast<int>(std::floor((x.y() - origin.y()) / cell_y)), 0, ny - 1);
  const int iz = std::clamp(static_cast<int>((x.z() - origin.z()) / cell), 0, nz - 1);
  return (iz * ny + iy) * nx + ix;
}

NeighborList::Grid NeighborList::make_grid(const Particles& p, double cells_per_particle) const {
  Grid g;
  if (p.size() == 0) return g;
  Vec3 lo = p.x[0], hi = p.x[0];
  double r_max = 0.0;
  for (size_t i = 0; i < p.size(); ++i) {
    lo = lo.cwiseMin(p.x[i]);
    hi = hi.cwiseMax(p.x[i]);
    r_max = std::max(r_max, p.radius[i]);
  }
  g.cell = 2.0 * r_max + range_ + skin_;
  const Vec3 ext = hi - lo;
  // A position gone to infinity or NaN (a run that blew up between two guard checks) would never
  // let the cells below fit: stop here with what the guard would say.
  if (!ext.allFinite() || !std::isfinite(g.cell)) {
    size_t bad = 0;
    while (bad + 1 < p.size() && p.x[bad].allFinite() && std::isfinite(p.radius[bad])) ++bad;
    throw StabilityError("particle " + std::to_string(bad) + " (id " + std::to_string(p.id.empty() ? bad : p.id[bad]) +
                         ") has a position or radius that is not finite: the run blew up; lower the time step "
                         "(time_step.rayleigh_fraction) or check the contact parameters");
  }
  const double max_cells = cells_per_particle * static_cast<double>(p.size()) + 64.0;
  while (true) {
    const double cells = std::ceil(ext.x() / g.cell + 1e-9) * std::ceil(ext.y() / g.cell + 1e-9) *
                         std::ceil(ext.z() / g.cell + 1e-9);
    if (cells <= max_cells) break;
    g.cell *= 1.26;
  }
  g.origin = lo;
  g.nx = std::max(1, static_cast<int>(std::ceil(ext.x() / g.cell + 1e-9)));
  g.ny = std::max(1, static_cast<int>(std::ceil(ext.y() / g.cell + 1e-9)));
  if (periodic_.enabled) {
    // The y cells tile the period exactly, so neighbouring cells wrap around.
    g.ny = static_cast<int>(std::floor(periodic_.width / g.cell));
    if (g.ny < 3)
      throw ConfigError("periodic width " + std::to_string(periodic_.width) + " m is less than 3 neighbour cells of " +
                        std::to_string(g.cell) + " m: widen the bin or use walls");
    g.origin.y() = periodic_.lo;
    g.cell_y = periodic_.width / g.ny;
  } else {
    g.cell_y = g.cell;
  }
  g.nz = std::max(1, static_cast<int>(std::ceil(ext.z() / g.cell + 1e-9)));
  return g;
}

std::vector<uint32_t> NeighborList::spatial_order(const Particles& p) const {
  // Coarse cells are enough for memory locality. The order of the particles fixes the order of
  // the force sums, so it stays on the grid every recorded run was sorted on (4 cells a particle).
  const Grid g = make_grid(p, 4.0);
  const size_t n = p.size();
  const size_t cells = static_cast<size_t>(g.nx) * g.ny * g.nz;
  std::vector<uint32_t> count(cells + 1, 0), cell(n);
  for (size_t i = 0; i < n; ++i) {
    cell[i] = static_cast<uint32_t>(g.cell_of(p.x[i]));
    ++count[cell[i] + 1];
  }
  for (size_t c = 0; c < cells; ++c) count[c + 1] += count[c];
  std::vector<uint32_t> order(n);
  for (size_t i = 0; i < n; ++i) order[count[cell[i]]++] = static_cast<uint32_t>(i);
  return order;
}

void NeighborList::build(const Particles& p, const std::vector<uint32_t>* old_of_new) {
  // The pairs found, and their order (by index), do not depend on the cells; the cost does. Up to
  // 64 cells a particle keeps the cells at the contact reach when a few far-flung grains widen the
  // box around a dense heap (docs/development.md, "Measurements behind code defaults").
  // The new list is built in the arrays the list before last used, then the two trade places:
  // a rebuild reuses memory it already has instead of faulting in fresh pages.
  const Grid g = make_grid(p, 64.0);
  bin_particles(p, g);
  find_pairs(p, g, spare_offsets_, spare_neighbors_);
  carry_history(spare_offsets_, spare_neighbors_, old_of_new, spare_history_);
  offsets_.swap(spare_offsets_);
  neighbors_.swap(spare_neighbors_);
  history_.swap(spare_history_);
  x_at_build_ = p.x;
  ++builds_;
}

void NeighborList::bin_particles(const Particles& p, const Grid& g) {
  const size_t n = p.size();
  const size_t cells = static_cast<size_t>(g.nx) * g.ny * g.nz;
  cell_start_.assign(cells + 1, 0);
  cell_index_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    cell_index_[i] = static_cast<uint32_t>(g.cell_of(p.x[i]));
    ++cell_start_[cell_index_[i] + 1];
  }
  for (size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_items_.resize(n);
  std::vector<uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (size_t i = 0; i < n; ++i) cell_items_[fill[cell_index_[i]]++] = static_cast<uint32_t>(i);
  make_room(cell_spheres_, n);
  cell_spheres_.resize(n);
#pragma omp parallel for schedule(static)
  for (long k = 0; k < static_cast<long>(n); ++k) {
    const uint32_t j = cell_items_[k];
    cell_spheres_[k] = {p.x[j].x(), p.x[j].y(), p.x[j].z(), p.radius[j]};
  }
}

void NeighborList::find_pairs(const Particles& p, const Grid& g, std::vector<uint32_t>& offsets,
                              std::vector<uint32_t>& neighbors) {
  const size_t n = p.size();
  const int threads = thread_count();
  std::vector<std::vector<uint32_t>>& local = thread_pairs_;
  if (static_cast<int>(local.size()) < threads) local.resize(threads);
  std::vector<uint32_t>& count = pair_count_;
  count.assign(n, 0);
  const double reach = range_ + skin_;
#pragma omp parallel
  {
    std::vector<uint32_t>& out = local[thread_id()];
    out.clear();
#pragma omp for schedule(static)
    for (long li = 0; li < static_cast<long>(n); ++li) {
      const uint32_t i = static_cast<uint32_t>(li);
      const int c = static_cast<int>(cell_index_[i]);
      const int ix = c % g.nx, iy = (c / g.nx) % g.ny, iz = c / (g.nx * g.ny);
      // The cells x-1, x, x+1 of a row follow each other in cell order: one run of items each row.
      const int x_lo = std::max(ix - 1, 0), x_hi = std::min(ix + 1, g.nx - 1);
      const Vec3& xi = p.x[i];
      const double ri_reach = p.radius[i] + reach;
      const int32_t clump_i = p.clump[i];
      const size_t before = out.size();
      for (int dz = -1; dz <= 1; ++dz) {
        const int z = iz + dz;
        if (z < 0 || z >= g.nz) continue;
        for (int dy = -1; dy <= 1; ++dy) {
          int y = iy + dy;
          if (periodic_.enabled) y = (y + g.ny) % g.ny;
          else if (y < 0 || y >= g.ny) continue;
          const int row = (z * g.ny + y) * g.nx;
          const uint32_t end = cell_start_[row + x_hi + 1];
          for (uint32_t k = cell_start_[row + x_lo]; k < end; ++k) {
            const uint32_t j = cell_items_[k];
            if (j <= i) continue;
            const CellSphere& s = cell_spheres_[k];
            const double cut = ri_reach + s.r;
            const double dxx = s.x - xi.x(), dyy = periodic_.wrap(s.y - xi.y()), dzz = s.z - xi.z();
            if (dxx * dxx + dyy * dyy + dzz * dzz >= cut * cut) continue;
            if (clump_i >= 0 && clump_i == p.clump[j]) continue;  // rigid: no internal contacts
            out.push_back(j);
          }
        }
      }
      count[i] = static_cast<uint32_t>(out.size() - before);
      // Neighbours sorted by index: deterministic order and a binary-searchable history.
      std::sort(out.begin() + static_cast<long>(before), out.end());
    }
  }
  make_room(offsets, n + 1);
  offsets.assign(n + 1, 0);
  for (size_t i = 0; i < n; ++i) offsets[i + 1] = offsets[i] + count[i];
  make_room(neighbors, offsets[n]);
  neighbors.resize(offsets[n]);
  size_t pos = 0;
  for (int t = 0; t < threads; ++t) {
    std::copy(local[t].begin(), local[t].end(), neighbors.begin() + static_cast<long>(pos));
    pos += local[t].size();
  }
}

void NeighborList::carry_history(const std::vector<uint32_t>& offsets, const std::vector<uint32_t>& neighbors,
                                 const std::vector<uint32_t>* old_of_new, std::vector<double>& history) const {
  const size_t n = offsets.size() - 1;
  make_room(history, static_cast<size_t>(offsets[n]) * stride_);
  history.assign(static_cast<size_t>(offsets[n]) * stride_, 0.0);
  if (stride_ == 0 || neighbors_.empty()) return;
  const size_t old_n = offsets_.size() - 1;
#pragma omp parallel for schedule(static)
  for (long li = 0; li < static_cast<long>(n); ++li) {
    const uint32_t i = static_cast<uint32_t>(li);
    const uint32_t oi = old_of_new ? (*old_of_new)[i] : i;
    for (uint32_t k = offsets[i]; k < offsets[i + 1]; ++k) {
      const uint32_t j = neighbors[k];
      const uint32_t oj = old_of_new ? (*old_of_new)[j] : j;
      const uint32_t owner = std::min(oi, oj), other = std::max(oi, oj);
      if (owner >= old_n) continue;
      const auto b = neighbors_.begin() + offsets_[owner];
      const auto e = neighbors_.begin() + offsets_[owner + 1];
      const auto it = std::lower_bound(b, e, other);
      if (it == e || *it != other) continue;
      const size_t src = static_cast<size_t>(it - neighbors_.begin()) * stride_;
      // The owner changed: each entry transforms as its sub-model says.
      const bool swapped = oi != owner;
      for (int s = 0; s < stride_; ++s)
        history[static_cast<size_t>(k) * stride_ + s] = (swapped ? swap_sign_[s] : 1.0) * history_[src + s];
    }
  }
}

void NeighborList::save_state(StateWriter& w) const {
  w.array("neighbors.offsets", offsets_);
  w.array("neighbors.list", neighbors_);
  w.array("neighbors.history", history_);
  w.array("neighbors.x_at_build", x_at_build_);
  w.value("neighbors.builds", static_cast<int64_t>(builds_));
}

void NeighborList::load_state(const StateReader& r, size_t n) {
  std::vector<uint32_t> offsets, neighbors;
  std::vector<double> history;
  std::vector<Vec3> x_at_build;
  r.array("neighbors.offsets", offsets);
  r.array("neighbors.list", neighbors);
  r.array("neighbors.history", history);
  r.array("neighbors.x_at_build", x_at_build);
  // A list that does not fit the particles would send the force loop outside the arrays.
  bool fits = offsets.size() == n + 1 && offsets.front() == 0 && offsets.back() == neighbors.size() &&
              history.size() == neighbors.size() * static_cast<size_t>(stride_) && x_at_build.size() == n;
  for (size_t i = 0; fits && i < n; ++i) {
    fits = offsets[i] <= offsets[i + 1];
    for (uint32_t k = offsets[i]; fits && k < offsets[i + 1]; ++k)
      fits = neighbors[k] > i && neighbors[k] < n && (k == offsets[i] || neighbors[k - 1] < neighbors[k]);
  }
  if (!fits) throw ConfigError(r.what() + " is corrupted: its neighbour list does not fit " + std::to_string(n) + " particles");
  offsets_.swap(offsets);
  neighbors_.swap(neighbors);
  history_.swap(history);
  x_at_build_.swap(x_at_build);
  builds_ = r.get<int64_t>("neighbors.builds");
}

size_t NeighborList::bytes() const {
  size_t thread_pairs = 0;
  for (const auto& t : thread_pairs_) thread_pairs += t.capacity() * 4;
  return (offsets_.capacity() + spare_offsets_.capacity() + neighbors_.capacity() + spare_neighbors_.capacity()) * 4 +
         (history_.capacity() + spare_history_.capacity()) * 8 + x_at_build_.capacity() * sizeof(Vec3) +
         (cell_start_.capacity() + cell_items_.capacity() + cell_index_.capacity() + pair_count_.capacity()) * 4 +
         cell_spheres_.capacity() * sizeof(CellSphere) + thread_pairs;
}

}  // namespace tillage::dem
