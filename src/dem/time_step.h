// Time-step limits. The Rayleigh time bounds the shear-wave step; the Hertz contact time at the
// fastest expected impact bounds how many steps resolve one collision.
#pragma once

#include <string>

#include "dem/material.h"
#include "dem/particles.h"

namespace tillage::dem {

// pi R sqrt(rho / G) / (0.1631 nu + 0.8766)
double rayleigh_time(double radius, double density, double shear_modulus, double poisson);
// Duration of an undamped Hertz impact: 2.87 (m*^2 / (R* E*^2 v))^(1/5)
double hertz_contact_time(double m_eff, double r_eff, double e_star, double impact_speed);

struct TimeStepPolicy {
  double rayleigh_fraction = 0.2;      // default dt as a fraction of the Rayleigh time
  double max_rayleigh_fraction = 0.4;  // refuse dt above this
  double max_impact_speed = 7.0;       // m/s, fastest expected impact (tool tip speed)
  double min_steps_per_contact = 5.0;  // refuse dt above t_contact / this
  bool allow_unsafe = false;           // explicit override: warn instead of refusing
};

struct TimeStepReport {
  double dt = 0.0;
  double rayleigh = 0.0;          // smallest over particle sizes and materials
  double contact_time = 0.0;      // shortest Hertz contact at max_impact_speed
  double bond_period = 0.0;       // shortest bond oscillation period (0: no bonds)
  bool accepted = true;
  std::string message;            // both numbers and the limits, always filled
};

// Evaluates dt (or picks the default when dt <= 0) for the particles in p and all material pairs
// they can have with each other and with `wall_materials`. Throws ConfigError when the step is
// above a limit and allow_unsafe is false.
TimeStepReport check_time_step(double dt, const Particles& p, const MaterialTable& materials,
                               const TimeStepPolicy& policy, double max_bond_stiffness = 0.0);

}  // namespace tillage::dem
