#include "scene/bed_preparation.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <cstdio>
#include <tuple>
#include <vector>
#include <filesystem>
#include <functional>
#include <sstream>

#include "dem/bed_file.h"
#include "dem/clumps.h"
#include "dem/contact_model_spec.h"
#include "metrics/bed_metrics.h"
#include "scene/scene_builder.h"

namespace tillage::scene {

namespace {
uint64_t fnv1a(const std::string& s) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

double surface(const dem::Particles& p, const BinSpec& b) {
  double r_max = 0.0;
  for (double r : p.radius) r_max = std::max(r_max, r);
  const double m = 2.0 * r_max;
  return metrics::surface_height(p, {dem::Vec3(m, -0.5 * b.width + m, 0), dem::Vec3(b.length - m, 0.5 * b.width - m, 0)},
                                 2.0 * r_max);
}
// The prepared bed's surface: on a ridged bed the furrow bottom, read from the resting grains over
// the middle of one furrow (where the bin holds it whole), so a bed loaded from the cache gives the
// height the preparation gave; else the whole bed's surface.
double bed_surface(const dem::Particles& p, const Scenario& s) {
  if (!s.bed.ridges) return surface(p, s.bin);
  const metrics::RidgeProfile& rp = *s.bed.ridges;
  double r_max = 0.0;
  for (double r : p.radius) r_max = std::max(r_max, r);
  const double m = 2.0 * r_max, half = 0.5 * s.bin.width;
  // Grains lean on a side wall, not on a periodic seam: only a wall keeps the margin.
  const double edge = s.bin.periodic_y ? half : half - m;
  // The furrow's middle nearest the bin's centre line, and the part of it inside the bin.
  double y = rp.crest_y + 0.5 * rp.spacing;
  while (y > half) y -= rp.spacing;
  while (y < -half) y += rp.spacing;
  double lo = std::max(y - 0.5 * rp.furrow_width + m, -edge), hi = std::min(y + 0.5 * rp.furrow_width - m, edge);
  if (hi - lo < m) {  // the bin cuts this furrow: take its other side, across the seam
    y += y > 0.0 ? -rp.spacing : rp.spacing;
    lo = std::max(y - 0.5 * rp.furrow_width + m, -edge);
    hi = std::min(y + 0.5 * rp.furrow_width - m, edge);
  }
  if (hi - lo < m)
    throw dem::ConfigError("bed.ridges.furrow_width = " + std::to_string(rp.furrow_width) +
                           " m leaves no furrow bottom inside the bin four grain radii wide");
  return metrics::surface_height(p, {dem::Vec3(m, lo, 0), dem::Vec3(s.bin.length - m, hi, 0)}, m);
}

// Layers by depth below the surface; their particles take the layer's material. A clump's members
// share their body's layer (the tag of its centre of mass); a seedling's stem keeps its material.
void tag_layers(dem::Simulation& sim, const Scenario& s, const std::function<double(const dem::Vec3&)>& depth_of) {
  dem::Particles& p = sim.particles();
  const auto layer_at = [&](double depth) -> int {
    for (size_t l = 0; l < s.bed.layers.size(); ++l)
      if (depth >= s.bed.layers[l].top_depth && depth < s.bed.layers[l].bottom_depth) return static_cast<int>(l);
    return -1;
  };
  for (size_t i = 0; i < p.size(); ++i) {
    if (p.clump[i] >= 0) continue;
    const int l = layer_at(depth_of(p.x[i]));
    if (l < 0) continue;
    p.layer[i] = static_cast<uint8_t>(l + 1);
    p.material[i] = static_cast<uint16_t>(sim.materials().index_of(s.bed.layers[l].material));
  }
  const int plant = s.markers && s.markers->seedlings ? sim.materials().index_of(s.markers->plant_material) : -1;
  const auto& c = sim.clumps();
  for (size_t k = 0; k < c.size(); ++k) {
    const uint32_t first = c.members[c.member_start[k]];
    if (p.material[first] == plant) continue;
    const int l = layer_at(depth_of(c.x[k]));
    for (uint32_t m = c.member_start[k]; m < c.member_start[k + 1]; ++m) {
      p.layer[c.members[m]] = static_cast<uint8_t>(l + 1);
      if (l >= 0) p.material[c.members[m]] = static_cast<uint16_t>(sim.materials().index_of(s.bed.layers[l].material));
    }
  }
}

// Cuts a settled flat bed down to the ridge profile whose crests stand at its surface: grains whose
// centre lies above the profile go. Returns the furrow bottom's height, the ridged bed's surface.
double cut_ridges(dem::Simulation& sim, const Scenario& s, double flat_surface) {
  const metrics::RidgeProfile& rp = *s.bed.ridges;
  const double furrow = flat_surface - rp.height;
  if (!(furrow > 0.0))
    throw dem::ConfigError("bed.ridges.height = " + std::to_string(rp.height) + " m exceeds the poured bed's surface (" +
                           std::to_string(flat_surface) + " m): pour more particles");
  const dem::Particles& p = sim.particles();
  std::vector<char> cut(p.size(), 0);
  for (size_t i = 0; i < p.size(); ++i) cut[i] = p.x[i].z() > furrow + rp.rise(p.x[i].y());
  sim.remove_particles(cut);
  return furrow;
}

// One stem per seedling along every crest inside the bin (MarkerSpec): a rigid column of spheres as
// wide as the soil's smallest grains, in a hole cut to its shape, standing on the crest.
void plant_seedlings(dem::Simulation& sim, const Scenario& s, const std::function<double(const dem::Vec3&)>& depth_of) {
  const MarkerSpec& m = *s.markers;
  const metrics::RidgeProfile& rp = *s.bed.ridges;
  const dem::Particles& p = sim.particles();
  double r = 1e9;
  for (double ri : p.radius) r = std::min(r, ri);
  std::vector<dem::Vec3> bases;  // where each stem meets the ground
  for (double yc = rp.crest_y - rp.spacing * std::floor((rp.crest_y + 0.5 * s.bin.width) / rp.spacing);
       yc < 0.5 * s.bin.width - 1e-12; yc += rp.spacing)
    for (double x = m.x_lo; x <= m.x_hi + 1e-12; x += m.seedling_spacing) {
      const double ground = depth_of(dem::Vec3(x, yc, 0.0));  // the profile's height at (x, yc)
      bases.emplace_back(x, yc, ground);
    }
  if (bases.empty()) throw dem::ConfigError("markers.seedlings: no crest lies inside the bin");
  const double length = m.root_depth + m.seedling_height;
  const int spheres = static_cast<int>(std::ceil(length / r)) + 1;
  std::vector<char> cut(p.size(), 0);
  for (const dem::Vec3& b : bases)
    for (size_t i = 0; i < p.size(); ++i) {
      const double across = std::hypot(p.x[i].x() - b.x(), p.x[i].y() - b.y());
      const double z = p.x[i].z();
      if (across < r + p.radius[i] && z > b.z() - m.root_depth - r - p.radius[i]) cut[i] = 1;
    }
  sim.remove_particles(cut);
  std::vector<dem::Vec3> centres;
  std::vector<double> radii(static_cast<size_t>(spheres), r);
  for (int k = 0; k < spheres; ++k) centres.emplace_back(0, 0, -0.5 * length + length * k / (spheres - 1));
  const dem::ClumpTemplate stem = dem::make_clump_template("seedling", centres, radii);
  // The template's principal frame may put the stem along any of its axes: turn that axis upright.
  dem::Vec3 along = stem.offsets.back() - stem.offsets.front();
  const dem::Quat upright = dem::Quat::FromTwoVectors(along.normalized(), dem::Vec3::UnitZ());
  const int plant = sim.materials().index_of(m.plant_material);
  const double density = sim.materials().material(plant).density;
  for (const dem::Vec3& b : bases)
    dem::add_clump(sim.particles(), sim.clumps(), stem, dem::Vec3(b.x(), b.y(), b.z() - m.root_depth + 0.5 * length), upright,
                   density, plant, 0);
  sim.initialize();
}

}  // namespace

std::string bed_cache_key(const Scenario& s) {
  std::ostringstream k;
  k.precision(17);
  k << "v" << dem::kBedFormatVersion << ";law" << dem::kContactLawRevision << ";prep" << kBedPreparationRevision << ";";
  for (const auto& m : s.materials)
    k << m.material.name << "," << m.material.density << "," << m.material.shear_modulus << "," << m.material.poisson << ";";
  for (const auto& i : s.interactions) {
    k << i.a << "-" << i.b;
    for (const auto& [key, value] : i.params.differing_from_defaults()) k << "," << key << "=" << value;
    k << ";";
  }
  k << s.sim.model.describe() << ";" << s.sim.dt << "," << s.sim.time_step.rayleigh_fraction << ";"
    << s.sim.gravity.transpose() << ";";
  k << s.bin.length << "," << s.bin.width << "," << s.bin.depth << "," << s.bin.wall_material << ";";
  const ParticleSpec& p = s.particles;
  k << p.material << "," << p.count << "," << p.radius_mean << "," << p.radius_std << "," << p.radius_min << ","
    << p.radius_max << "," << p.seed << ";";
  for (const auto& sh : p.shapes) k << sh.shape << ":" << sh.share << ";";
  for (const auto& l : s.bed.layers) k << l.name << "," << l.material << "," << l.top_depth << "," << l.bottom_depth << ";";
  k << s.bed.target_bulk_density << "," << s.bed.plate_speed << "," << s.bed.bonds << "," << s.bed.bond.normal_stiffness
    << "," << s.bed.bond.shear_stiffness << "," << s.bed.bond.critical_normal_stress << ","
    << s.bed.bond.critical_shear_stress << "," << s.bed.bond.disc_radius << "," << s.bed.bond.formation_ratio << ",";
  if (s.bed.bond_zone) {
    const RegionSpec& z = *s.bed.bond_zone;
    k << "zone" << z.x_lo << "," << z.x_hi << "," << z.y_lo << "," << z.y_hi << "," << z.top_depth << "," << z.bottom_depth << ",";
  }
  if (s.bed.ridges) {
    const metrics::RidgeProfile& r = *s.bed.ridges;
    k << "ridges" << r.spacing << "," << r.height << "," << r.crest_width << "," << r.furrow_width << "," << r.crest_y << ",";
  }
  if (s.markers && s.markers->seedlings) {
    const MarkerSpec& m = *s.markers;
    k << "seedlings" << m.x_lo << "," << m.x_hi << "," << m.seedling_spacing << "," << m.seedling_height << "," << m.root_depth << ","
      << m.plant_material << ",";
  }
  k
    << s.bed.layers_per_batch << "," << s.bed.tiles << ";" << s.run.settle_time << "," << s.run.rest_kinetic_energy;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a(k.str())));
  return hex;
}

