// EDEM-style bonding (a Potyondy-Cundall parallel bond): a cylinder of radius R_b between two
// particle centres carrying normal and shear force and twisting and bending moment, each built up
// incrementally from the relative motion with stiffness per unit area. A bond breaks, for good,
// when the tensile stress -Fn/A + |Mt| R_b / I exceeds the critical normal stress or the shear
// stress |Ft|/A + |Mn| R_b / J exceeds the critical shear stress. With ends_with_contact, a bond
// also ends when its pair separates beyond the formation range formation_ratio x (ri + rj): in
// EDEM a bond is a property of a contact found with the contact radius, and goes with it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "dem/engine.h"
#include "dem/neighbor_list.h"

namespace tillage::dem {

struct BondParameters {
  double normal_stiffness = 4000.0;      // per unit area, N/m3
  double shear_stiffness = 5500.0;       // per unit area, N/m3
  double critical_normal_stress = 4000;  // Pa
  double critical_shear_stress = 9000;   // Pa
  double disc_radius = 0.0;              // m; 0: the smaller of the two particle radii
  double formation_ratio = 1.0;          // bond pairs with centre distance < ratio * (ri + rj)
  bool ends_with_contact = false;        // also break beyond break_ratio (ri + rj) (EDEM's contact radius)
  double break_ratio = 0.0;              // 0: the formation_ratio
  void validate() const;
  double separation_ratio() const { return break_ratio > 0.0 ? break_ratio : formation_ratio; }
};

enum class BreakCause : uint8_t { tension, shear, separation };

struct BondBreak {
  uint32_t id_i, id_j;  // stable particle ids
  double time;
  BreakCause cause;
  Vec3 position;        // midpoint at breakage
};

struct Bond {
  uint32_t i, j;
  double disc_radius;
  double normal_force = 0.0;          // > 0 compression (force on i is -normal_force n)
  Vec3 shear_force = Vec3::Zero();    // on i
  double twist_moment = 0.0;          // on i, along n
  Vec3 bend_moment = Vec3::Zero();    // on i
};

class BondEngine final : public ForceEngine {
 public:
  explicit BondEngine(BondParameters params);
  std::string name() const override { return "bonds"; }
  // Bonds every pair of particles closer than formation_ratio (ri + rj) whose centres both lie in
  // the box [zone_lo, zone_hi); returns bonds made. Pairs inside one clump are skipped (already rigid).
  size_t form(const Particles& p, const Vec3& zone_lo = Vec3::Constant(-1e300), const Vec3& zone_hi = Vec3::Constant(1e300));
  void compute(StepContext& ctx) override;
  void on_permute(const std::vector<uint32_t>& order, const std::vector<uint32_t>& new_of_old) override;
  size_t bytes() const override;
  void save_state(StateWriter& w, const std::string& prefix) const override;
  void load_state(const StateReader& r, const std::string& prefix, size_t particles) override;

  const std::vector<Bond>& bonds() const { return bonds_; }
  const std::vector<BondBreak>& breaks() const { return breaks_; }
  size_t formed() const { return formed_; }
  void replace_bonds(std::vector<Bond> b) { bonds_ = std::move(b); }  // a loaded bed's bonds
  const BondParameters& parameters() const { return params_; }
  double max_stiffness(const Particles& p) const;  // largest kn A over bonds, N/m (time-step check)
  void set_periodic(const PeriodicY& p) { periodic_ = p; }

 private:
  struct BlockState;  // a block of bonds' intermediate results
  struct EndedBond {
    size_t index;  // in bonds_
    BreakCause cause;
  };
  void compute_block(StepContext& ctx, long lo, long hi, BlockState& s, Vec3* F, Vec3* T, std::vector<EndedBond>& ended);
  [[gnu::always_inline]] inline void load_and_apply(const Particles& p, long bi, double dt, const Vec3& n, double vn,
                                                    const Vec3& vt, double wn, const Vec3& wt, double shear_scale,
                                                    double bend_scale, Vec3* F, Vec3* T, std::vector<EndedBond>& ended);
  void remove_ended(const Particles& p, double time);

  BondParameters params_;
  PeriodicY periodic_;
  std::vector<Bond> bonds_;
  std::vector<BondBreak> breaks_;
  size_t formed_ = 0;
  std::vector<std::vector<EndedBond>> ended_;  // this step's, per thread
  std::vector<EndedBond> ended_all_;           // this step's, in bond order
};

}  // namespace tillage::dem
