// Three-point hitch kinematics in the tractor's side plane (x rearward from the tractor,
// z up, metres and radians). The closed linkage: the rockshaft turns the lift arm; the lift rod
// joins the arm's end to a point on the lower link; the lower link's end is the implement's
// lower hitch pin; the top link joins the tractor to the top pin; lower and top pins are the mast
// height apart. Solved from the rockshaft angle, and back from a target lower-pin height.
#pragma once

#include <string>

#include "dem/types.h"

namespace tillage::machine {

struct Point2 {
  double x = 0.0, z = 0.0;
};

struct HitchGeometry {
  Point2 lower_link_pivot;         // on the tractor
  Point2 top_link_pivot;           // on the tractor
  Point2 rockshaft;                // lift arm pivot
  double lower_link_length = 0.0;  // pivot to lower hitch pin
  double top_link_length = 0.0;    // tractor pivot to top pin (fixed turnbuckle setting)
  double mast_height = 0.0;        // lower pin to top pin on the implement
  double lift_arm_length = 0.0;
  double lift_rod_length = 0.0;
  double lift_rod_attach = 0.0;    // distance along the lower link from its pivot to the lift rod
  double rockshaft_min = 0.0, rockshaft_max = 0.0;  // allowed rockshaft angles (rad)
  void validate() const;
};

struct HitchState {
  double rockshaft = 0.0;
  double lower_link_angle = 0.0;  // from +x, rad
  Point2 lift_arm_end, lift_rod_attach, lower_pin, top_pin;
  double mast_pitch = 0.0;        // tilt of the mast from vertical, rad (+: top pin rearward)
};

// Throws ConfigError if the angle is outside the limits or the linkage cannot close there.
HitchState solve_hitch(const HitchGeometry& g, double rockshaft);
// Rockshaft angle that puts the lower pin at height z (ConfigError if unreachable, stating the
// reachable range). tolerance in metres.
double rockshaft_for_lower_pin_height(const HitchGeometry& g, double z, double tolerance = 1e-12);

}  // namespace tillage::machine
