// The stiff and extreme cases of the stability study: a sphere hitting a wall with a given
// shear modulus, time-step fraction, impact speed, restitution and surface energy. Each case
// either runs (bounded energy, restitution measured) or is refused by the time-step check or
// stopped by the guard, with the message the user would see. Shared by the gtest and by
// tillage_stability, which writes docs/stability.md.
#pragma once

#include <string>
#include <vector>

namespace tillage::dem {

struct StabilityCase {
  double shear_modulus;      // Pa
  double rayleigh_fraction;  // dt / Rayleigh time
  double impact_speed;       // m/s
  double restitution;
  double surface_energy;     // J/m2 (JKR when > 0)
};

struct StabilityOutcome {
  enum class Status { ran, refused, stopped } status;
  double restitution_measured = 0.0;  // rebound / impact speed (ran, no cohesion)
  double energy_ratio = 0.0;          // max kinetic energy during the run / initial
  double steps_per_contact = 0.0;
  std::string message;
};

std::vector<StabilityCase> standard_stability_cases();
StabilityOutcome run_stability_case(const StabilityCase& c);
const char* to_string(StabilityOutcome::Status s);

}  // namespace tillage::dem
