// Small scenes for the physics tests: two-body impacts built directly on the core API.
#pragma once

#include <cmath>

#include "dem/simulation.h"

namespace tillage::test {

using dem::Vec3;

inline dem::MaterialTable one_material(double G, double nu, double rho, const dem::PairParameters& pp,
                                       bool with_wall = true) {
  dem::MaterialTable t;
  t.add({"soil", rho, G, nu});
  t.set_pair(0, 0, pp);
  if (with_wall) {
    t.add({"wall", rho, G, nu});  // same elastic constants: E* for sphere-wall is then E/(2(1-nu^2))
    t.set_pair(0, 1, pp);
  }
  return t;
}

inline dem::SimulationConfig config(const std::string& damping, const std::string& tangential, double dt,
                                    const Vec3& gravity = Vec3::Zero()) {
  dem::SimulationConfig c;
  c.model.damping = damping;
  c.model.tangential = tangential;
  c.dt = dt;
  c.gravity = gravity;
  c.time_step.allow_unsafe = false;
  c.time_step.max_impact_speed = 20.0;
  c.time_step.min_steps_per_contact = 5.0;
  c.guard.max_speed = 1e3;
  c.guard.max_overlap_fraction = 0.3;  // the 5 m/s wall impact reaches ~20 % on soft spheres
  return c;
}

// Runs until the bodies separate after touching (or max_steps), returns the contact duration.
template <class Touching>
double run_through_contact(dem::Simulation& sim, Touching touching, long max_steps) {
  bool started = false;
  double t_start = 0.0;
  for (long s = 0; s < max_steps; ++s) {
    sim.step();
    const bool now = touching();
    if (now && !started) {
      started = true;
      t_start = sim.time() - 0.5 * sim.dt();
    }
    if (started && !now) return sim.time() - 0.5 * sim.dt() - t_start;
  }
  return -1.0;
}

}  // namespace tillage::test
