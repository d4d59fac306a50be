// The angle-of-repose measurement on synthetic heaps whose angle is known by construction.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "metrics/repose.h"
#include "scene/repose_rig.h"

namespace tillage::metrics {
namespace {

constexpr double kG = 9.81;

// A cone of equal spheres filling z <= (R - r) tan(angle): a hexagonal-ish packing on a jittered
// grid, so the surface is as rough as a real heap's.
dem::Particles cone_heap(double angle_deg, double radius, double r, unsigned seed, double tilt_azimuth_deg = -1) {
  dem::Particles p;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.2 * r, 0.2 * r);
  const double t = std::tan(angle_deg * dem::kPi / 180.0);
  for (double x = -radius; x <= radius; x += 2 * r)
    for (double y = -radius; y <= radius; y += 2 * r) {
      double rho = std::hypot(x, y);
      double local = t;
      if (tilt_azimuth_deg >= 0 && std::atan2(y, x) > 0) local = std::tan((angle_deg + 10) * dem::kPi / 180.0);
      const double top = (radius - rho) * local;
      for (double z = r; z + r <= top + 1e-12; z += 2 * r)
        p.add_sphere(dem::Vec3(x + jitter(rng), y + jitter(rng), z), r, 2650, 0);
    }
  return p;
}

TEST(ReposeMetric, RecoversTheConeAngle) {
  for (double angle : {25.0, 39.0, 50.0}) {
    const dem::Particles p = cone_heap(angle, 0.15, 0.002, 7);
    const ReposeMeasurement m = measure_repose(p, dem::Vec3::Zero(), 0.0, kG, 3);
    EXPECT_NEAR(m.angle_deg, angle, 1.5) << angle;
    EXPECT_EQ(m.per_azimuth_deg.size(), 3u);
    EXPECT_NEAR(m.heap_radius, 0.15, 0.01);
  }
}

TEST(ReposeMetric, ItsProfilesAreTheConesSurfaceAndTheFittedLineItsFlank) {
  const double angle = 39.0, radius = 0.15, r = 0.002, t = std::tan(angle * dem::kPi / 180.0);
  const ReposeMeasurement m = measure_repose(cone_heap(angle, radius, r, 7), dem::Vec3::Zero(), 0.0, kG, 3);
  ASSERT_EQ(m.profiles.size(), 3u);
  EXPECT_NEAR(m.foot_radius, radius, 0.01);
  for (size_t a = 0; a < 3; ++a) {
    const AzimuthProfile& p = m.profiles[a];
    EXPECT_DOUBLE_EQ(p.azimuth_deg, 120.0 * a);
    EXPECT_DOUBLE_EQ(std::atan(std::fabs(p.slope)) * 180.0 / dem::kPi, m.per_azimuth_deg[a]);
    // The fitted line is the flank: the cone's height at the axis, its slope.
    EXPECT_NEAR(p.intercept, radius * t, 0.01);
    EXPECT_NEAR(p.slope, -t, 0.05);
    // On the flank, the surface read is the cone's within two grain diameters.
    ASSERT_EQ(p.r.size(), p.z.size());
    int on_flank = 0;
    for (size_t k = 0; k < p.r.size(); ++k) {
      if (p.r[k] < 0.25 * m.foot_radius || p.r[k] > 0.75 * m.foot_radius) continue;
      ASSERT_TRUE(std::isfinite(p.z[k])) << "r " << p.r[k];
      EXPECT_NEAR(p.z[k], (radius - p.r[k]) * t, 4.0 * r) << "r " << p.r[k];
      ++on_flank;
    }
    EXPECT_GE(on_flank, 5);
  }
}

TEST(ReposeMetric, AveragesTheAzimuths) {
  // Half the heap is 10 deg steeper: azimuth 0 (on the boundary), 120 (steep), 240 (shallow).
  const dem::Particles p = cone_heap(35.0, 0.15, 0.002, 3, 0.0);
  const ReposeMeasurement m = measure_repose(p, dem::Vec3::Zero(), 0.0, kG, 3);
  EXPECT_NEAR(m.per_azimuth_deg[1], 45.0, 2.0);
  EXPECT_NEAR(m.per_azimuth_deg[2], 35.0, 2.0);
  double mean = (m.per_azimuth_deg[0] + m.per_azimuth_deg[1] + m.per_azimuth_deg[2]) / 3.0;
  EXPECT_NEAR(m.angle_deg, mean, 1e-12);
}

TEST(ReposeMetric, TheStreamAndGrainsThatRolledAwayAreNotTheHeap) {
  // A 39 deg cone of 0.15 m on a 0.5 m plate, with what a funnel run still has at its end: the
  // stream falling onto its top (a column up to 0.3 m at 1.5 m/s) and 40 grains that rolled to
  // 0.2-0.34 m across the plate. The angle, the height and the foot are the cone's: reading the
  // foot at the farthest grain on the plate puts the flank on the flat plate (26.6 deg here),
  // and the stream's top is not the heap's.
  dem::Particles p = cone_heap(39.0, 0.15, 0.002, 11);
  const double cone_top = 0.15 * std::tan(39.0 * dem::kPi / 180.0);
  for (double z = cone_top; z < 0.3; z += 0.004) p.v[p.add_sphere(dem::Vec3(0.0, 0.0, z), 0.002, 2650, 0)] = {0, 0, -1.5};
  for (int k = 0; k < 40; ++k) {
    const double phi = 2.0 * dem::kPi * k / 40.0 + 0.05, rho = 0.2 + 0.14 * k / 39.0;
    p.add_sphere(dem::Vec3(rho * std::cos(phi), rho * std::sin(phi), 0.002), 0.002, 2650, 0);
  }
  const ReposeMeasurement m = measure_repose(p, dem::Vec3::Zero(), 0.0, kG, 3);
  EXPECT_NEAR(m.angle_deg, 39.0, 1.5);
  EXPECT_NEAR(m.heap_height, cone_top, 0.01);
  EXPECT_NEAR(m.heap_radius, 0.15, 0.01);
  // Where one grain's fall through its own radius reaches 1.5 m/s (g = 1.5^2 / (2 r) = 562.5),
  // the stream is "still" and its column tops the heap at 0.3 m: the scene's gravity is used.
  const ReposeMeasurement heavy = measure_repose(p, dem::Vec3::Zero(), 0.0, 600.0, 3);
  EXPECT_NEAR(heavy.heap_height, 0.3, 0.005);
  EXPECT_THROW(measure_repose(p, dem::Vec3::Zero(), 0.0, 0.0, 3), dem::ConfigError);
}

TEST(ReposeMetric, TooSmallAHeapIsRefused) {
  dem::Particles p;
  p.add_sphere(dem::Vec3::Zero(), 0.002, 2650, 0);
  EXPECT_THROW(measure_repose(p, dem::Vec3::Zero(), -0.002, kG, 3), dem::ConfigError);
}

// The rig reads a heap only when it is most of the filling: the same 35 deg cone is the heap of a
// funnel that emptied, and a trickle under an arched outlet when the filling was three times it.
TEST(ReposeMetric, TheRigReadsNoHeapUnderAnArchedOutlet) {
  const dem::Particles p = cone_heap(35.0, 0.15, 0.002, 7);
  const auto emptied = scene::read_heap(p, p.size(), dem::Vec3::Zero(), kG, 3);
  ASSERT_TRUE(emptied.has_value());
  EXPECT_NEAR(emptied->angle_deg, 35.0, 1.5);
  EXPECT_TRUE(scene::read_heap(p, 2 * p.size(), dem::Vec3::Zero(), kG, 3).has_value());  // half: the bound
  EXPECT_FALSE(scene::read_heap(p, 3 * p.size(), dem::Vec3::Zero(), kG, 3).has_value());
}

}  // namespace
}  // namespace tillage::metrics
