// The explicit structs that contact sub-models exchange. Every contact (particle pair, particle-wall,
// particle-triangle) is first reduced to a ContactGeometry; the sub-models then fill a ContactResult
// in a fixed order: normal -> cohesion -> damping -> tangential -> rolling.
#pragma once

#include "dem/types.h"

namespace tillage::dem {

struct ContactGeometry {
  Vec3 n;             // unit normal pointing from body i towards body j
  double overlap;     // > 0 when touching; < 0 is a gap (only seen by cohesive models)
  double r_eff;       // R* = ri rj / (ri + rj); ri for a wall
  double radius_i;    // ri
  double radius_j;    // rj; 0 for a wall or tool, a rigid surface taken as flat
  double m_eff;       // m* = mi mj / (mi + mj); mi for a wall
  double lever_i;     // distance from the centre of i to the contact point
  double lever_j;     // same for j; 0 for a wall or tool, which takes no rolling torque
  Vec3 v_rel;         // velocity of i relative to j at the contact point
  Vec3 omega_i;       // angular velocity of i
  Vec3 omega_j;       // of j (a wall's or tool's own)
  Vec3 omega_rel() const { return omega_i - omega_j; }
  // EDEM's rolling lever for a resistance shared by both bodies: the mean distance of the two
  // particles' centres to the contact point, or the particle's own against a wall or tool.
  double rolling_lever() const { return lever_j > 0.0 ? 0.5 * (lever_i + lever_j) : lever_i; }
};

struct ContactResult {
  double contact_radius = 0.0;  // a
  double normal_stiffness = 0.0;  // Sn = dFn/d(overlap) = 2 E* a
  double normal_force = 0.0;      // scalar along -n on i; > 0 repulsive
  double friction_load = 0.0;     // load of the Coulomb and rolling limits: repulsive part + damping
  Vec3 tangential_force = Vec3::Zero();  // on i
  Vec3 rolling_torque_i = Vec3::Zero();
  Vec3 rolling_torque_j = Vec3::Zero();
  bool sliding = false;
};

}  // namespace tillage::dem
