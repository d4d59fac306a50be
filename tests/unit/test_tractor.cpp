// Tractor travel, PTO and depth control against closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "hitch_fixtures.h"
#include "machine/tractor.h"

namespace tillage::machine {
namespace {

TEST(Tractor, UnitsRampAndPto) {
  EXPECT_DOUBLE_EQ(kmh_to_ms(5.75), 5.75 / 3.6);  // seed 000's plough speed, 1.597 m/s
  TractorMotion m{kmh_to_ms(3.6), 2.0};
  EXPECT_DOUBLE_EQ(m.velocity(1.0), 0.5);
  EXPECT_DOUBLE_EQ(m.distance(2.0), 1.0);          // half the ramp time at full speed
  EXPECT_DOUBLE_EQ(m.distance(5.0), 1.0 + 3.0);
  EXPECT_NEAR(rotor_speed(540.0, 240.0 / 540.0), 240.0 * 2 * dem::kPi / 60.0, 1e-12);  // seed 002 rotor
  EXPECT_THROW((TractorMotion{-1.0, 0.0}).validate(), dem::ConfigError);
  EXPECT_THROW(parse_depth_mode("auto"), dem::ConfigError);
}

// Draft control against a linear soil: draft = k x (depth of the lower pin below z0). The
// controller settles where the draft equals its set point: depth = F_set / k.
TEST(Tractor, DraftControlSettlesAtTheSetPointDepth) {
  const HitchGeometry g = parallelogram_hitch();
  const double z0 = -0.5, k = 20000.0, set = 4000.0;  // expected depth 0.2 m: pin at z = -0.7
  DepthControl c;
  c.mode = DepthMode::draft;
  c.draft_set_point = set;
  c.draft_gain = 5e-5;  // time constant ~2.5 s on this linkage
  c.max_rate = 0.5;
  double angle = -0.5;  // starts high, out of the soil
  for (int i = 0; i < 40000; ++i) {  // 40 s
    const double depth = std::max(0.0, z0 - solve_hitch(g, angle).lower_pin.z);
    angle = c.update(g, angle, k * depth, 1e-3);
  }
  EXPECT_NEAR(z0 - solve_hitch(g, angle).lower_pin.z, set / k, 1e-4);
  // Position control leaves the angle alone.
  DepthControl p;
  EXPECT_DOUBLE_EQ(p.update(g, -1.0, 1e5, 1.0), -1.0);
}

}  // namespace
}  // namespace tillage::machine
