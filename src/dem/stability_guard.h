// Detects a run going bad within one check interval and stops it with a message that says what,
// where, when and which parameter to change. Never lets a NaN through silently.
#pragma once

#include "dem/clumps.h"
#include "dem/engine.h"

namespace tillage::dem {

struct GuardConfig {
  int check_interval = 100;          // steps between checks
  double max_overlap_fraction = 0.2; // overlap / smaller radius
  double max_speed = 100.0;          // m/s, any sphere
  double max_kinetic_energy = 0.0;   // J; 0: no total-energy bound
};

class StabilityGuard {
 public:
  explicit StabilityGuard(GuardConfig cfg);
  const GuardConfig& config() const { return cfg_; }
  // `worst` is the deepest overlap the force engines saw since the last check (every step's
  // contacts, so a transient overlap between checks is not missed).
  void check(const Particles& p, const Clumps& c, const ForceEngine::OverlapRecord& worst, double time, long step,
             double dt) const;

 private:
  GuardConfig cfg_;
};

}  // namespace tillage::dem
