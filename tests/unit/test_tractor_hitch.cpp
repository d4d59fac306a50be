// The tractor of config/machine/tractor.yaml with the implements of urdf/: ISO 730 cat II
// numbers, a hitch that lifts monotonically over its range, the 3D implement pose, and the
// depth inverse (implement depth reference -> rockshaft angle) to 1e-9 rad.
#include <gtest/gtest.h>

#include <cmath>

#include "hitch_fixtures.h"
#include "machine/implement_pose.h"
#include "machine/lockstep_draft.h"
#include "machine/machine_kinematics.h"
#include "machine/tractor_config.h"
#include "machine/urdf_check.h"
#include "config/yaml_reader.h"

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

namespace tillage::machine {
namespace {

MachineSpec plough_spec(DepthMode mode) {
  MachineSpec m;
  m.tractor_file = kRoot + "/config/machine/tractor.yaml";
  m.implement_file = kRoot + "/urdf/in_situ_plough.urdf";
  m.speed = kmh_to_ms(5.75);
  m.ramp_time = 0.5;
  m.depth.mode = mode;
  m.depth.working_depth = 0.2;
  m.depth.draft_set_point = 2000.0;
  m.depth.draft_gain = 1e-4;
  return m;
}

TEST(MachineKinematics, TravelsAtTheSetSpeedWithTheImplementAtDepth) {
  MachineKinematics k = MachineKinematics::load(plough_spec(DepthMode::position));
  k.advance(2.0);
  const MachineState s = k.state();
  EXPECT_NEAR(s.depth, 0.2, 1e-9);
  EXPECT_NEAR(s.velocity, 5.75 / 3.6, 1e-12);
  EXPECT_NEAR(s.distance, 5.75 / 3.6 * (2.0 - 0.25), 1e-12);  // linear ramp: half the ramp time lost
  // Wheels roll without slip: angle x radius = distance (modulo a turn).
  for (size_t i = 0; i < s.tractor_joints.names.size(); ++i)
    if (s.tractor_joints.names[i] == "rear_wheel_left_joint") {
      EXPECT_NEAR(s.tractor_joints.velocities[i] * 0.75, s.velocity, 1e-12);
    }
}

TEST(MachineKinematics, DraftControlRaisesTheImplementWhenTheDraftIsTooHigh) {
  MachineKinematics k = MachineKinematics::load(plough_spec(DepthMode::draft));
  const double q0 = k.rockshaft();
  for (int i = 1; i <= 100; ++i) k.advance(0.01 * i, 4000.0);  // 2000 N over the set point for 1 s
  // gain 1e-4 rad/(s N) x 2000 N = 0.2 rad/s for 1 s.
  EXPECT_NEAR(k.rockshaft() - q0, 0.2, 1e-9);
  EXPECT_LT(k.state().depth, 0.2 - 0.05);
  MachineKinematics p = MachineKinematics::load(plough_spec(DepthMode::position));
  p.advance(1.0, 4000.0);
  EXPECT_NEAR(p.state().depth, 0.2, 1e-9);  // position control ignores the draft
}

TEST(MachineKinematics, BadMachineSectionsAreRefusedNamingTheKey) {
  const std::vector<std::pair<std::string, std::string>> cases{
      {"speed_kmh: -3", "speed_kmh"},
      {"speed_kmh: 5\ndepth_control: {mode: hover, working_depth: 0.2}", "position, draft, float"},
      {"speed_kmh: 5\ndepth_control: {working_depth: 0.2}\ndrives: [{joint: rotor_joint, gear_ratio: 2}]", "pto_rpm"},
      {"speed_kmh: 5\ndepth_control: {working_depth: 0.2}\nwheels: 4", "wheels"}};
  for (const auto& [extra, must_say] : cases) {
    YAML::Node n = YAML::Load("tractor: t.yaml\nimplement: i.urdf\n" + extra);
    if (!n["depth_control"]) n["depth_control"]["working_depth"] = 0.2;
    try {
      config::YamlReader r(n, "machine");
      read_machine_spec(r, "/");
      r.finish();
      ADD_FAILURE() << extra << " accepted";
    } catch (const dem::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(must_say), std::string::npos) << e.what();
    }
  }
}

// tractor_hitch_node's lockstep under draft control: the pose for tick k+1 comes from the draft
// stamped k, whichever of the clock and the draft arrives first; a draft stamped before the tick
// asked for is never used for it. (Ticks of 10 ms in nanoseconds.)
TEST(LockstepDraft, ThePoseAheadUsesTheDraftOfItsTickInEitherOrder) {
  constexpr int64_t ms = 1000000;
  LockstepDraft l(true);
  l.request(0, 10 * ms);  // tick 0: no draft exists yet; the pose comes at once with 0 N
  auto a = l.ready();
  ASSERT_TRUE(a);
  EXPECT_EQ(a->pose_ns, 10 * ms);
  EXPECT_EQ(a->draft, 0.0);
  EXPECT_FALSE(l.ready());  // answered once
  // Tick 10 ms: the clock first, the draft after it.
  l.request(10 * ms, 20 * ms);
  EXPECT_FALSE(l.ready());
  l.draft(10 * ms, 512.5);
  a = l.ready();
  ASSERT_TRUE(a);
  EXPECT_EQ(a->pose_ns, 20 * ms);
  EXPECT_EQ(a->draft, 512.5);
  // Tick 20 ms: the draft first.
  l.draft(20 * ms, 600.0);
  l.request(20 * ms, 30 * ms);
  a = l.ready();
  ASSERT_TRUE(a);
  EXPECT_EQ(a->draft, 600.0);
  EXPECT_EQ(l.stale(), 0);
  // Tick 30 ms asked for while the only draft about is a repeat of 20 ms's: stale, not used.
  l.request(30 * ms, 40 * ms);
  l.draft(20 * ms, 600.0);
  EXPECT_FALSE(l.ready());
  EXPECT_EQ(l.stale(), 1);
  l.draft(30 * ms, 700.0);
  a = l.ready();
  ASSERT_TRUE(a);
  EXPECT_EQ(a->draft, 700.0);
  // A draft left unused past the tick that comes next is stale too.
  l.draft(35 * ms, 1.0);
  l.request(40 * ms, 50 * ms);
  EXPECT_EQ(l.stale(), 2);
  EXPECT_FALSE(l.ready());
}

TEST(LockstepDraft, WithoutDraftControlEveryRequestIsAnsweredAtOnce) {
  LockstepDraft l(false);
  l.draft(5, 42.0);
  l.request(10, 20);  // a draft older than the tick: position control does not read it anyway
  const auto a = l.ready();
  ASSERT_TRUE(a);
  EXPECT_EQ(a->pose_ns, 20);
  EXPECT_EQ(l.stale(), 0);
}

}  // namespace
}  // namespace tillage::machine
