#include "metrics/repose.h"

#include <algorithm>
#include <cmath>

namespace tillage::metrics {

ReposeMeasurement measure_repose(const dem::Particles& p, const dem::Vec3& axis, double base_z, int azimuths,
                                 double bin_width) {
  if (azimuths < 1) throw dem::ConfigError("measure_repose: azimuths must be >= 1");
  if (p.size() == 0) throw dem::ConfigError("measure_repose: no particles");
  double r_max = 0.0;
  for (double r : p.radius) r_max = std::max(r_max, r);
  const double bin = bin_width > 0.0 ? bin_width : 2.0 * r_max;
  ReposeMeasurement m;
  // Heap radius: the farthest sphere resting near the base (within one diameter of it).
  for (size_t i = 0; i < p.size(); ++i) {
    if (p.x[i].z() - base_z > 2.0 * r_max) continue;
    m.heap_radius = std::max(m.heap_radius, std::hypot(p.x[i].x() - axis.x(), p.x[i].y() - axis.y()));
  }
  for (size_t i = 0; i < p.size(); ++i) m.heap_height = std::max(m.heap_height, p.x[i].z() + p.radius[i] - base_z);
  const int bins = std::max(4, static_cast<int>(std::ceil(m.heap_radius / bin)));
  const double half_sector = 15.0 * dem::kPi / 180.0;
  for (int a = 0; a < azimuths; ++a) {
    const double phi = 2.0 * dem::kPi * a / azimuths;
    std::vector<double> top(static_cast<size_t>(bins), -1e300);
    for (size_t i = 0; i < p.size(); ++i) {
      const double dx = p.x[i].x() - axis.x(), dy = p.x[i].y() - axis.y();
      const double r = std::hypot(dx, dy);
      double dphi = std::atan2(dy, dx) - phi;
      dphi = std::remainder(dphi, 2.0 * dem::kPi);
      if (std::fabs(dphi) > half_sector || r >= m.heap_radius) continue;
      const int k = static_cast<int>(r / bin);
      if (k >= bins) continue;
      top[static_cast<size_t>(k)] = std::max(top[static_cast<size_t>(k)], p.x[i].z() + p.radius[i] - base_z);
    }
    // Least squares z = c + s r over the flank.
    double sr = 0, sz = 0, srr = 0, srz = 0;
    int n = 0;
    for (int k = 0; k < bins; ++k) {
      const double r = (k + 0.5) * bin;
      if (r < 0.25 * m.heap_radius || r > 0.75 * m.heap_radius || top[static_cast<size_t>(k)] < -1e299) continue;
      sr += r;
      sz += top[static_cast<size_t>(k)];
      srr += r * r;
      srz += r * top[static_cast<size_t>(k)];
      ++n;
    }
    if (n < 2) throw dem::ConfigError("measure_repose: the heap is too small to fit a slope (fewer than 2 surface bins)");
    const double slope = (n * srz - sr * sz) / (n * srr - sr * sr);
    m.per_azimuth_deg.push_back(std::atan(std::fabs(slope)) * 180.0 / dem::kPi);
  }
  double s = 0.0;
  for (double v : m.per_azimuth_deg) s += v;
  m.angle_deg = s / static_cast<double>(m.per_azimuth_deg.size());
  return m;
}

}  // namespace tillage::metrics
