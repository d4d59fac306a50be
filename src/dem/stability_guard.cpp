#include "dem/stability_guard.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace tillage::dem {

StabilityGuard::StabilityGuard(GuardConfig cfg) : cfg_(cfg) {
  require_range("guard.check_interval", cfg_.check_interval, 1, 1e9);
  require_range("guard.max_overlap_fraction", cfg_.max_overlap_fraction, 1e-4, 1.0);
  require_positive("guard.max_speed", cfg_.max_speed);
}

namespace {
std::string locate(const Particles& p, size_t i, double time, long step) {
  std::ostringstream s;
  s << "particle id " << p.id[i] << " at (" << p.x[i].x() << ", " << p.x[i].y() << ", " << p.x[i].z()
    << ") m, t = " << time << " s (step " << step << ")";
  return s.str();
}
}  // namespace

void StabilityGuard::check(const Particles& p, const Clumps& c, const ForceEngine::OverlapRecord& worst,
                           double time, long step, double dt) const {
  // A non-finite value spreads to every neighbour within a few steps, so checking once per
  // interval still stops the run long before output is written.
  const long n = static_cast<long>(p.size());
  long bad = n;
#pragma omp parallel for reduction(min : bad) schedule(static)
  for (long i = 0; i < n; ++i)
    if (!p.x[i].allFinite() || !p.v[i].allFinite() || !p.omega[i].allFinite()) bad = std::min(bad, i);
  if (bad < n)
    throw StabilityError("stability guard: non-finite position or velocity of " +
                         locate(p, static_cast<size_t>(bad), time, step) + ". The time step " + std::to_string(dt) +
                         " s is likely too large for the stiffness: lower time_step.dt or rayleigh_fraction");
  double vmax2 = 0.0;
  size_t fastest = 0;
  for (size_t i = 0; i < p.size(); ++i)
    if (p.v[i].squaredNorm() > vmax2) { vmax2 = p.v[i].squaredNorm(); fastest = i; }
  if (std::sqrt(vmax2) > cfg_.max_speed) {
    std::ostringstream m;
    m << "stability guard: speed " << std::sqrt(vmax2) << " m/s exceeds guard.max_speed " << cfg_.max_speed
      << " m/s for " << locate(p, fastest, time, step)
      << ". Energy is being created: lower time_step.dt, or raise guard.max_speed if the speed is real";
    throw StabilityError(m.str());
  }
  if (cfg_.max_kinetic_energy > 0.0) {
    const double ke = p.kinetic_energy() + c.kinetic_energy();
    if (ke > cfg_.max_kinetic_energy) {
      std::ostringstream m;
      m << "stability guard: kinetic energy " << ke << " J exceeds guard.max_kinetic_energy "
        << cfg_.max_kinetic_energy << " J at t = " << time << " s (step " << step
        << "). Lower time_step.dt or check the restitution and tool speed";
      throw StabilityError(m.str());
    }
  }
  const double ov = worst.fraction;
  const size_t at = std::min(worst.particle, p.size() - 1);
  if (ov > cfg_.max_overlap_fraction) {
    std::ostringstream m;
    m << "stability guard: overlap " << 100.0 * ov << " % of the radius exceeds guard.max_overlap_fraction "
      << 100.0 * cfg_.max_overlap_fraction << " % at " << locate(p, at, time, step)
      << ". Particles are too soft for the load or the impact is too fast: raise the shear modulus, "
         "lower the impact speed, or lower time_step.dt";
    throw StabilityError(m.str());
  }
}

}  // namespace tillage::dem
