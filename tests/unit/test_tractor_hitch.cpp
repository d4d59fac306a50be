// The tractor of config/machine/tractor.yaml with the implements of urdf/: ISO 730 cat II
// numbers, a hitch that lifts monotonically over its range, the 3D implement pose, and the
// depth inverse (implement depth reference -> rockshaft angle) to 1e-9 rad.
#include <gtest/gtest.h>

#include <cmath>

#include "hitch_fixtures.h"
#include "machine/implement_pose.h"
#include "machine/tractor_config.h"
#include "machine/urdf_check.h"

namespace tillage::machine {
namespace {

const std::string kRoot = TILLAGE_SOURCE_DIR;

TractorGeometry tractor() { return load_tractor_geometry(kRoot + "/config/machine/tractor.yaml"); }

TEST(TractorHitch, IsoCategoryTwoNumbers) {
  const TractorGeometry t = tractor();
  EXPECT_DOUBLE_EQ(t.lower_pin_spread, 0.825);
  EXPECT_DOUBLE_EQ(t.hitch.mast_height, 0.610);
  EXPECT_DOUBLE_EQ(t.pin_diameter, 0.028);
  EXPECT_GE(t.convergence_distance(), 1.8);  // ISO 730 cat II: 1800-2400 mm
  EXPECT_LE(t.convergence_distance(), 2.4);
}

TEST(TractorHitch, LiftsMonotonicallyWithTheMastNearVerticalAtWork) {
  const HitchGeometry g = tractor().hitch;
  double previous = -1e9;
  for (int i = 0; i <= 200; ++i) {
    const double q = g.rockshaft_min + (g.rockshaft_max - g.rockshaft_min) * i / 200;
    const HitchState s = solve_hitch(g, q);
    EXPECT_GT(s.lower_pin.z, previous) << "at " << q << " rad";
    previous = s.lower_pin.z;
    if (s.lower_pin.z > 0.2 && s.lower_pin.z < 0.6) {
      EXPECT_LT(std::fabs(s.mast_pitch), 5.0 * dem::kPi / 180) << q;
    }
  }
  EXPECT_LT(solve_hitch(g, g.rockshaft_min).lower_pin.z, 0.2);  // low enough for 250 mm deep work
  EXPECT_GT(solve_hitch(g, g.rockshaft_max).lower_pin.z, 0.8);  // transport height
}

TEST(TractorHitch, ImplementPoseOfTheParallelogramIsItsHandComputedPinAndLevel) {
  const HitchState s = solve_hitch(parallelogram_hitch(), -0.5 * dem::kPi);
  const Eigen::Isometry3d p = implement_pose(s);
  EXPECT_NEAR(p.translation().x(), -0.6, 1e-12);  // the side plane's x is rearward
  EXPECT_NEAR(p.translation().z(), -0.8, 1e-12);
  EXPECT_NEAR((p.linear() - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
  // The top pin of the implement frame lands on the linkage's top pin.
  const dem::Vec3 top = p * dem::Vec3(0, 0, 0.6);
  EXPECT_NEAR(top.x(), -s.top_pin.x, 1e-12);
  EXPECT_NEAR(top.z(), s.top_pin.z, 1e-12);
}

TEST(TractorHitch, DepthInverseRoundTripsForEveryImplement) {
  const HitchGeometry g = tractor().hitch;
  for (const std::string name : {"in_situ_plough", "subsoiler_roller", "strip_tiller", "disc_cultivator"}) {
    const std::string urdf = kRoot + "/urdf/" + name + ".urdf";
    const dem::Vec3 ref = link_pose_at_zero(urdf, "depth_reference").translation();
    const dem::Vec3 top = link_pose_at_zero(urdf, "implement_top_pin").translation();
    EXPECT_NEAR(top.z(), 0.610, 1e-9) << name;
    for (double depth : {0.06, 0.10, 0.15, 0.20, 0.25}) {
      const double q = rockshaft_for_point_height(g, ref, -depth, 1e-13);
      EXPECT_NEAR(point_height(g, ref, q), -depth, 1e-9) << name << " at " << depth;
      // Forward then inverse from the angle returns the angle.
      EXPECT_NEAR(rockshaft_for_point_height(g, ref, point_height(g, ref, q), 1e-14), q, 1e-9);
    }
    EXPECT_THROW(rockshaft_for_point_height(g, ref, -1.0), dem::ConfigError) << name;
    try {
      rockshaft_for_point_height(g, ref, -1.0);
    } catch (const dem::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("unreachable"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace tillage::machine
