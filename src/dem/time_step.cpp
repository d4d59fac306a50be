#include "dem/time_step.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include "dem/contact_models.h"

namespace tillage::dem {

double rayleigh_time(double radius, double density, double shear_modulus, double poisson) {
  return kPi * radius * std::sqrt(density / shear_modulus) / (0.1631 * poisson + 0.8766);
}

double hertz_contact_time(double m_eff, double r_eff, double e_star, double impact_speed) {
  return 2.87 * std::pow(m_eff * m_eff / (r_eff * e_star * e_star * impact_speed), 0.2);
}

TimeStepReport check_time_step(double dt, const Particles& p, const MaterialTable& materials,
                               const TimeStepPolicy& policy, double max_bond_stiffness) {
  require_range("time_step.rayleigh_fraction", policy.rayleigh_fraction, 1e-4, 2.0);
  require_positive("time_step.max_impact_speed", policy.max_impact_speed);
  TimeStepReport rep;
  rep.rayleigh = std::numeric_limits<double>::infinity();
  rep.contact_time = std::numeric_limits<double>::infinity();
  if (p.size() == 0) throw ConfigError("time step: no particles to derive it from");
  // Smallest sphere of each material, and the lightest body carrying it.
  std::vector<double> r_min(materials.size(), std::numeric_limits<double>::infinity());
  std::vector<double> m_min(materials.size(), std::numeric_limits<double>::infinity());
  for (size_t i = 0; i < p.size(); ++i) {
    r_min[p.material[i]] = std::min(r_min[p.material[i]], p.radius[i]);
    m_min[p.material[i]] = std::min(m_min[p.material[i]], p.mass[i]);
  }
  double m_global = std::numeric_limits<double>::infinity();
  for (int a = 0; a < materials.size(); ++a) {
    if (!std::isfinite(r_min[a])) continue;
    const Material& ma = materials.material(a);
    m_global = std::min(m_global, m_min[a]);
    rep.rayleigh = std::min(rep.rayleigh, rayleigh_time(r_min[a], ma.density, ma.shear_modulus, ma.poisson));
    for (int b = 0; b < materials.size(); ++b) {
      if (!materials.has_pair(a, b)) continue;
      const double e_star = materials.coefficients<HertzNormal>(a, b).e_star;
      const bool particle_pair = std::isfinite(r_min[b]);
      // Particle pair: both smallest spheres; wall/tool: the sphere against a rigid body.
      const double r_eff = particle_pair ? r_min[a] * r_min[b] / (r_min[a] + r_min[b]) : r_min[a];
      const double m_eff = particle_pair ? m_min[a] * m_min[b] / (m_min[a] + m_min[b]) : m_min[a];
      rep.contact_time = std::min(rep.contact_time, hertz_contact_time(m_eff, r_eff, e_star, policy.max_impact_speed));
    }
  }
  if (max_bond_stiffness > 0.0) rep.bond_period = 2.0 * kPi * std::sqrt(0.5 * m_global / max_bond_stiffness);
  rep.dt = dt > 0.0 ? dt : policy.rayleigh_fraction * rep.rayleigh;
  const double contact_limit = rep.contact_time / policy.min_steps_per_contact;
  const double rayleigh_limit = policy.max_rayleigh_fraction * rep.rayleigh;
  const double bond_limit = rep.bond_period > 0.0 ? rep.bond_period / 20.0 : std::numeric_limits<double>::infinity();
  std::ostringstream m;
  m << "time step " << rep.dt << " s = " << 100.0 * rep.dt / rep.rayleigh << " % of the Rayleigh time "
    << rep.rayleigh << " s (limit " << 100.0 * policy.max_rayleigh_fraction << " %); Hertz contact time at "
    << policy.max_impact_speed << " m/s is " << rep.contact_time << " s = " << rep.contact_time / rep.dt
    << " steps (need >= " << policy.min_steps_per_contact << ")";
  if (rep.bond_period > 0.0) m << "; bond period " << rep.bond_period << " s (need dt <= period/20)";
  rep.accepted = rep.dt <= rayleigh_limit * (1 + 1e-12) && rep.dt <= contact_limit * (1 + 1e-12) && rep.dt <= bond_limit;
  rep.message = m.str();
  if (!rep.accepted && !policy.allow_unsafe)
    throw ConfigError(rep.message + ". Lower time_step.dt (or time_step.rayleigh_fraction), or set "
                                    "time_step.allow_unsafe: true to run anyway");
  return rep;
}

}  // namespace tillage::dem
