// The papers' performance metrics as functions of particle sets and sampled series, so each can
// be tested on a set whose answer is known by construction.
#pragma once

#include <functional>
#include <utility>
#include <vector>

#include "dem/neighbor_list.h"
#include "dem/particles.h"
#include "metrics/bed_metrics.h"

namespace tillage::metrics {

// Solid volume of the particles whose centres lie in `box` (the EDEM grid-bin convention).
double particle_volume_in_box(const dem::Particles& p, const Box& box);

// Seed 000 eq 4: soil fall rate F = Vb / Va in percent, Va the particle volume in the furrow box
// before tillage and Vb after.
double soil_fall_rate_pct(double volume_before, double volume_after);

// Inversion: of the particles tagged `layer` that started (x0) inside `origin`, the percentage
// now lying deeper than `depth` below `surface` (z < surface - depth).
double layer_inversion_pct(const dem::Particles& p, int layer, const Box& origin, double surface, double depth);

// Seeds 001/002 eqs 24/34: crushing rate in percent, particles in `zone` (by initial position)
// with at least one broken bond over all particles in it. broken[i] flags particle i.
double crushing_rate_pct(const dem::Particles& p, const std::vector<char>& broken, const Box& zone);

// The same zone read by its bonds: of the bonds whose two particles both started (x0) in `zone`,
// the percentage that broke: seed 001's crushing rate is this share, not the share of grains that
// lost a bond, which saturates once most bonds break (docs/metrics.md). Pairs are particle indices.
using IndexPair = std::pair<size_t, size_t>;
double bond_breakage_pct(const dem::Particles& p, const std::vector<IndexPair>& intact, const std::vector<IndexPair>& broken,
                         const Box& zone);
// The error bar of a rate read in a zone: the rate in `slabs` equal slabs of the zone along x (the
// travel), each worked by other strikes of the tool, as the standard error of their mean.
double slab_standard_error(const Box& zone, int slabs, const std::function<double(const Box&)>& rate);
// bond_breakage_pct's error bar by slab_standard_error. Every slab must hold a bond.
double bond_breakage_sem_pct(const dem::Particles& p, const std::vector<IndexPair>& intact,
                             const std::vector<IndexPair>& broken, const Box& zone, int slabs = 5);

double mean(const std::vector<double>& v);
// Sample standard deviation (n - 1): seed 002 eq 35's surface flatness S_k uses it.
double sample_std(const std::vector<double>& v);
// Seed 002 eqs 38-41 (and the depth stability of the field tests): U = (1 - S / mean) x 100.
double stability_pct(const std::vector<double>& v);
// Standard error of the mean of independent samples: sample_std / sqrt(n).
double standard_error(const std::vector<double>& v);
// Standard error of the mean of a correlated series by batch means: the last batches * b values
// (b = n / batches, the first n mod batches dropped) in `batches` consecutive batches, the sample
// standard deviation of the batch means over sqrt(batches). A run's time average of a load that
// rises and falls with each blade or soil wedge has no error bar otherwise; with batches longer
// than those cycles the batch means are nearly independent.
double batch_means_sem(const std::vector<double>& v, int batches = 5);
// The same about the batch means' least-squares line over time (t: the samples' times), with
// batches - 2 degrees of freedom: a load that rises through the whole window - soil piling up
// ahead of the tool - spreads its batch means by that rise, which is the signal, not noise.
double batch_means_sem_about_trend(const std::vector<double>& t, const std::vector<double>& v, int batches = 5);
// Least-squares slope of v over t (at least two distinct times).
double trend_slope(const std::vector<double>& t, const std::vector<double>& v);

// The spheres that rest on the bin floor (at z = floor_z), directly or through others: groups of
// spheres linked by contacts (centres closer than (1 + slack) times the sum of their radii) of
// which one sphere touches the floor. Not the largest group alone: a tine cutting to the floor
// parts the bed in two. A grain thrown into the air, alone or with a few others, touches no such
// group, and its top is not the soil's surface. In a periodic bin a contact across the seam links
// too (periodic: the bin's lateral period).
std::vector<char> resting_on_bed(const dem::Particles& p, double floor_z, double slack = 0.01,
                                 const dem::PeriodicY& periodic = {});

// Surface heights sampled at `count` equally spaced points along y at fixed x (the highest
// sphere top within +-half_width in x and +-spacing/2 in y; NaN where no particle is found).
// With `on_bed` (from resting_on_bed), only the spheres it flags count.
std::vector<double> surface_profile(const dem::Particles& p, double x, double half_width, double y_lo, double y_hi, int count,
                                    const std::vector<char>* on_bed = nullptr);

// The finite samples of a profile whose samples lie `spacing` apart from y_lo, at lo <= y <= hi.
std::vector<double> samples_within(const std::vector<double>& profile, double y_lo, double spacing, double lo, double hi);

// Surface height map: the highest sphere top in each square cell of side `cell` (NaN: empty).
struct HeightGrid {
  double x0 = 0, y0 = 0, cell = 0;  // lower corner of cell (0, 0)
  int nx = 0, ny = 0;
  std::vector<double> height;       // nx * ny, row-major in y
  double at(int i, int j) const { return height[static_cast<size_t>(j) * nx + i]; }
};
HeightGrid height_grid(const std::vector<dem::Vec3>& centres, const std::vector<double>& radii, double cell);

}  // namespace tillage::metrics
