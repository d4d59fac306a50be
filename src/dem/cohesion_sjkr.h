// LIGGGHTS' simplified JKR cohesion (`cohesion sjkr`): while two bodies touch, an extra attraction
//   F = k A,
// k the cohesion energy density (J/m3) and A the area of the circle in which the two spheres'
// surfaces intersect. LIGGGHTS writes A = pi/4 (d-Ri-Rj)(d+Ri-Rj)(d-Ri+Rj)(d+Ri+Rj) / d^2, d the
// distance of the centres; its first factor is minus the overlap, so the expression is -pi a^2 and
// its magnitude is taken. Against a wall or tool (ContactGeometry::radius_j = 0, a flat surface:
// Rj -> infinity) the circle is the sphere's cap, A = pi overlap (2 Ri - overlap). It acts only in
// contact (no reach across a gap), has no history, and leaves the Coulomb and rolling load as the
// normal slot made it (the repulsive part), as the JKR sub-model does.
#pragma once

#include "dem/contact_models.h"

namespace tillage::dem {

struct SjkrCohesion {
  static constexpr const char* kName = "sjkr";
  static constexpr bool kReachesBeyondContact = false;
  static constexpr std::array<ParameterSpec, 1> kParameters{
      {{"cohesion_energy_density", 0.0, 0.0, 1e9, false, "LIGGGHTS' sjkr cohesion energy density k, J/m3"}}};
  struct Coefficients {
    double energy_density = 0.0;
  };
  template <class N>
  static Coefficients mix(const Material&, const Material&, const PairParameters& p, const N&) {
    return {p.get("cohesion_energy_density")};
  }
  static TILLAGE_ALWAYS_INLINE double range(const Coefficients&, double) { return 0.0; }
  static TILLAGE_ALWAYS_INLINE double contact_area(const ContactGeometry& g) {
    const double ri = g.radius_i, rj = g.radius_j, delta = g.overlap;
    if (rj <= 0.0) return kPi * delta * (2.0 * ri - delta);
    const double d = ri + rj - delta;
    return kPi / 4.0 * delta * (d + ri - rj) * (d - ri + rj) * (d + ri + rj) / (d * d);
  }
  static TILLAGE_ALWAYS_INLINE void apply(const ContactGeometry& g, const Coefficients& c, ContactResult& r) {
    if (g.overlap <= 0.0 || c.energy_density <= 0.0) return;
    r.normal_force -= c.energy_density * contact_area(g);
  }
};

}  // namespace tillage::dem
