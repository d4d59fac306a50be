// The implement's pose in 3D from the side-plane hitch solution (REP 103 axes: x forward, y left,
// z up; tractor base_link on the ground below the rear axle), and the inverse the hitch needs: the
// rockshaft angle that puts a point of the implement (its depth reference, e.g. the share's edge)
// at a height - the implement pitches as the hitch moves, so the pin height alone is not enough.
#pragma once

#include "machine/hitch.h"

namespace tillage::machine {

// implement_hitch frame (midway between the lower pins, z towards the top pin) in base_link.
Eigen::Isometry3d implement_pose(const HitchState& s);

// Height above the ground of `point` (implement_hitch frame) at rockshaft angle q.
double point_height(const HitchGeometry& g, const dem::Vec3& point, double q);

// Rockshaft angle putting `point` at height z (m; negative below the surface). Searches the
// rockshaft range for the branch where the height rises with the angle; ConfigError naming the
// reachable range when z is out of reach.
double rockshaft_for_point_height(const HitchGeometry& g, const dem::Vec3& point, double z, double tolerance = 1e-10);

}  // namespace tillage::machine
