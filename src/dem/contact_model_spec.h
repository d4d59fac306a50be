// Names of the sub-models a scene lists per slot, and the factory that turns them into a force
// engine whose inner loop is compiled for exactly that combination.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "dem/engine.h"
#include "dem/material.h"
#include "dem/neighbor_list.h"

namespace tillage::dem {

// Raised whenever a sub-model's force law changes for the same parameters (2: JKR's gamma as
// EDEM's, EDEM's per-particle rolling torque; 3: JKR's contact radius in closed form, the same law
// to round-off, raised so that a run from a cached bed is the run a fresh checkout makes). Prepared
// beds are keyed by it, so a cached bed made under an older law is prepared again.
constexpr int kContactLawRevision = 3;

struct ContactModelSpec {
  std::string normal = "hertz";
  std::string cohesion = "none";
  std::string damping = "hertz_mindlin";
  std::string tangential = "mindlin";
  std::string rolling = "none";
  void validate() const;  // ConfigError naming the slot and the allowed names
  int history_stride() const;
  // Per history entry, its factor when i and j trade places in the neighbour list (-1: negates).
  std::vector<double> history_swap_sign() const;
  bool reaches_beyond_contact() const;  // its cohesion acts across a gap (range() may be > 0)
  std::string describe() const;
};

std::vector<std::string> allowed_models(const std::string& slot);  // throws for an unknown slot, naming the slots

// Cohesive reach beyond touching of material pair (a, b) at effective radius r_eff.
double pair_reach(const ContactModelSpec& spec, const MaterialTable& materials, int a, int b, double r_eff);
// Largest cohesive reach beyond touching over all material pairs for spheres up to r_max.
double interaction_range(const ContactModelSpec& spec, const MaterialTable& materials, double r_max);

std::unique_ptr<ForceEngine> make_pair_force_engine(const ContactModelSpec& spec, const MaterialTable& materials,
                                                    NeighborList& list);

}  // namespace tillage::dem