namespace {

// A settling run reports its simulated time over the longest it may take.
std::function<void(double)> settling(const PrepareProgress& progress, const Scenario& s, const char* stage) {
  return [&progress, &s, stage](double t) {
    if (progress) progress(stage, std::min(1.0, t / s.run.settle_time));
  };
}

// kg of soil in the bin: free grains and clumps.
double bed_mass(const dem::Simulation& sim) {
  const dem::Particles& p = sim.particles();
  double mass = 0.0;
  for (size_t i = 0; i < p.size(); ++i)
    if (p.clump[i] < 0) mass += p.mass[i];
  for (double m : sim.clumps().mass) mass += m;
  return mass;
}

// kg/m3 of the prepared bed: its mass over the volume under its surface - on a ridged bed the
// furrow bottom `surface` plus the ridge profile above it, across the bin's width.
double bulk_density(const dem::Simulation& sim, const Scenario& s, double surface) {
  if (!s.bed.ridges) return bed_mass(sim) / (s.bin.length * s.bin.width * surface);
  const int n = 2000;  // midpoints across the width: the profile's flanks are straight
  double area = 0.0;
  for (int k = 0; k < n; ++k) area += surface + s.bed.ridges->rise(-0.5 * s.bin.width + (k + 0.5) * s.bin.width / n);
  return bed_mass(sim) / (s.bin.length * area * s.bin.width / n);
}

void load_cached_bed(dem::Simulation& sim, const Scenario& s, BedReport& rep) {
  dem::load_bed(sim, rep.cache_file);
  rep.from_cache = true;
  rep.settled = true;
  rep.surface_height = bed_surface(sim.particles(), s);
  rep.bonds = sim.bonds() ? sim.bonds()->bonds().size() : 0;
  rep.bulk_density = bulk_density(sim, s, rep.surface_height);
}

// A plate comes down from just above the surface until the bed under it is dense enough, holds
// there until the bed under it has come to rest, then withdraws and the bed relaxes under gravity.
// Held, the bed it leaves depends little on how fast it came down (docs/performance.md, "Beds").
void compact_bed(dem::Simulation& sim, const Scenario& s, double mass, BedReport& rep, const PrepareProgress& progress) {
  const dem::Particles& p = sim.particles();
  const double area = s.bin.length * s.bin.width;
  // Equal spheres pack at most to about 0.64 (random close packing); nothing denser is reachable.
  const double rho_p = sim.materials().material(sim.materials().index_of(s.particles.material)).density;
  if (s.bed.target_bulk_density > 0.64 * rho_p)
    throw dem::ConfigError("bed.compaction.target_bulk_density = " + std::to_string(s.bed.target_bulk_density) +
                           " kg/m3 exceeds random close packing of the particles (0.64 x " + std::to_string(rho_p) +
                           " = " + std::to_string(0.64 * rho_p) + " kg/m3)");
  dem::PlaneWall plate;
  plate.name = "compaction_plate";
  // Start clear of every grain: the median surface leaves some tops above it, and a plate placed
  // through a grain would push it out at once.
  double top = 0.0;
  for (size_t i = 0; i < p.size(); ++i) top = std::max(top, p.x[i].z() + p.radius[i]);
  plate.point = dem::Vec3(0, 0, top + 0.002);
  plate.normal = -dem::Vec3::UnitZ();
  plate.velocity = dem::Vec3(0, 0, -s.bed.plate_speed);
  plate.material = sim.materials().index_of(s.bin.wall_material);
  const int w = sim.walls().add(plate);
  // Compact frictionless so that the bed densifies by rearranging, not by squeezing soft grains
  // (the usual DEM practice); the scene's friction comes back before the bed relaxes.
  std::vector<std::tuple<int, int, dem::PairParameters>> saved;
  for (int a = 0; a < sim.materials().size(); ++a)
    for (int b = a; b < sim.materials().size(); ++b)
      if (sim.materials().has_pair(a, b)) {
        saved.emplace_back(a, b, sim.materials().pair_parameters(a, b));
        dem::PairParameters slip = sim.materials().pair_parameters(a, b);
        slip.set("friction", 0.0).set("rolling_friction", 0.0);
        sim.set_pair_parameters(a, b, slip);
      }
  sim.initialize();
  // The plate moves at a constant speed: the share of its way to the height of the target density
  // is the share of the stage done, so the time left at its pace is right from the start.
  const double start_height = plate.point.z(), way = start_height - mass / (area * s.bed.target_bulk_density);
  while (true) {
    sim.run(50);
    const double height = sim.walls().wall(w).point.z(), rho = mass / (area * height);
    if (progress) progress("compacting", way > 0.0 ? std::clamp((start_height - height) / way, 0.0, 1.0) : 1.0);
    if (rho >= s.bed.target_bulk_density) {
      rep.plate_bulk_density = rho;
      break;
    }
    if (rho > 0.7 * rho_p)  // the plate is crushing the particles into each other: stop
      throw dem::ConfigError("bed.compaction.target_bulk_density = " + std::to_string(s.bed.target_bulk_density) +
                             " kg/m3 is not reached before the plate crushes the bed (plate at " +
                             std::to_string(sim.walls().wall(w).point.z()) + " m): lower the target");
  }
  sim.walls().wall(w).velocity = dem::Vec3::Zero();
  rep.settled = settle(sim, s, settling(progress, s, "holding the plate")) && rep.settled;
  for (const auto& [a, b, pp] : saved) sim.set_pair_parameters(a, b, pp);
  sim.walls().wall(w).point.z() = 1e3;
  rep.settled = settle(sim, s, settling(progress, s, "settling after compaction")) && rep.settled;
}

// The master block of a tiled bed: the bin's cross-section turned a quarter turn - its length the
// bin's width between the same side walls, its width one tile of the bin's length, periodic - with
// the tile's share of the particles, so that copies laid end to end along the bin meet seamlessly.
// The bin's rear and front walls cut the grains whose centres lie within a radius of them (a mean
// radius over the bin's length at each end, 2 r / L of the count) and those are left out: the bed
// under the same surface holds the same packing, short of the grains a wall would have held.
Scenario master_block(const Scenario& s) {
  Scenario m = s;
  m.bin.length = s.bin.width;
  m.bin.width = s.bin.length / s.bed.tiles;
  m.bin.periodic_y = true;
  m.particles.count = static_cast<int>(std::lround(static_cast<double>(s.particles.count) / s.bed.tiles));
  m.bed.tiles = 1;
  return m;
}

// Pours the bin of `s` and, with a target density, compacts it; rep.settled says whether every
// stage came to rest.
void pour_and_compact(dem::Simulation& sim, const Scenario& s, BedReport& rep, const PrepareProgress& progress) {
  rep.settled = pour(sim, s, s.bed.layers_per_batch, progress);
  if (s.bed.target_bulk_density > 0.0) compact_bed(sim, s, bed_mass(sim), rep, progress);
}

// Pours (and compacts) the master block and lays bed.tiles copies of it along the bin, a quarter
// turn back: block (x, y) goes to bin (c w + y - lo, W/2 - x) for copy c, block width w and lo
// its periodic origin. A grain cut by the bin's rear or front wall, which the block does not have,
// is left out. Then the whole bed relaxes.
void pour_tiled(dem::Simulation& sim, const Scenario& s, BedReport& rep, const PrepareProgress& progress) {
  const Scenario m = master_block(s);
  std::unique_ptr<dem::Simulation> block = build_empty_simulation(m);
  pour_and_compact(*block, m, rep, progress);
  const dem::Particles& b = block->particles();
  const dem::PeriodicY& period = block->config().periodic_y;
  const double half = 0.5 * s.bin.width;
  dem::Particles& p = sim.particles();
  p.reserve(static_cast<size_t>(s.bed.tiles) * b.size());
  for (int c = 0; c < s.bed.tiles; ++c)
    for (size_t i = 0; i < b.size(); ++i) {
      const double along = c * period.width + (period.inside(b.x[i].y()) - period.lo);
      const double r = b.radius[i];
      if (along - r < 0.0 || along + r > s.bin.length) continue;
      p.add_sphere(dem::Vec3(along, half - b.x[i].x(), b.x[i].z()), r, sim.materials().material(b.material[i]).density,
                   b.material[i], 0);
    }
  sim.initialize();
  rep.settled = settle(sim, s, settling(progress, s, "relaxing the tiled bed")) && rep.settled;
}

// Ridges, seedlings, layer tags and bonds on the poured (and compacted) bed.
void shape_and_tag_bed(dem::Simulation& sim, const Scenario& s, BedReport& rep, const PrepareProgress& progress) {
  // Depth of a point below the bed's surface: on a ridged bed, below the ridge profile over the
  // furrow bottom, which is then the bed's surface.
  std::function<double(const dem::Vec3&)> depth_of = [&rep](const dem::Vec3& x) { return rep.surface_height - x.z(); };
  if (s.bed.ridges) {
    rep.surface_height = cut_ridges(sim, s, rep.surface_height);
    rep.settled = settle(sim, s, settling(progress, s, "settling the ridges")) && rep.settled;
    const metrics::RidgeProfile ridges = *s.bed.ridges;
    depth_of = [&rep, ridges](const dem::Vec3& x) { return rep.surface_height + ridges.rise(x.y()) - x.z(); };
    if (s.markers && s.markers->seedlings) {
      plant_seedlings(sim, s, depth_of);
      rep.settled = settle(sim, s, settling(progress, s, "settling the seedlings")) && rep.settled;
    }
  }
  tag_layers(sim, s, depth_of);
  if (!s.bed.bonds) return;
  if (s.bed.bond_zone) {
    const metrics::Box zone = region_box(*s.bed.bond_zone, rep.surface_height);
    rep.bonds = sim.form_bonds(zone.lo, zone.hi);
  } else {
    rep.bonds = sim.form_bonds();
  }
}

}  // namespace

