#include "metrics/bed_metrics.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace tillage::metrics {

double packing_fraction(const dem::Particles& p, const Box& box, double h) {
  dem::require_positive("packing_fraction grid spacing", h);
  double r_max = 0.0;
  for (double r : p.radius) r_max = std::max(r_max, r);
  // Bin spheres on a coarse grid of cell 2 r_max so each sample point checks 27 cells.
  const double c = 2.0 * r_max;
  const dem::Vec3 lo = box.lo - dem::Vec3::Constant(c);
  const int nx = static_cast<int>(std::ceil((box.hi.x() - lo.x() + c) / c)) + 1;
  const int ny = static_cast<int>(std::ceil((box.hi.y() - lo.y() + c) / c)) + 1;
  const int nz = static_cast<int>(std::ceil((box.hi.z() - lo.z() + c) / c)) + 1;
  std::vector<std::vector<uint32_t>> cells(static_cast<size_t>(nx) * ny * nz);
  auto cell = [&](const dem::Vec3& x, int& ix, int& iy, int& iz) {
    ix = static_cast<int>(std::floor((x.x() - lo.x()) / c));
    iy = static_cast<int>(std::floor((x.y() - lo.y()) / c));
    iz = static_cast<int>(std::floor((x.z() - lo.z()) / c));
    return ix >= 0 && iy >= 0 && iz >= 0 && ix < nx && iy < ny && iz < nz;
  };
  for (size_t i = 0; i < p.size(); ++i) {
    int ix, iy, iz;
    if (cell(p.x[i], ix, iy, iz)) cells[(static_cast<size_t>(iz) * ny + iy) * nx + ix].push_back(static_cast<uint32_t>(i));
  }
  const int sx = std::max(1, static_cast<int>(std::round((box.hi.x() - box.lo.x()) / h)));
  const int sy = std::max(1, static_cast<int>(std::round((box.hi.y() - box.lo.y()) / h)));
  const int sz = std::max(1, static_cast<int>(std::round((box.hi.z() - box.lo.z()) / h)));
  long inside = 0;
#pragma omp parallel for reduction(+ : inside) schedule(static)
  for (int kz = 0; kz < sz; ++kz)
    for (int ky = 0; ky < sy; ++ky)
      for (int kx = 0; kx < sx; ++kx) {
        const dem::Vec3 pt(box.lo.x() + (kx + 0.5) * (box.hi.x() - box.lo.x()) / sx,
                           box.lo.y() + (ky + 0.5) * (box.hi.y() - box.lo.y()) / sy,
                           box.lo.z() + (kz + 0.5) * (box.hi.z() - box.lo.z()) / sz);
        int ix, iy, iz;
        cell(pt, ix, iy, iz);
        bool hit = false;
        for (int dz = -1; dz <= 1 && !hit; ++dz)
          for (int dy = -1; dy <= 1 && !hit; ++dy)
            for (int dx = -1; dx <= 1 && !hit; ++dx) {
              const int x = ix + dx, y = iy + dy, z = iz + dz;
              if (x < 0 || y < 0 || z < 0 || x >= nx || y >= ny || z >= nz) continue;
              for (uint32_t i : cells[(static_cast<size_t>(z) * ny + y) * nx + x])
                if ((p.x[i] - pt).squaredNorm() <= p.radius[i] * p.radius[i]) {
                  hit = true;
                  break;
                }
            }
        inside += hit ? 1 : 0;
      }
  return static_cast<double>(inside) / (static_cast<double>(sx) * sy * sz);
}

double surface_height(const dem::Particles& p, const Box& footprint, double column) {
  dem::require_positive("surface_height column size", column);
  const int nx = std::max(1, static_cast<int>(std::floor((footprint.hi.x() - footprint.lo.x()) / column)));
  const int ny = std::max(1, static_cast<int>(std::floor((footprint.hi.y() - footprint.lo.y()) / column)));
  std::vector<double> top(static_cast<size_t>(nx) * ny, -1e300);
  for (size_t i = 0; i < p.size(); ++i) {
    const int ix = static_cast<int>(std::floor((p.x[i].x() - footprint.lo.x()) / column));
    const int iy = static_cast<int>(std::floor((p.x[i].y() - footprint.lo.y()) / column));
    if (ix < 0 || iy < 0 || ix >= nx || iy >= ny) continue;
    double& t = top[static_cast<size_t>(iy) * nx + ix];
    t = std::max(t, p.x[i].z() + p.radius[i]);
  }
  std::vector<double> filled;
  for (double t : top)
    if (t > -1e299) filled.push_back(t);
  if (filled.empty()) return footprint.lo.z();
  std::nth_element(filled.begin(), filled.begin() + static_cast<long>(filled.size() / 2), filled.end());
  return filled[filled.size() / 2];
}

}  // namespace tillage::metrics
