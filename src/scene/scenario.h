// A scenario file (YAML, SI units, REP 103 axes) parsed into plain structs. The same loader serves
// tillage_run, the ROS nodes (which read the file path from the parameter server) and the tests.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "config/overrides.h"
#include "dem/bonds.h"
#include "dem/simulation.h"
#include "machine/machine_kinematics.h"
#include "metrics/bed_metrics.h"
#include "metrics/field_rows.h"

namespace tillage::scene {

struct MaterialSpec {
  dem::Material material;
};

struct InteractionSpec {
  std::string a, b;
  dem::PairParameters params;  // as the scene uses them (surface energy scaled to its grains)
  // m: the surface energy given was calibrated on grains of this mean radius, and the scene's
  // grains (particles.radius_mean) get it times their radius over this one, which keeps the
  // soil's bulk tensile strength (pull-off over d^2) as the grains are coarsened; 0: as given.
  double surface_energy_radius = 0.0;
  double surface_energy_given = 0.0;  // J/m2, before that scaling
};

struct ShapeShare {
  std::string shape = "sphere";  // dem::standard_clump_shapes()
  double share = 1.0;            // fraction of the particle count
};

struct ParticleSpec {
  std::string material = "soil";
  int count = 1000;
  double radius_mean = 0.005;  // m
  double radius_std = 0.0;     // m; normal distribution truncated to [radius_min, radius_max]
  double radius_min = 0.0;     // 0: mean - 2 std
  double radius_max = 0.0;     // 0: mean + 2 std
  std::vector<ShapeShare> shapes{{"sphere", 1.0}};
  unsigned seed = 1;
};

struct BinSpec {
  double length = 0.5, width = 0.25, depth = 0.3;  // m (x, y, z); origin at the floor's rear-right corner
  std::string wall_material = "steel";
  bool top_open = true;
  bool periodic_y = false;  // lateral periodicity instead of side walls
};

struct LayerSpec {
  std::string name;
  std::string material;          // the layer's particles take this material after settling
  double top_depth = 0.0;        // m below the bed surface
  double bottom_depth = 0.0;
};

// A region of the bin (bin frame: x from the rear wall, y centred, z from the floor) given by its
// x and y extent and its depth range below the prepared surface (negative: above it).
struct RegionSpec {
  double x_lo = 0, x_hi = 0, y_lo = 0, y_hi = 0;
  double top_depth = 0, bottom_depth = 0;
};
// Bin-frame box of a region given by depths below the surface (height `surface`).
metrics::Box region_box(const RegionSpec& r, double surface);

struct BedSpec {
  std::vector<LayerSpec> layers;        // tags 1, 2, ... in this order (0: no layer)
  double target_bulk_density = 0.0;     // kg/m3; 0: no compaction
  double plate_speed = 0.05;            // m/s, compaction plate
  bool bonds = false;                   // form bonds once the bed is prepared
  dem::BondParameters bond;
  std::optional<RegionSpec> bond_zone;  // bonds form only between grains both inside (default: the bin)
  // Ridges (seed 003's potato rows): the poured bed is cut down to this profile and settles again;
  // the bed's surface (the metrics' depths) is then the furrow bottom. The machine's working depth
  // is measured from the furrow bottom, or with ridge_depth_from_crest from the crests' top (as a
  // field sets a cultivator's depth with a rule on the ridge).
  std::optional<metrics::RidgeProfile> ridges;
  bool ridge_depth_from_crest = false;
  bool cache = true;                    // reuse a prepared bed with the same parameters
  int layers_per_batch = 25;            // pluviation batch height, lattice layers
  // > 1: the bed is poured (and compacted) as one master block of 1/tiles of the bin's length and
  // laid end to end that many times, then relaxed (bed_preparation.h); 1: poured whole.
  int tiles = 1;
};

struct RunSpec {
  double settle_time = 2.0;           // s, upper bound on settling
  double tillage_time = 1.0;          // s of machine travel (kind tillage)
  double control_period = 0.01;       // s between hitch-controller ticks and load samples
  bool open_rear_wall = false;        // remove the bin's rear wall when the pass starts (rotors)
  double stop_before_wall = 0.0;      // m: the pass ends once the implement's front is this close to
                                      // the front wall (at least two particle radii)
  double rest_kinetic_energy = 1e-6;  // J per particle: settled below this mean kinetic energy
  double output_interval = 0.01;      // s between time-series rows
  int threads = 0;                    // 0: OpenMP default
  // After the pass: the machine stops (tools held, rotors stopped) and the soil comes to rest, at
  // least rest_min_time, until the mean kinetic energy per particle is below rest_kinetic_energy or
  // rest_max_time has passed; the soil metrics are read then (0: read at the pass's end).
  double rest_min_time = 0.0, rest_max_time = 0.0;
};


// The funnel of the angle-of-repose rig (kind repose), seed 000's dimensions by default.
struct FunnelSpec {
  double top_diameter = 0.120, outlet_diameter = 0.018, height = 0.133;
  double outlet_height = 0.150;  // outlet above the base plate (the bin floor)
  std::string material = "steel";
  double flow_time = 3.0;        // s after the gate opens, upper bound
  int azimuths = 3;              // the paper measures at 3
  // Geometric similarity with the grains (rig_scaling): the factor the rig's lengths were
  // multiplied by, grain radius over the radius the file's rig is written for; 1 when not scaled.
  double scale = 1.0;
};

// Metric modules a scenario switches on, with where they measure.
struct MetricsSpec {
  // Seed 000 eq 4: the furrow box, the bed from its surface to the working depth, read once the
  // soil has come to rest after the pass (run.rest_after_pass). `other_fall_boxes` are read the same
  // way and reported as soil_fall_rate_<name>_pct, for comparison with another box.
  std::optional<RegionSpec> soil_fall_rate;
  std::vector<std::pair<std::string, RegionSpec>> other_fall_boxes;
  std::optional<RegionSpec> inversion;       // where the inverted layer starts
  std::string inversion_layer;               // its name in bed.layers
  double inversion_depth = 0.1;              // counted inverted once deeper than this
  double steady_fraction = 0.5;              // loads averaged over this last share of the pass
  double wall_clearance = 0.1;               // m: ... while the implement's front is this far from the front wall
  // Seeds 001/002: the work zone (by the grains' starting positions), and which count is
  // crushing_rate_pct: bonds_in_bin, bonds broken over bonds formed anywhere in the bin (seed 001's
  // count, docs/metrics.md); grains_in_zone, the zone's grains with a broken bond over its grains
  // (seed 002 eq 34); bonds_in_zone, the share of the zone's bonds (both grains in it) that broke.
  std::optional<RegionSpec> crushing_zone;
  std::string crushing_count = "bonds_in_zone";
  // Sieve sizes (m): for each, clod_mass_under_<mm>mm_pct of the zone's grains (clods: grains joined
  // by intact bonds).
  std::vector<double> clod_sizes;
  // Surface profiles across y at `stations` x positions (seed 002 eqs 35, 38-41; seed 003 ridges).
  struct Profiles {
    double x_lo = 0, x_hi = 0, y_lo = 0, y_hi = 0;
    int stations = 5, samples = 61;
    // Flatness (seed 002 eq 35) is over the worked width only; the profile may reach into the
    // untilled gaps. Default: the whole profile.
    double flat_y_lo = 0, flat_y_hi = 0;
    // Strip width (seed 002's furrow walls): the walls between worked and unworked grains that
    // started wall_depth below the surface (0: off), found by metrics::find_strip_walls with
    // Gaussian smoothing wall_smoothing (0: the grains' mean radius) around the strip's centre,
    // the middle of flatness_y.
    double wall_depth = 0.0, wall_smoothing = 0.0;
    // Station k's x (k from 0): evenly spaced from x_lo to x_hi, one station in the middle.
    double station_x(int k) const {
      return stations == 1 ? 0.5 * (x_lo + x_hi) : x_lo + (x_hi - x_lo) * k / (stations - 1);
    }
    double sample_spacing() const { return (y_hi - y_lo) / (samples - 1); }  // m between profile samples
  };
  std::optional<Profiles> surface;
  std::optional<RegionSpec> ridge;           // where thrown soil builds the ridge (seed 003)
};

// Seed 003's field markers on a ridged bed. Seedlings: one rigid stem (a clump of spheres of the
// plant material, as wide as the soil's smallest grains) per plant on every crest, `spacing` apart
// along the row, standing `height` above the crest with its root `root_depth` in the soil. Weeds:
// soil grains whose top lies within `weed_depth` of the surface on the flanks and in the furrows
// (off the crests), `weeds_per_m2` of the bed's plan area there, drawn with `weed_seed`.
struct MarkerSpec {
  double x_lo = 0, x_hi = 0;  // along the travel
  bool seedlings = false;
  double seedling_spacing = 0.159, seedling_height = 0.175, root_depth = 0.06;
  std::string plant_material = "plant";
  bool weeds = false;
  double weeds_per_m2 = 100.0, weed_depth = 0.025;
  int weed_seed = 1;
  metrics::WeedRules weed_rules;
  metrics::SeedlingRules seedling_rules;
};

struct Scenario {
  std::string name;
  std::string kind = "settle";        // what the run does; later issues add tillage passes
  std::string description;
  std::string profile = "default";
  std::vector<MaterialSpec> materials;
  std::vector<InteractionSpec> interactions;
  dem::SimulationConfig sim;
  BinSpec bin;
  ParticleSpec particles;
  BedSpec bed;
  RunSpec run;
  std::optional<machine::MachineSpec> machine;  // tractor, hitch and implement; absent for bin-only scenes
  MetricsSpec metrics;
  FunnelSpec funnel;
  std::optional<MarkerSpec> markers;
};

// Parses a scenario file; `profile` picks an entry of its `profiles:` map, merged over the base
// before parsing ("" or "default": the base alone), and the overrides are set over that
// (config/overrides.h: the one rule). Throws dem::ConfigError naming the key.
Scenario load_scenario(const std::string& path, const std::string& profile = "",
                       const std::vector<config::Override>& overrides = {});
Scenario parse_scenario(const std::string& yaml_text, const std::string& profile = "",
                        const std::string& source = "<string>", const std::vector<config::Override>& overrides = {});

// The scenario a run of (path, profile, overrides) reads, as one YAML tree: profile merged,
// overrides set, the profiles map gone, the machine's file names absolute (the tree may be saved
// elsewhere). Refuses what load_scenario refuses. `tillage_run --print-resolved` prints it.
YAML::Node resolve_scenario_yaml(const std::string& path, const std::string& profile = "",
                                 const std::vector<config::Override>& overrides = {});

dem::MaterialTable build_material_table(const Scenario& s);

}  // namespace tillage::scene
