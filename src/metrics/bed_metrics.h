// Measurements on a particle bed, independent of how it was made.
#pragma once

#include "dem/particles.h"

namespace tillage::metrics {

struct Box {
  dem::Vec3 lo, hi;
  double volume() const { return (hi - lo).prod(); }
};

// Solid volume fraction inside `box`, by sampling a regular grid of points with spacing h and
// counting those inside any sphere (exact in the limit h -> 0, no surface bias from centres).
double packing_fraction(const dem::Particles& p, const Box& box, double h);

// Height of the bed surface: the median over columns (side `column`) of the highest sphere top.
double surface_height(const dem::Particles& p, const Box& footprint, double column);

}  // namespace tillage::metrics
