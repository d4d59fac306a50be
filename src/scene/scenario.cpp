#include "scene/scenario.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "dem/clumps.h"
#include "config/overrides.h"
#include "config/yaml_reader.h"

namespace tillage::scene {

using config::YamlReader;
using dem::ConfigError;

namespace {

void parse_contact_model(YamlReader& r, dem::ContactModelSpec& m) {
  m.normal = r.text("normal", m.normal);
  m.cohesion = r.text("cohesion", m.cohesion);
  m.damping = r.text("damping", m.damping);
  m.tangential = r.text("tangential", m.tangential);
  m.rolling = r.text("rolling", m.rolling);
  r.finish();
  try {
    m.validate();
  } catch (const ConfigError& e) {
    throw ConfigError(r.path() + ": " + e.what());
  }
}

void parse_time_step(YamlReader& r, dem::SimulationConfig& c) {
  c.dt = r.number("dt", 0.0, 0.0, 1.0);
  c.time_step.rayleigh_fraction = r.number("rayleigh_fraction", c.time_step.rayleigh_fraction, 1e-4, 2.0);
  c.time_step.max_rayleigh_fraction = r.number("max_rayleigh_fraction", c.time_step.max_rayleigh_fraction, 1e-4, 2.0);
  c.time_step.max_impact_speed = r.number("max_impact_speed", c.time_step.max_impact_speed, 1e-3, 1e3);
  c.time_step.min_steps_per_contact = r.number("min_steps_per_contact", c.time_step.min_steps_per_contact, 1.0, 1e4);
  c.time_step.allow_unsafe = r.boolean("allow_unsafe", false);
  r.finish();
}

void parse_guard(YamlReader& r, dem::GuardConfig& g) {
  g.check_interval = r.integer("check_interval", g.check_interval, 1, 1000000);
  g.max_overlap_fraction = r.number("max_overlap_fraction", g.max_overlap_fraction, 1e-4, 1.0);
  g.max_speed = r.number("max_speed", g.max_speed, 1e-3, 1e5);
  g.max_kinetic_energy = r.number("max_kinetic_energy", g.max_kinetic_energy, 0.0, 1e12);
  r.finish();
}

void parse_particles(YamlReader r, ParticleSpec& p) {
  p.material = r.text("material", p.material);
  p.count = r.integer("count", p.count, 1, 50000000);
  p.radius_mean = r.number("radius_mean", 1e-5, 1.0);
  p.radius_std = r.number("radius_std", 0.0, 0.0, 1.0);
  p.radius_min = r.number("radius_min", 0.0, 0.0, 1.0);
  p.radius_max = r.number("radius_max", 0.0, 0.0, 1.0);
  p.seed = static_cast<unsigned>(r.integer("seed", 1, 0, 2147483647));
  if (r.has("shapes")) {
    p.shapes.clear();
    double total = 0.0;
    for (YamlReader s : r.list("shapes")) {
      ShapeShare sh;
      sh.shape = s.choice("shape", "sphere", dem::standard_clump_shapes());
      sh.share = s.number("share", 0.0, 1.0);
      s.finish();
      total += sh.share;
      p.shapes.push_back(sh);
    }
    if (std::fabs(total - 1.0) > 1e-6)
      throw ConfigError(r.path() + ".shapes: shares must add up to 1 (they add up to " + std::to_string(total) + ")");
  } else {
    r.raw("shapes");
  }
  if (p.radius_min <= 0.0) p.radius_min = std::max(1e-6, p.radius_mean - 2.0 * p.radius_std);
  if (p.radius_max <= 0.0) p.radius_max = p.radius_mean + 2.0 * p.radius_std;
  if (p.radius_min > p.radius_mean || p.radius_max < p.radius_mean)
    throw ConfigError(r.path() + ": need radius_min <= radius_mean <= radius_max");
  r.finish();
}

void range(YamlReader& g, const std::string& key, double& lo, double& hi) {
  const std::vector<double> v = g.numbers(key);
  if (v.size() != 2 || !(v[1] > v[0]) || !std::isfinite(v[0]) || !std::isfinite(v[1]))
    throw ConfigError(g.path() + "." + key + ": expected [low, high] with low < high (m)");
  lo = v[0];
  hi = v[1];
}

// x, y and depth (below the prepared surface) of a region; the reader's other keys stay unread.
RegionSpec region(YamlReader& g) {
  RegionSpec rs;
  range(g, "x", rs.x_lo, rs.x_hi);
  range(g, "y", rs.y_lo, rs.y_hi);
  range(g, "depth", rs.top_depth, rs.bottom_depth);
  return rs;
}

MarkerSpec parse_markers(YamlReader& g) {
  MarkerSpec m;
  range(g, "x", m.x_lo, m.x_hi);
  if (g.has("seedlings")) {
    YamlReader c = g.child("seedlings");
    m.seedlings = true;
    m.seedling_spacing = c.number("spacing", 0.02, 2.0);
    m.seedling_height = c.number("height", 0.02, 1.0);
    m.root_depth = c.number("root_depth", 0.005, 0.3);
    m.plant_material = c.text("material", m.plant_material);
    c.finish();
  } else {
    g.raw("seedlings");
  }
  if (g.has("weeds")) {
    YamlReader c = g.child("weeds");
    m.weeds = true;
    m.weeds_per_m2 = c.number("per_m2", 0.1, 10000.0);
    m.weed_depth = c.number("depth", 0.001, 0.2);
    m.weed_seed = c.integer("seed", 1, 0, 1000000000);
    c.finish();
  } else {
    g.raw("weeds");
  }
  if (g.has("rules")) {
    YamlReader c = g.child("rules");
    m.weed_rules.uprooted_beyond = c.number("weed_uprooted_beyond", m.weed_rules.uprooted_beyond, 1e-4, 1.0);
    m.weed_rules.buried_under = c.number("weed_buried_under", m.weed_rules.buried_under, 1e-4, 1.0);
    m.seedling_rules.uprooted_beyond = c.number("seedling_uprooted_beyond", m.seedling_rules.uprooted_beyond, 1e-4, 1.0);
    m.seedling_rules.buried_fraction = c.number("seedling_buried_fraction", m.seedling_rules.buried_fraction, 0.01, 1.0);
    c.finish();
  } else {
    g.raw("rules");
  }
  return m;
}

}  // namespace

metrics::Box region_box(const RegionSpec& r, double surface) {
  return {dem::Vec3(r.x_lo, r.y_lo, surface - r.bottom_depth), dem::Vec3(r.x_hi, r.y_hi, surface - r.top_depth)};
}

namespace {

// A repose rig kept geometrically similar to its grains, as coarse-grained calibrations do: lengths
// go with the grain radius (k), times and speeds of free fall with sqrt(k), and the per-grain
// kinetic energy that counts as rest with k^4 (mass k^3 times speed squared k).
void scale_repose_rig(Scenario& s, double k) {
  FunnelSpec& f = s.funnel;
  for (double* len : {&f.top_diameter, &f.outlet_diameter, &f.height, &f.outlet_height, &s.bin.length, &s.bin.width,
                      &s.bin.depth})
    *len *= k;
  f.flow_time *= std::sqrt(k);
  s.run.settle_time *= std::sqrt(k);
  s.sim.time_step.max_impact_speed *= std::sqrt(k);
  s.run.rest_kinetic_energy *= k * k * k * k;
  f.scale = k;
}

}  // namespace

namespace {
Scenario parse_checked(const YAML::Node& root, const std::string& source);
}  // namespace

// The loader's two steps, shared by load_scenario and resolve_scenario_yaml. Every refusal is a
// ConfigError naming the file: yaml-cpp's own exceptions (a value of the wrong kind read somewhere
// not guarded) come out as one, with the line and column yaml-cpp gives.
namespace {

// The scenario's text as one tree: its profile laid over it and the overrides set.
YAML::Node resolved_tree(const std::string& yaml_text, const std::string& profile, const std::string& source,
                         const std::vector<config::Override>& overrides) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source + ": malformed YAML: " + e.what());
  }
  if (!root.IsMap()) throw ConfigError(source + ": a scenario file must be a YAML map");
  try {
    return config::apply_overrides(config::apply_profile(root, profile, source), overrides, source);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source + ": " + e.what());
  }
}

