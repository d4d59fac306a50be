#include "scene/memory_estimate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "dem/bonds.h"
#include "dem/clumps.h"
#include "dem/particles.h"

namespace tillage::scene {

namespace {

constexpr double kMiB = 1024.0 * 1024.0;
// A settled bed's packing fraction, and the neighbours a sphere touches in it: the upper end of
// what frictional beds settle at (docs/development.md, "Measurements behind code defaults").
constexpr double kPacking = 0.6;
constexpr double kTouching = 5.0;
// Share of the spheres in contact with the tools in one step, above what the scenes' passes touch
// (docs/development.md): an estimate that errs high refuses a run, one that errs low lets it die.
constexpr double kToolContactShare = 0.05;
// The program and its libraries (VTK's among them), rounded up from tillage_run --help's resident
// size (docs/development.md).
constexpr double kBaseBytes = 20.0 * kMiB;

// Half-list entries a sphere has with the others within `reach` of its surface: its touching
// neighbours, then the spheres of a bed of uniform density out to the cut-off, each pair once.
double half_list_entries(double r, double reach) {
  const double cut = (2.0 * r + reach) / r;  // in radii
  return 0.5 * (kTouching + kPacking * std::max(0.0, cut * cut * cut - 8.0));
}

}  // namespace

double MemoryEstimate::total() const {
  double t = 0.0;
  for (const auto& [name, bytes] : parts) t += bytes;
  return t;
}

std::string MemoryEstimate::describe() const {
  std::vector<std::pair<std::string, double>> sorted = parts;
  std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  std::ostringstream o;
  o.precision(3);
  for (size_t k = 0; k < sorted.size(); ++k) o << (k ? ", " : "") << sorted[k].first << " " << sorted[k].second / kMiB << " MiB";
  return o.str();
}

MemoryEstimate estimate_memory(const Scenario& s, int threads) {
  MemoryEstimate e;
  const ParticleSpec& ps = s.particles;
  // Spheres: each particle is one of the mix's shapes, a clump of that many spheres.
  double members = 0.0, clump_share = 0.0;
  for (const ShapeShare& sh : ps.shapes) {
    members += sh.share * static_cast<double>(dem::standard_clump(sh.shape, 1.0).radii.size());
    if (sh.shape != "sphere") clump_share += sh.share;
  }
  const double bodies = static_cast<double>(ps.count);
  const double n = bodies * members, clumps = bodies * clump_share;
  e.spheres = n;
  const double r_min = ps.radius_min > 0 ? ps.radius_min : std::max(1e-6, ps.radius_mean - 2 * ps.radius_std);
  const double r_max = ps.radius_max > 0 ? ps.radius_max : ps.radius_mean + 2 * ps.radius_std;
  const double r = ps.radius_mean;
  const double skin = s.sim.neighbor_skin > 0 ? s.sim.neighbor_skin : 0.3 * r_min;
  const double range = dem::interaction_range(s.sim.model, build_material_table(s), r_max);
  const double stride = s.sim.model.history_stride();
  const double entries = half_list_entries(r, range + skin) * n;
  e.neighbours_per_sphere = entries / std::max(n, 1.0);
  const double T = std::max(1, threads);

  // The particle arrays, an applied force among them when a scene sets one, and one array's
  // copy while they are re-sorted.
  e.parts.emplace_back("particles", n * (static_cast<double>(dem::Particles::bytes_per_sphere()) + sizeof(dem::Vec3)));
  if (clumps > 0)
    e.parts.emplace_back("clumps", clumps * (4 * sizeof(dem::Vec3) + sizeof(dem::Quat) + sizeof(double) + sizeof(dem::Vec3) + 4) +
                                       n * (4 + sizeof(dem::Vec3)));
  // The list at a rebuild: old and new offsets, neighbours and histories side by side, the
  // per-thread lists the new one is gathered from, the positions of the last build, and the
  // cell grid (at most 64 cells a sphere, fewer when the bin is smaller than that) with each
  // sphere's centre and radius in cell order.
  const double cell = 2.0 * r_max + range + skin;
  const double bin_cells = s.bin.length * s.bin.width * std::max(s.bin.depth, s.funnel.outlet_height + s.funnel.height) /
                           (cell * cell * cell);
  const double cells = std::min(64.0 * n + 64.0, bin_cells);
  e.parts.emplace_back("neighbour list", 2.0 * (4.0 * n + entries * (4.0 + 8.0 * stride)) + 4.0 * entries + 4.0 * n +
                                             n * sizeof(dem::Vec3) + 4.0 * (cells + 2.0 * n) + n * 4.0 * sizeof(double));
  // Thread 0 adds into the particles' own force and torque: the other threads have buffers.
  e.parts.emplace_back("force buffers", (T - 1.0) * n * 2.0 * sizeof(dem::Vec3));
  // Walls keep the spheres within reach of them (floor and sides of the bed), with history.
  const double bed_volume = n * (4.0 / 3.0 * dem::kPi * r * r * r) / kPacking;
  const double bed_height = bed_volume / (s.bin.length * s.bin.width);
  const double wall_area = s.bin.length * s.bin.width + 2.0 * (s.bin.length + s.bin.width) * bed_height;
  const double near_walls = std::min(n, n * wall_area * (r_max + skin + range) / bed_volume);
  double wall_bytes = 2.0 * near_walls * (4.0 + 8.0 * stride);
  if (s.bed.target_bulk_density > 0.0) wall_bytes += n * 8.0 * stride;  // the compaction plate keeps every sphere
  e.parts.emplace_back("walls", wall_bytes);
  if (s.bed.bonds) {
    // Bonds between the pairs within the formation distance (one list built to find them), a
    // flag each every step.
    const double bonds = half_list_entries(r, (s.bed.bond.formation_ratio - 1.0) * 2.0 * r) * n;
    e.parts.emplace_back("bonds", bonds * (sizeof(dem::Bond) + 1.0) + 4.0 * n + 4.0 * bonds + 4.0 * (cells + 2.0 * n));
  }
  if (s.kind == "tillage" || s.kind == "repose") {
    // Contacts of the spheres at the tools, each up to six, with history: last step's, this
    // step's and the per-thread lists they are gathered in.
    const double contacts = 4.0 + 6.0 * (sizeof(dem::Vec3) + 8.0 + 8.0 * std::max(1.0, stride));
    e.parts.emplace_back("tool contacts", 3.0 * kToolContactShare * n * (contacts + 48.0) + T * 8.0 * n * kToolContactShare);
  }
  // The prepared bed as bytes (encoded for the cache, or read from it) beside the scene.
  if (s.kind == "tillage") e.parts.emplace_back("bed copy", n * (static_cast<double>(dem::Particles::bytes_per_sphere()) + 24.0));
  // A checkpoint holds a copy of the state while it is written or read.
  double state = 0.0;
  for (const auto& [name, bytes] : e.parts)
    if (name == "particles" || name == "clumps" || name == "bonds") state += bytes;
  state += 4.0 * n + entries * (4.0 + 8.0 * stride) + n * sizeof(dem::Vec3) + 0.5 * wall_bytes;
  e.parts.emplace_back("checkpoint copy", state);
  // Metrics of the tilled bed: an index and a few flags a sphere.
  e.parts.emplace_back("metrics", 64.0 * n);
  // The time series: a row of at most 12 values every output interval.
  const double end = s.kind == "tillage" ? s.run.tillage_time : s.kind == "repose" ? s.run.settle_time + s.funnel.flow_time
                                                                                    : s.run.settle_time;
  e.parts.emplace_back("time series", (end / s.run.output_interval + 2.0) * (12.0 * 8.0 + 48.0));
  e.parts.emplace_back("program", kBaseBytes);
  return e;
}

double available_memory_bytes(std::string* source) {
  double limit = -1.0;
  std::string from;
  {
    std::ifstream in("/proc/meminfo");
    std::string key;
    double kb = 0.0;
    std::string unit;
    while (in >> key >> kb >> unit)
      if (key == "MemAvailable:") {
        limit = kb * 1024.0;
        from = "MemAvailable in /proc/meminfo";
      }
  }
  // cgroup v2: memory.max ("max" or bytes) less memory.current.
  std::ifstream max("/sys/fs/cgroup/memory.max"), current("/sys/fs/cgroup/memory.current");
  std::string m;
  double used = 0.0;
  if (max >> m && m != "max" && current >> used) {
    const double left = std::strtod(m.c_str(), nullptr) - used;
    if (limit < 0.0 || left < limit) {
      limit = left;
      from = "the cgroup's memory.max less memory.current";
    }
  }
  if (const char* env = std::getenv("TILLAGE_MEMORY_LIMIT_MB")) {
    const double mb = std::strtod(env, nullptr);
    if (mb > 0.0 && (limit < 0.0 || mb * kMiB < limit)) {
      limit = mb * kMiB;
      from = "TILLAGE_MEMORY_LIMIT_MB";
    }
  }
  if (source) *source = from.empty() ? "unknown (no /proc/meminfo)" : from;
  return limit;
}

void require_memory(const Scenario& s, int threads, double limit) {
  std::string source = "the given limit";
  if (limit < 0.0) limit = available_memory_bytes(&source);
  if (limit < 0.0) return;  // nothing to compare with
  const MemoryEstimate e = estimate_memory(s, threads);
  if (e.total() <= limit) return;
  char head[256];
  std::snprintf(head, sizeof head, "needs about %.0f MiB for %.0f spheres, more than the %.0f MiB available (%s)", e.total() / kMiB,
                e.spheres, limit / kMiB, source.c_str());
  throw dem::ConfigError("scenario " + s.name + " (profile " + s.profile + ") " + head + "; estimate: " + e.describe() +
                         ". Lower particles.count (or coarsen particles.radius_mean), or run it on a machine with more memory");
}

}  // namespace tillage::scene
