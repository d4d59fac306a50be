// Three-point hitch kinematics: a hand-computed parallelogram linkage, forward/inverse round trip,
// monotone lift over the working range, refusal of unreachable targets and out-of-range angles.
#include <gtest/gtest.h>

#include <cmath>

#include "hitch_fixtures.h"

namespace tillage::machine {
namespace {

TEST(Hitch, HandComputedParallelogram) {
  const HitchState s = solve_hitch(parallelogram_hitch(), -dem::kPi / 2);
  EXPECT_NEAR(s.lift_arm_end.x, 0.5, 1e-12);
  EXPECT_NEAR(s.lift_arm_end.z, 0.3, 1e-12);
  EXPECT_NEAR(s.lift_rod_attach.x, 0.3, 1e-12);
  EXPECT_NEAR(s.lift_rod_attach.z, -0.4, 1e-12);
  EXPECT_NEAR(s.lower_pin.x, 0.6, 1e-12);
  EXPECT_NEAR(s.lower_pin.z, -0.8, 1e-12);
  EXPECT_NEAR(s.top_pin.x, 0.6, 1e-12);
  EXPECT_NEAR(s.top_pin.z, -0.2, 1e-12);
  EXPECT_NEAR(s.mast_pitch, 0.0, 1e-12);
}

TEST(Hitch, MastStaysVerticalInAParallelogramAndLiftIsMonotone) {
  const HitchGeometry g = parallelogram_hitch();
  double previous = -1e9;
  for (int k = 0; k <= 70; ++k) {
    const double a = g.rockshaft_min + (g.rockshaft_max - g.rockshaft_min) * k / 70.0;
    const HitchState s = solve_hitch(g, a);
    EXPECT_NEAR(s.mast_pitch, 0.0, 1e-9) << a;
    EXPECT_NEAR(std::hypot(s.lower_pin.x, s.lower_pin.z), 1.0, 1e-12);  // closure: link length kept
    EXPECT_GT(s.lower_pin.z, previous) << a;  // raising the arm raises the implement
    previous = s.lower_pin.z;
  }
}

TEST(Hitch, InverseRoundTripAndUnreachableDepth) {
  const HitchGeometry g = parallelogram_hitch();
  for (double a : {-1.55, -1.0, -0.5}) {
    const double z = solve_hitch(g, a).lower_pin.z;
    const double back = rockshaft_for_lower_pin_height(g, z, 1e-13);
    EXPECT_NEAR(solve_hitch(g, back).lower_pin.z, z, 1e-9);
    EXPECT_NEAR(back, a, 1e-9);
  }
  try {
    rockshaft_for_lower_pin_height(g, -5.0);
    FAIL() << "unreachable height accepted";
  } catch (const dem::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("unreachable"), std::string::npos) << e.what();
  }
  EXPECT_THROW(solve_hitch(g, 0.5), dem::ConfigError);  // outside the rockshaft limits
  HitchGeometry short_rod = g;
  short_rod.lift_rod_length = 0.05;  // cannot reach the lower link at all
  EXPECT_THROW(solve_hitch(short_rod, -1.6), dem::ConfigError);
}

}  // namespace
}  // namespace tillage::machine
