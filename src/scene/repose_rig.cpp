#include "scene/repose_rig.h"

#include "dem/state_archive.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace tillage::scene {

using dem::ConfigError;
using dem::Vec3;

dem::TriangleMesh make_funnel(double r0, double r1, double h, int segments, int rings) {
  if (segments < 3 || rings < 1) throw dem::ConfigError("funnel mesh: segments >= 3 and rings >= 1");
  dem::TriangleMesh m;
  for (int ring = 0; ring <= rings; ++ring) {
    const double z = h * ring / rings, r = r0 + (r1 - r0) * ring / rings;
    for (int k = 0; k < segments; ++k) {
      const double a = 2 * dem::kPi * k / segments;
      m.vertices.emplace_back(r * std::cos(a), r * std::sin(a), z);
    }
  }
  for (int ring = 0; ring < rings; ++ring)
    for (int k = 0; k < segments; ++k) {
      const uint32_t a = ring * segments + k, b = ring * segments + (k + 1) % segments;
      const uint32_t c = a + segments, d = b + segments;
      m.triangles.push_back({a, b, d});
      m.triangles.push_back({a, d, c});
    }
  m.finalize();
  return m;
}

int funnel_rings(double top_radius, double height, int segments) {
  return std::max(1, static_cast<int>(std::ceil(height / (2 * dem::kPi * top_radius / segments))));
}

ReposeRig::ReposeRig(const Scenario& s, dem::Simulation& sim) : s_(s), sim_(sim) {
  const FunnelSpec& f = s.funnel;
  axis_ = Vec3(0.5 * s.bin.length, 0.0, 0.0);
  const int steel = sim.materials().index_of(f.material);
  dem::ToolSet& tools = sim.enable_tools();
  dem::ToolLinkSpec funnel;
  funnel.name = "funnel";
  const int segments = 96;
  funnel.mesh = make_funnel(0.5 * f.outlet_diameter, 0.5 * f.top_diameter, f.height, segments,
                            funnel_rings(0.5 * f.top_diameter, f.height, segments));
  funnel.material = steel;
  Eigen::Isometry3d at = Eigen::Isometry3d::Identity();
  at.translation() = axis_ + Vec3(0, 0, f.outlet_height);
  tools.add(funnel, std::make_shared<dem::LinearTrajectory>(at, Vec3::Zero(), 0.0));
  dem::PlaneWall gate;
  gate.name = "funnel_gate";
  gate.point = axis_ + Vec3(0, 0, f.outlet_height);
  gate.normal = Vec3::UnitZ();
  gate.material = steel;
  gate_ = sim.walls().add(gate);

  // Fill: spheres of the scenario's size distribution on a lattice inside the frustum (clear of
  // its wall by one radius), lowest layers first, up to the particle count or the funnel's top.
  const ParticleSpec& ps = s.particles;
  const double r_hi = ps.radius_max > 0 ? ps.radius_max : ps.radius_mean + 2 * ps.radius_std;
  const double r_lo = ps.radius_min > 0 ? ps.radius_min : std::max(0.2 * ps.radius_mean, ps.radius_mean - 2 * ps.radius_std);
  std::mt19937_64 rng(ps.seed);
  std::normal_distribution<double> normal(ps.radius_mean, ps.radius_std);
  const double spacing = 2.05 * r_hi;
  const int material = sim.materials().index_of(ps.material);
  const double density = sim.materials().material(material).density;
  const double tan_wall = (0.5 * (f.top_diameter - f.outlet_diameter)) / f.height;
  for (double z = r_hi; z < f.height - r_hi && static_cast<int>(filled_) < ps.count; z += spacing) {
    const double wall_r = 0.5 * f.outlet_diameter + tan_wall * z;
    const double inner = wall_r - r_hi * std::sqrt(1 + tan_wall * tan_wall);  // clear of the sloping wall
    const int n = static_cast<int>(std::floor(inner / spacing));
    for (int i = -n; i <= n && static_cast<int>(filled_) < ps.count; ++i)
      for (int j = -n; j <= n && static_cast<int>(filled_) < ps.count; ++j) {
        const double x = i * spacing, y = j * spacing;
        if (std::hypot(x, y) > inner) continue;
        double r = ps.radius_std > 0 ? normal(rng) : ps.radius_mean;
        r = std::clamp(r, r_lo, r_hi);
        sim.particles().add_sphere(axis_ + Vec3(x, y, f.outlet_height + z), r, density, material);
        ++filled_;
      }
  }
  if (filled_ == 0) throw dem::ConfigError("funnel: no particle fits (outlet or particles too small/large)");
  sim.particles().x0 = sim.particles().x;
}

