// The hand-computed parallelogram hitch shared by the hitch and tractor tests.
#pragma once

#include <cmath>

#include "machine/hitch.h"

namespace tillage::machine {

// Lower and top links of length 1 from pivots 0.6 m apart, mast 0.6 m, so the mast stays
// vertical. Lift arm 0.5 m from (0.5, 0.8); rod sqrt(0.53) m to 0.5 m along the lower link.
// At rockshaft -90 deg the arm end is (0.5, 0.3); the rod end (0.3, -0.4) is 0.5 from the pivot
// and sqrt(0.2^2 + 0.7^2) = sqrt(0.53) from the arm end, so the lower pin is (0.6, -0.8) and the
// top pin (0.6, -0.2), 1 m from the top-link pivot (0, 0.6).
inline HitchGeometry parallelogram_hitch() {
  HitchGeometry g;
  g.lower_link_pivot = {0.0, 0.0};
  g.top_link_pivot = {0.0, 0.6};
  g.rockshaft = {0.5, 0.8};
  g.lower_link_length = 1.0;
  g.top_link_length = 1.0;
  g.mast_height = 0.6;
  g.lift_arm_length = 0.5;
  g.lift_rod_length = std::sqrt(0.53);
  g.lift_rod_attach = 0.5;
  // Working range: from the arm hanging just past vertical to 23 deg below horizontal, where the
  // lower pin rises monotonically (below -1.75 rad the rod pushes the link over its dead centre).
  g.rockshaft_min = -1.6;
  g.rockshaft_max = -0.4;
  return g;
}

}  // namespace tillage::machine
