#include "machine/implement_pose.h"

#include <cmath>
#include <sstream>

namespace tillage::machine {

Eigen::Isometry3d implement_pose(const HitchState& s) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = dem::Vec3(-s.lower_pin.x, 0.0, s.lower_pin.z);
  // mast_pitch > 0 puts the top pin rearward (-x): a rotation about +y by -mast_pitch.
  t.linear() = Eigen::AngleAxisd(-s.mast_pitch, dem::Vec3::UnitY()).toRotationMatrix();
  return t;
}

double point_height(const HitchGeometry& g, const dem::Vec3& point, double q) {
  return (implement_pose(solve_hitch(g, q)) * point).z();
}

double rockshaft_for_point_height(const HitchGeometry& g, const dem::Vec3& point, double z, double tol) {
  g.validate();
  // The lowest position can lie inside the range (a lower link past its dead centre); use the
  // part of the range above the minimum, where raising the rockshaft raises the implement.
  const int n = 400;
  double q_min = g.rockshaft_min, h_min = point_height(g, point, q_min);
  for (int i = 1; i <= n; ++i) {
    const double q = g.rockshaft_min + (g.rockshaft_max - g.rockshaft_min) * i / n;
    const double h = point_height(g, point, q);
    if (h < h_min) {
      h_min = h;
      q_min = q;
    }
  }
  double lo = q_min, hi = g.rockshaft_max;
  const double h_max = point_height(g, point, hi);
  if (!(z >= h_min - tol && z <= h_max + tol)) {
    std::ostringstream m;
    m << "implement point height " << z << " m is unreachable; the hitch reaches [" << h_min << ", " << h_max
      << "] m (depth " << -h_max << " to " << -h_min << " m below the surface)";
    throw dem::ConfigError(m.str());
  }
  for (int it = 0; it < 200 && hi - lo > 1e-15; ++it) {
    const double mid = 0.5 * (lo + hi), h = point_height(g, point, mid);
    if (std::fabs(h - z) <= tol) return mid;
    (h < z ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace tillage::machine