void ReposeRig::save_state(dem::StateWriter& w) const {
  w.value("rig.opened_at", opened_at_);
  w.value("rig.rested", static_cast<uint8_t>(rested_));
  w.value("rig.filled", static_cast<uint64_t>(filled_));
}

void ReposeRig::load_state(const dem::StateReader& r) {
  opened_at_ = r.get<double>("rig.opened_at");
  rested_ = r.get<uint8_t>("rig.rested") != 0;
  if (r.get<uint64_t>("rig.filled") != filled_)
    throw ConfigError(r.what() + ": the funnel was filled with " + std::to_string(r.get<uint64_t>("rig.filled")) +
                      " grains; this scenario fills it with " + std::to_string(filled_));
}

double ReposeRig::end_time() const { return s_.run.settle_time + s_.funnel.flow_time; }

bool ReposeRig::after_step() {
  const dem::Particles& p = sim_.particles();
  if (sim_.step_count() % 100 != 0) return rested_;
  const double ke = sim_.kinetic_energy() / static_cast<double>(p.size());
  if (opened_at_ < 0) {
    // Open the gate once the filled funnel has settled (or the settling time is up).
    if ((ke < s_.run.rest_kinetic_energy && sim_.time() > 0.05) || sim_.time() >= s_.run.settle_time) {
      sim_.walls().wall(gate_).point.z() = -1e3;  // out of the way, below the base plate
      opened_at_ = sim_.time();
    }
    return false;
  }
  rested_ = sim_.time() - opened_at_ > 0.2 && ke < s_.run.rest_kinetic_energy;
  return rested_;
}

std::optional<metrics::ReposeMeasurement> read_heap(const dem::Particles& heap, size_t filled, const dem::Vec3& axis,
                                                    double gravity, int azimuths) {
  if (heap.size() < 50 || static_cast<double>(heap.size()) < kMinDischargedShare * static_cast<double>(filled))
    return std::nullopt;
  try {
    return metrics::measure_repose(heap, axis, 0.0, gravity, azimuths);
  } catch (const dem::ConfigError&) {
    return std::nullopt;
  }
}

// The heap: what left the funnel (below its outlet); the rest stayed in it (arched or cohesive).
std::optional<metrics::ReposeMeasurement> ReposeRig::measure() const {
  return read_heap(heap_grains(), filled_, axis_, sim_.config().gravity.norm(), s_.funnel.azimuths);
}

dem::Particles ReposeRig::heap_grains() const {
  const dem::Particles& all = sim_.particles();
  dem::Particles heap;
  const double outlet = s_.funnel.outlet_height;
  for (size_t i = 0; i < all.size(); ++i)
    if (all.x[i].z() < outlet) heap.v[heap.add_sphere(all.x[i], all.radius[i], 1000.0, 0)] = all.v[i];
  return heap;
}

std::vector<Metric> ReposeRig::metrics() const {
  const dem::Particles& all = sim_.particles();
  const size_t discharged = heap_grains().size();
  std::vector<Metric> m{{"particles", static_cast<double>(all.size())},
                        {"discharged_pct", 100.0 * discharged / std::max<size_t>(1, all.size())},
                        {"gate_open_time_s", opened_at_},
                        {"heap_rested", rested_ ? 1.0 : 0.0},
                        {"rig_scale", s_.funnel.scale}};
  // Too little soil came out to stand as the rig's heap (it arched or stuck in the funnel): the run
  // still reports what happened, with no angle.
  const std::optional<metrics::ReposeMeasurement> r = measure();
  if (!r) {
    m.push_back({"angle_of_repose_deg", std::nan("")});
    return m;
  }
  m.push_back({"angle_of_repose_deg", r->angle_deg});
  for (size_t a = 0; a < r->per_azimuth_deg.size(); ++a)
    m.push_back({"angle_of_repose_deg_azimuth_" + std::to_string(a + 1), r->per_azimuth_deg[a]});
  m.push_back({"heap_height_mm", 1000.0 * r->heap_height});
  m.push_back({"heap_radius_mm", 1000.0 * r->heap_radius});
  return m;
}

}  // namespace tillage::scene