Scenario read_tree(const YAML::Node& root, const std::string& profile, const std::string& source) {
  try {
    Scenario s = parse_checked(root, source);
    if (!profile.empty()) s.profile = profile;
    return s;
  } catch (const YAML::Exception& e) {
    throw ConfigError(source + ": " + e.what());
  }
}

}  // namespace

Scenario parse_scenario(const std::string& yaml_text, const std::string& profile, const std::string& source,
                        const std::vector<config::Override>& overrides) {
  return read_tree(resolved_tree(yaml_text, profile, source, overrides), profile, source);
}

namespace {

// The sections of a scenario, one reader each, in the order parse_checked calls them.

void parse_materials(YamlReader& r, std::vector<MaterialSpec>& out) {
  for (YamlReader m : r.list("materials")) {
    MaterialSpec ms;
    ms.material.name = m.text("name");
    ms.material.density = m.number("density", 1.0, 1e5);
    ms.material.shear_modulus = m.number("shear_modulus", 1e3, 1e12);
    ms.material.poisson = m.number("poisson", 0.0, 0.499);
    m.finish();
    out.push_back(ms);
  }
}

InteractionSpec parse_interaction(YamlReader& m) {
  InteractionSpec is;
  const YAML::Node n = m.raw("pair");
  if (!n.IsSequence() || n.size() != 2 || !n[0].IsScalar() || !n[1].IsScalar())
    throw ConfigError(m.path() + ".pair: expected [material, material]");
  is.a = n[0].Scalar();
  is.b = n[1].Scalar();
  // The keys of every registered contact sub-model; any other is refused by finish().
  for (const dem::ParameterSpec& p : dem::registered_parameters())
    is.params.set(p.key, p.required ? m.number(p.key, p.min, p.max) : m.number(p.key, p.default_value, p.min, p.max));
  is.surface_energy_given = is.params.get("surface_energy");
  is.surface_energy_radius = m.number("surface_energy_radius", 0.0, 0.0, 1.0);
  if (is.surface_energy_radius > 0.0 && !(is.surface_energy_given > 0.0))
    throw ConfigError(m.path() + ".surface_energy_radius: scales a surface_energy > 0, and this pair has none");
  m.finish();
  return is;
}

void parse_bin(YamlReader& b, BinSpec& bin) {
  bin.length = b.number("length", 1e-3, 100.0);
  bin.width = b.number("width", 1e-3, 100.0);
  bin.depth = b.number("depth", 1e-3, 100.0);
  bin.wall_material = b.text("wall_material", bin.wall_material);
  bin.periodic_y = b.boolean("periodic_y", false);
}

void parse_layers(YamlReader& b, std::vector<LayerSpec>& layers) {
  for (YamlReader l : b.list("layers")) {
    LayerSpec ls;
    ls.name = l.text("name");
    ls.material = l.text("material");
    const std::vector<double> d = l.numbers("depth");
    if (d.size() != 2 || !(d[0] >= 0) || !(d[1] > d[0]))
      throw ConfigError(l.path() + ".depth: expected [top, bottom] in m below the surface, 0 <= top < bottom");
    ls.top_depth = d[0];
    ls.bottom_depth = d[1];
    l.finish();
    layers.push_back(ls);
  }
  if (layers.size() > 250) throw ConfigError(b.path() + ".layers: at most 250 layers");
}

void parse_bonds(YamlReader& c, BedSpec& bed) {
  bed.bonds = true;
  bed.bond.normal_stiffness = c.number("normal_stiffness", 0.0, 1e16);
  bed.bond.shear_stiffness = c.number("shear_stiffness", 0.0, 1e16);
  bed.bond.critical_normal_stress = c.number("critical_normal_stress", 0.0, 1e12);
  bed.bond.critical_shear_stress = c.number("critical_shear_stress", 0.0, 1e12);
  bed.bond.disc_radius = c.number("disc_radius", 0.0, 0.0, 1.0);
  bed.bond.formation_ratio = c.number("formation_ratio", 1.0, 0.5, 3.0);
  bed.bond.ends_with_contact = c.boolean("ends_with_contact", false);
  bed.bond.break_ratio = c.number("break_ratio", 0.0, 0.0, 3.0);
  c.optional_child("zone", [&](YamlReader& z) { bed.bond_zone = region(z); });
}

void parse_ridges(YamlReader& g, BedSpec& bed) {
  metrics::RidgeProfile rp;
  rp.spacing = g.number("spacing", 0.3, 2.0);
  rp.height = g.number("height", 0.01, 0.5);
  rp.crest_width = g.number("crest_width", 0.0, 2.0);
  rp.furrow_width = g.number("furrow_width", 0.0, 2.0);
  rp.crest_y = g.number("crest_y", 0.0, -1.0, 1.0);
  bed.ridge_depth_from_crest = g.choice("depth_from", "furrow", {"furrow", "crest"}) == "crest";
  g.finish();
  rp.validate();
  bed.ridges = rp;
}

void parse_bed(YamlReader& b, BedSpec& bed) {
  if (b.has("layers")) parse_layers(b, bed.layers);
  else b.raw("layers");
  b.optional_child("compaction", [&](YamlReader& c) {
    bed.target_bulk_density = c.number("target_bulk_density", 1.0, 1e5);
    bed.plate_speed = c.number("plate_speed", bed.plate_speed, 1e-4, 10.0);
  });
  b.optional_child("bonds", [&](YamlReader& c) { parse_bonds(c, bed); });
  b.optional_child("ridges", [&](YamlReader& g) { parse_ridges(g, bed); });
  bed.cache = b.boolean("cache", true);
  bed.layers_per_batch = b.integer("layers_per_batch", 25, 1, 100000);
  bed.tiles = b.integer("tiles", 1, 1, 64);
}

void parse_run(YamlReader& run, RunSpec& rs) {
  rs.settle_time = run.number("settle_time", rs.settle_time, 1e-6, 1e4);
  rs.rest_kinetic_energy = run.number("rest_kinetic_energy", rs.rest_kinetic_energy, 0.0, 1e6);
  rs.output_interval = run.number("output_interval", rs.output_interval, 1e-6, 1e4);
  rs.tillage_time = run.number("tillage_time", rs.tillage_time, 1e-3, 1e3);
  rs.control_period = run.number("control_period", rs.control_period, 1e-5, 1.0);
  rs.open_rear_wall = run.boolean("open_rear_wall", false);
  rs.stop_before_wall = run.number("stop_before_wall", 0.0, 0.0, 10.0);
  rs.threads = run.integer("threads", 0, 0, 256);
  run.optional_child("rest_after_pass", [&](YamlReader& rest) {
    rs.rest_min_time = rest.number("min_time", 1e-3, 100.0);
    rs.rest_max_time = rest.number("max_time", 1e-3, 100.0);
    rest.finish();
    if (rs.rest_max_time < rs.rest_min_time) throw ConfigError(rest.path() + ".max_time must be at least min_time");
  });
}

void parse_funnel(YamlReader& f, FunnelSpec& fs, const std::string& source) {
  fs.top_diameter = f.number("top_diameter", fs.top_diameter, 1e-3, 2.0);
  fs.outlet_diameter = f.number("outlet_diameter", fs.outlet_diameter, 1e-3, 1.0);
  fs.height = f.number("height", fs.height, 1e-3, 2.0);
  fs.outlet_height = f.number("outlet_height", fs.outlet_height, 1e-3, 2.0);
  fs.material = f.text("material", fs.material);
  fs.flow_time = f.number("flow_time", fs.flow_time, 1e-3, 1e3);
  fs.azimuths = f.integer("azimuths", 3, 1, 36);
  f.finish();
  if (!(fs.top_diameter > fs.outlet_diameter))
    throw ConfigError(source + ": funnel.top_diameter must exceed funnel.outlet_diameter");
}

void parse_soil_fall_rate(YamlReader& g, MetricsSpec& ms) {
  ms.soil_fall_rate = region(g);
  g.optional_child("other_boxes", [&](YamlReader& others) {
    for (const std::string& name : others.keys()) {
      YamlReader o = others.child(name);
      ms.other_fall_boxes.emplace_back(name, region(o));
      o.finish();
    }
  });
}

void parse_crushing_rate(YamlReader& g, MetricsSpec& ms) {
  ms.crushing_zone = region(g);
  ms.crushing_count = g.choice("count", "bonds_in_zone", {"bonds_in_bin", "bonds_in_zone", "grains_in_zone"});
  if (!g.has("clod_sizes")) {
    g.raw("clod_sizes");
    return;
  }
  for (double size : g.numbers("clod_sizes")) {
    if (!(size > 0.0 && size <= 1.0)) throw ConfigError(g.path() + ".clod_sizes: each in (0, 1] m, got " + std::to_string(size));
    ms.clod_sizes.push_back(size);
  }
}

MetricsSpec::Profiles parse_surface(YamlReader& g) {
  MetricsSpec::Profiles pr;
  range(g, "x", pr.x_lo, pr.x_hi);
  range(g, "y", pr.y_lo, pr.y_hi);
  pr.stations = g.integer("stations", 5, 1, 1000);
  pr.samples = g.integer("samples", 61, 3, 100000);
  pr.wall_depth = g.number("wall_depth", 0.0, 0.0, 1.0);
  pr.wall_smoothing = g.number("wall_smoothing", 0.0, 0.0, 0.1);
  pr.flat_y_lo = pr.y_lo;
  pr.flat_y_hi = pr.y_hi;
  if (g.has("flatness_y")) {
    range(g, "flatness_y", pr.flat_y_lo, pr.flat_y_hi);
    if (pr.flat_y_lo < pr.y_lo || pr.flat_y_hi > pr.y_hi)
      throw ConfigError(g.path() + ".flatness_y: [" + std::to_string(pr.flat_y_lo) + ", " + std::to_string(pr.flat_y_hi) +
                        "] must lie inside y [" + std::to_string(pr.y_lo) + ", " + std::to_string(pr.y_hi) + "]");
  }
  return pr;
}

void parse_metrics(YamlReader& m, MetricsSpec& ms) {
  m.optional_child("soil_fall_rate", [&](YamlReader& g) { parse_soil_fall_rate(g, ms); });
  m.optional_child("crushing_rate", [&](YamlReader& g) { parse_crushing_rate(g, ms); });
  m.optional_child("ridge", [&](YamlReader& g) { ms.ridge = region(g); });
  m.optional_child("inversion", [&](YamlReader& g) {
    ms.inversion = region(g);
    ms.inversion_layer = g.text("layer");
    ms.inversion_depth = g.number("inverted_below", 0.0, 1.0);
  });
  ms.steady_fraction = m.number("steady_fraction", 0.5, 0.05, 1.0);
  ms.wall_clearance = m.number("wall_clearance", 0.1, 0.0, 10.0);
  m.optional_child("surface", [&](YamlReader& g) { ms.surface = parse_surface(g); });
}

bool has_material(const Scenario& s, const std::string& name) {
  for (const auto& m : s.materials)
    if (m.material.name == name) return true;
  return false;
}

// What no one section can check: the sections against each other.
void check_sections_agree(const Scenario& s, const std::string& source) {
  if (s.kind == "tillage" && !s.machine) throw ConfigError(source + ": kind tillage needs a machine: section");
  if (s.markers && !s.bed.ridges) throw ConfigError(source + ": markers stand on ridges: they need bed.ridges");
  if (s.markers && s.markers->seedlings && !has_material(s, s.markers->plant_material))
    throw ConfigError(source + ": markers.seedlings.material '" + s.markers->plant_material + "' is not in materials");
  if (s.machine && s.bin.periodic_y && !s.machine->periodic_tools)
    throw ConfigError(source + ": machine.periodic_tools is required with bin.periodic_y: true; allowed: repeat (machine.tool_links "
                      "are one repeat of the machine, acting in every period) or section (the links are the whole machine, "
                      "wider than the bin, which holds one section of it)");
  if (s.machine && !s.bin.periodic_y && s.machine->periodic_tools)
    throw ConfigError(source + ": machine.periodic_tools applies only with bin.periodic_y: true");
  if (s.bed.tiles > 1) {
    if (s.bin.periodic_y)
      throw ConfigError(source + ": bed.tiles = " + std::to_string(s.bed.tiles) +
                        " needs the bin's side walls (its master block is periodic along the bin); allowed with "
                        "bin.periodic_y: true is 1");
    for (const auto& sh : s.particles.shapes)
      if (sh.shape != "sphere")
        throw ConfigError(source + ": bed.tiles = " + std::to_string(s.bed.tiles) + " tiles spheres only; allowed with "
                        "particles.shapes other than sphere is 1");
    // A block shorter than ten grains would repeat its grains' arrangement every few grains.
    const double block = s.bin.length / s.bed.tiles, least = 20.0 * s.particles.radius_mean;
    if (block < least)
      throw ConfigError(source + ": bed.tiles = " + std::to_string(s.bed.tiles) + " makes blocks " + std::to_string(block) +
                        " m long, under ten grain diameters (" + std::to_string(least) + " m); allowed: 1 to " +
                        std::to_string(std::max(1, static_cast<int>(s.bin.length / least))));
  }
  if (s.metrics.inversion) {
    bool found = false;
    for (const auto& l : s.bed.layers) found = found || l.name == s.metrics.inversion_layer;
    if (!found) throw ConfigError(source + ": metrics.inversion.layer '" + s.metrics.inversion_layer + "' is not in bed.layers");
  }
  try {
    build_material_table(s);  // refuses unknown material names and missing pairs now, not mid-run
  } catch (const ConfigError& e) {
    throw ConfigError(source + ": " + e.what());
  }
}

Scenario parse_checked(const YAML::Node& root, const std::string& source) {
  Scenario s;
  YamlReader r(root, source);
  s.name = r.text("scenario");
  s.kind = r.choice("kind", "settle", {"settle", "tillage", "repose"});
  s.description = r.text("description", "");
  parse_materials(r, s.materials);
  for (YamlReader m : r.list("interactions")) s.interactions.push_back(parse_interaction(m));
  r.optional_child("contact_model", [&](YamlReader& c) { parse_contact_model(c, s.sim.model); });
  r.optional_child("time_step", [&](YamlReader& c) { parse_time_step(c, s.sim); });
  r.optional_child("guard", [&](YamlReader& c) { parse_guard(c, s.sim.guard); });
  s.sim.gravity = r.vec3("gravity", s.sim.gravity);
  s.sim.neighbor_skin = r.number("neighbor_skin", 0.0, 0.0, 1.0);
  {
    YamlReader b = r.child("bin");
    parse_bin(b, s.bin);
    b.finish();
  }
  parse_particles(r.child("particles"), s.particles);
  for (InteractionSpec& is : s.interactions)
    if (is.surface_energy_radius > 0.0)
      is.params.set("surface_energy", is.surface_energy_given * s.particles.radius_mean / is.surface_energy_radius);
  r.optional_child("bed", [&](YamlReader& b) { parse_bed(b, s.bed); });
  r.optional_child("run", [&](YamlReader& run) { parse_run(run, s.run); });
  r.optional_child("funnel", [&](YamlReader& f) { parse_funnel(f, s.funnel, source); });
  r.optional_child("rig_scaling", [&](YamlReader& g) {  // after the funnel, the bin and the run, which it scales
    if (s.kind != "repose") throw ConfigError(g.path() + ": only a repose rig (kind: repose) scales with its grains");
    const double reference = g.number("reference_radius", 1e-5, 1.0);
    g.finish();
    scale_repose_rig(s, s.particles.radius_mean / reference);
  });
  r.optional_child("metrics", [&](YamlReader& m) { parse_metrics(m, s.metrics); });
  r.optional_child("markers", [&](YamlReader& g) { s.markers = parse_markers(g); });
  r.optional_child("machine", [&](YamlReader& m) {
    s.machine = machine::read_machine_spec(m, std::filesystem::path(source).parent_path().string());
  });
  r.finish();
  check_sections_agree(s, source);
  return s;
}
}  // namespace


