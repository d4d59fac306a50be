#include "machine/hitch.h"

#include <cmath>
#include <sstream>

namespace tillage::machine {

using dem::ConfigError;

void HitchGeometry::validate() const {
  dem::require_positive("hitch.lower_link_length", lower_link_length);
  dem::require_positive("hitch.top_link_length", top_link_length);
  dem::require_positive("hitch.mast_height", mast_height);
  dem::require_positive("hitch.lift_arm_length", lift_arm_length);
  dem::require_positive("hitch.lift_rod_length", lift_rod_length);
  dem::require_range("hitch.lift_rod_attach", lift_rod_attach, 1e-6, lower_link_length);
  if (!(rockshaft_max > rockshaft_min))
    throw ConfigError("hitch: rockshaft_max must exceed rockshaft_min");
}

namespace {

double cross(const Point2& a, const Point2& b) { return a.x * b.z - a.z * b.x; }

// Both intersections of circles (c1, r1) and (c2, r2); false if the circles do not meet.
bool circles(const Point2& c1, double r1, const Point2& c2, double r2, Point2& p1, Point2& p2) {
  const double dx = c2.x - c1.x, dz = c2.z - c1.z, d = std::hypot(dx, dz);
  if (d <= 0.0 || d > r1 + r2 || d < std::fabs(r1 - r2)) return false;
  const double a = (r1 * r1 - r2 * r2 + d * d) / (2 * d);
  const double h = std::sqrt(std::max(0.0, r1 * r1 - a * a));
  const Point2 m{c1.x + a * dx / d, c1.z + a * dz / d};
  p1 = {m.x + h * dz / d, m.z - h * dx / d};
  p2 = {m.x - h * dz / d, m.z + h * dx / d};
  return true;
}

}  // namespace

HitchState solve_hitch(const HitchGeometry& g, double rockshaft) {
  g.validate();
  if (!(rockshaft >= g.rockshaft_min - 1e-15 && rockshaft <= g.rockshaft_max + 1e-15)) {
    std::ostringstream m;
    m << "rockshaft angle " << rockshaft << " rad is outside the hitch limits [" << g.rockshaft_min << ", "
      << g.rockshaft_max << "] rad";
    throw ConfigError(m.str());
  }
  HitchState s;
  s.rockshaft = rockshaft;
  s.lift_arm_end = {g.rockshaft.x + g.lift_arm_length * std::cos(rockshaft),
                    g.rockshaft.z + g.lift_arm_length * std::sin(rockshaft)};
  // The rod attachment hangs below the line pivot -> arm end (the lower link under the lift arm).
  Point2 f1, f2;
  if (!circles(g.lower_link_pivot, g.lift_rod_attach, s.lift_arm_end, g.lift_rod_length, f1, f2)) {
    std::ostringstream m;
    m << "hitch linkage cannot close at rockshaft angle " << rockshaft << " rad (lift rod and lower link do not meet)";
    throw ConfigError(m.str());
  }
  const Point2 to_arm{s.lift_arm_end.x - g.lower_link_pivot.x, s.lift_arm_end.z - g.lower_link_pivot.z};
  s.lift_rod_attach = cross(to_arm, {f1.x - g.lower_link_pivot.x, f1.z - g.lower_link_pivot.z}) < 0 ? f1 : f2;
  s.lower_link_angle = std::atan2(s.lift_rod_attach.z - g.lower_link_pivot.z, s.lift_rod_attach.x - g.lower_link_pivot.x);
  s.lower_pin = {g.lower_link_pivot.x + g.lower_link_length * std::cos(s.lower_link_angle),
                 g.lower_link_pivot.z + g.lower_link_length * std::sin(s.lower_link_angle)};
  // Top pin: of the two closures, the one with the mast standing up from the lower pin.
  Point2 t1, t2;
  if (!circles(s.lower_pin, g.mast_height, g.top_link_pivot, g.top_link_length, t1, t2)) {
    std::ostringstream m;
    m << "hitch linkage cannot close at rockshaft angle " << rockshaft << " rad (top link and mast do not meet)";
    throw ConfigError(m.str());
  }
  s.top_pin = t1.z >= t2.z ? t1 : t2;
  s.mast_pitch = std::atan2(s.top_pin.x - s.lower_pin.x, s.top_pin.z - s.lower_pin.z);
  return s;
}

double rockshaft_for_lower_pin_height(const HitchGeometry& g, double z, double tol) {
  g.validate();
  double lo = g.rockshaft_min, hi = g.rockshaft_max;
  const double z_lo = solve_hitch(g, lo).lower_pin.z, z_hi = solve_hitch(g, hi).lower_pin.z;
  const double zmin = std::min(z_lo, z_hi), zmax = std::max(z_lo, z_hi);
  if (!(z >= zmin - tol && z <= zmax + tol)) {
    std::ostringstream m;
    m << "lower hitch pin height " << z << " m is unreachable; the hitch reaches [" << zmin << ", " << zmax << "] m";
    throw ConfigError(m.str());
  }
  const bool rising = z_hi > z_lo;
  for (int it = 0; it < 200 && hi - lo > 1e-15; ++it) {
    const double mid = 0.5 * (lo + hi);
    const double zm = solve_hitch(g, mid).lower_pin.z;
    if (std::fabs(zm - z) <= tol) return mid;
    if ((zm < z) == rising) lo = mid;
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace tillage::machine