BedReport prepare_bed(dem::Simulation& sim, const Scenario& s, const std::string& cache_dir, const PrepareProgress& progress) {
  BedReport rep;
  if (s.bed.bonds) sim.enable_bonds(s.bed.bond);
  const bool use_cache = s.bed.cache && !cache_dir.empty();
  if (use_cache) {
    rep.cache_file = (std::filesystem::path(cache_dir) / ("bed_" + bed_cache_key(s) + ".tsbed")).string();
    if (std::filesystem::exists(rep.cache_file)) {
      load_cached_bed(sim, s, rep);
      return rep;
    }
  }
  if (s.bed.tiles > 1) pour_tiled(sim, s, rep, progress);
  else pour_and_compact(sim, s, rep, progress);
  const double mass = bed_mass(sim);  // as poured (the density below is of these grains)
  dem::Particles& p = sim.particles();
  rep.surface_height = surface(p, s.bin);
  rep.bulk_density = mass / (s.bin.length * s.bin.width * rep.surface_height);
  shape_and_tag_bed(sim, s, rep, progress);
  p.x0 = p.x;  // where every particle started, for inversion, mixing and throw metrics
  rep.surface_height = bed_surface(p, s);  // as a load from the cache will read it
  if (s.bed.ridges) rep.bulk_density = bulk_density(sim, s, rep.surface_height);  // the ridged bed's, as the cache's
  sim.initialize();
  if (use_cache) {
    std::filesystem::create_directories(cache_dir);
    dem::save_bed(sim, rep.cache_file);
  }
  return rep;
}

SceneWithBed scene_with_bed(const Scenario& s, const std::string& cache_dir, const PrepareProgress& progress) {
  SceneWithBed out{build_empty_simulation(s), {}};
  out.report = prepare_bed(*out.sim, s, cache_dir, progress);
  if (out.report.from_cache) return out;
  const std::string bed = dem::encode_bed(*out.sim);
  out.sim = build_empty_simulation(s);
  if (s.bed.bonds) out.sim->enable_bonds(s.bed.bond);
  dem::decode_bed(*out.sim, bed, "(just prepared)");
  return out;
}

}  // namespace tillage::scene