namespace {
std::string read_scenario_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError("cannot open scenario file '" + path + "'");
  std::stringstream buf;
  buf << in.rdbuf();
  return buf.str();
}
}  // namespace

Scenario load_scenario(const std::string& path, const std::string& profile, const std::vector<config::Override>& overrides) {
  return parse_scenario(read_scenario_text(path), profile, path, overrides);
}

YAML::Node resolve_scenario_yaml(const std::string& path, const std::string& profile,
                                 const std::vector<config::Override>& overrides) {
  YAML::Node root = resolved_tree(read_scenario_text(path), profile, path, overrides);
  read_tree(root, profile, path);  // refuses what a run would refuse
  if (root["machine"].IsMap()) machine::make_machine_files_absolute(root["machine"], std::filesystem::path(path).parent_path().string());
  return root;
}

dem::MaterialTable build_material_table(const Scenario& s) {
  dem::MaterialTable t;
  for (const auto& m : s.materials) t.add(m.material);
  // Each name is looked up with the key it came from, so a refusal names that key.
  const auto index = [&t](const std::string& name, const std::string& key) {
    try {
      return t.index_of(name);
    } catch (const ConfigError& e) {
      throw ConfigError(key + ": " + e.what());
    }
  };
  for (size_t k = 0; k < s.interactions.size(); ++k) {
    const auto& i = s.interactions[k];
    const std::string key = "interactions[" + std::to_string(k) + "].pair";
    t.set_pair(index(i.a, key), index(i.b, key), i.params);
  }
  const int soil = index(s.particles.material, "particles.material");
  const int wall = index(s.bin.wall_material, "bin.wall_material");
  t.pair_parameters(soil, soil);
  t.pair_parameters(soil, wall);
  const int tool = s.machine ? index(s.machine->tool_material, "machine.tool_material") : wall;
  t.pair_parameters(soil, tool);
  for (size_t k = 0; k < s.bed.layers.size(); ++k) {
    const int m = index(s.bed.layers[k].material, "bed.layers[" + std::to_string(k) + "].material");
    t.pair_parameters(m, m);
    t.pair_parameters(m, soil);
    t.pair_parameters(m, wall);
    t.pair_parameters(m, tool);
  }
  return t;
}

}  // namespace tillage::scene
