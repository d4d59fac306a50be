#include "dem/stability_cases.h"

#include <algorithm>
#include <cmath>

#include "dem/simulation.h"

namespace tillage::dem {

std::vector<StabilityCase> standard_stability_cases() {
  std::vector<StabilityCase> out;
  for (double g : {1e6, 1e8, 7.9e10})
    for (double f : {0.05, 0.2, 0.4, 1.0, 1.5})
      for (double v : {1.0, 20.0}) out.push_back({g, f, v, 0.5, 0.0});
  for (double e : {0.01, 0.99}) out.push_back({1e6, 0.2, 5.0, e, 0.0});
  for (double gamma : {4.19, 50.0}) out.push_back({1e6, 0.2, 1.0, 0.3, gamma});
  return out;
}

const char* to_string(StabilityOutcome::Status s) {
  switch (s) {
    case StabilityOutcome::Status::ran: return "ran";
    case StabilityOutcome::Status::refused: return "refused";
    case StabilityOutcome::Status::stopped: return "stopped by guard";
  }
  return "?";
}

StabilityOutcome run_stability_case(const StabilityCase& c) {
  const double r = 0.005, rho = 2650.0, nu = 0.3;
  MaterialTable t;
  t.add({"soil", rho, c.shear_modulus, nu});
  t.add({"steel", 7850.0, 7.9e10, 0.3});
  PairParameters pp;
  pp.set("restitution", c.restitution).set("friction", 0.5).set("surface_energy", c.surface_energy);
  t.set_pair(0, 0, pp);
  t.set_pair(0, 1, pp);
  SimulationConfig cfg;
  cfg.model.cohesion = c.surface_energy > 0.0 ? "jkr" : "none";
  cfg.gravity = Vec3::Zero();
  cfg.time_step.max_impact_speed = c.impact_speed;
  cfg.dt = c.rayleigh_fraction * rayleigh_time(r, rho, c.shear_modulus, nu);
  cfg.guard.check_interval = 1;
  cfg.guard.max_speed = 3.0 * c.impact_speed;
  StabilityOutcome out;
  try {
    Simulation sim(t, cfg);
    sim.particles().add_sphere(Vec3(0, 0, r + c.impact_speed * cfg.dt), r, rho, 0);
    sim.particles().v[0] = Vec3(0, 0, -c.impact_speed);
    PlaneWall floor;
    floor.material = 1;
    sim.walls().add(floor);
    sim.initialize();
    out.steps_per_contact = sim.time_step_report().contact_time / sim.dt();
    const double ke0 = sim.kinetic_energy();
    double ke_max = ke0;
    bool touched = false;
    const double reach = pair_reach(cfg.model, t, 0, 1, r);
    for (long s = 0; s < 200000; ++s) {
      sim.step();
      ke_max = std::max(ke_max, sim.kinetic_energy());
      const double gap = sim.particles().x[0].z() - r;
      if (gap < 0.0) touched = true;
      // Done once the sphere has left the wall (or, cohesive, has stuck and come to rest).
      if (touched && gap > reach + 1e-9) break;
      if (touched && c.surface_energy > 0.0 && sim.particles().v[0].norm() < 1e-4 * c.impact_speed) break;
    }
    out.status = StabilityOutcome::Status::ran;
    out.energy_ratio = ke_max / ke0;
    out.restitution_measured = std::max(0.0, sim.particles().v[0].z()) / c.impact_speed;
    out.message = sim.time_step_report().message;
  } catch (const ConfigError& e) {
    out.status = StabilityOutcome::Status::refused;
    out.message = e.what();
  } catch (const StabilityError& e) {
    out.status = StabilityOutcome::Status::stopped;
    out.message = e.what();
  }
  return out;
}

}  // namespace tillage::dem
