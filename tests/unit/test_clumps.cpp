// Clump mass properties against closed forms, and torque-free rotation.
#include <gtest/gtest.h>

#include "dem/clumps.h"
#include "dem_fixtures.h"

namespace tillage::test {
namespace {

constexpr double kR = 0.003;

TEST(Clumps, SeparateSpheresHaveTheParallelAxisInertia) {
  // Two spheres 3R apart: V = 2 (4/3 pi R^3); I_axis = 2 (2/5) R^2 V_s; I_perp adds V_s (1.5 R)^2 each.
  const auto t = dem::make_clump_template("pair", {Vec3(-1.5 * kR, 0, 0), Vec3(1.5 * kR, 0, 0)}, {kR, kR}, 128);
  const double vs = 4.0 / 3.0 * dem::kPi * kR * kR * kR;
  EXPECT_NEAR(t.volume / (2 * vs), 1.0, 0.005);
  const double i_axis = 2 * 0.4 * vs * kR * kR;
  const double i_perp = 2 * (0.4 * vs * kR * kR + vs * 2.25 * kR * kR);
  EXPECT_NEAR(t.inertia_per_density.minCoeff() / i_axis, 1.0, 0.01);
  EXPECT_NEAR(t.inertia_per_density.maxCoeff() / i_perp, 1.0, 0.01);
}

TEST(Clumps, OverlapsAreNotCountedTwice) {
  // Three spheres in a row, centres R apart: two lenses of volume pi (4R + d)(2R - d)^2 / 12 with
  // d = R, i.e. 5 pi R^3 / 12 each; the union is 4 pi R^3 - 5/6 pi R^3 = 19/6 pi R^3.
  const auto t = dem::standard_clump("three_sphere", kR);
  EXPECT_NEAR(t.volume / (19.0 / 6.0 * dem::kPi * kR * kR * kR), 1.0, 0.005);
  // Principal frame: centre of mass at the origin.
  Vec3 c = Vec3::Zero();
  for (const auto& o : t.offsets) c += o;
  EXPECT_LT(c.norm(), 1e-9);
}

TEST(Clumps, EveryStandardShapeHasPositiveMassProperties) {
  for (const auto& s : dem::standard_clump_shapes()) {
    const auto t = dem::standard_clump(s, kR);
    EXPECT_GT(t.volume, 0.0) << s;
    EXPECT_GT(t.inertia_per_density.minCoeff(), 0.0) << s;
    // Triangle inequality of principal moments (a physical inertia tensor).
    const Vec3 i = t.inertia_per_density;
    EXPECT_LE(i.maxCoeff(), i.sum() - i.maxCoeff() + 1e-18) << s;
  }
  EXPECT_THROW(dem::standard_clump("pyramid", kR), dem::ConfigError);
}

TEST(Clumps, TorqueFreeRotationConservesAngularMomentumAndEnergy) {
  dem::PairParameters pp;
  dem::Simulation sim(one_material(1e6, 0.3, 2650, pp, false), config("hertz_mindlin", "mindlin", 1e-5));
  const auto t = dem::standard_clump("cylinder", kR);
  dem::add_clump(sim.particles(), sim.clumps(), t, Vec3::Zero(), dem::Quat(Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized())),
                 2650, 0);
  auto& c = sim.clumps();
  const dem::Mat3 rot = c.q[0].toRotationMatrix();
  c.angular_momentum[0] = rot * (c.inertia[0].asDiagonal() * Vec3(30, 5, 1));
  c.omega[0] = rot * Vec3(30, 5, 1);
  sim.initialize();
  const Vec3 l0 = c.angular_momentum[0];
  const double e0 = 0.5 * l0.dot(c.omega[0]);
  double e_max_dev = 0.0;
  for (int s = 0; s < 20000; ++s) {
    sim.step();
    e_max_dev = std::max(e_max_dev, std::fabs(0.5 * c.angular_momentum[0].dot(c.omega[0]) / e0 - 1.0));
  }
  EXPECT_LT((c.angular_momentum[0] - l0).norm() / l0.norm(), 1e-12);
  EXPECT_LT(e_max_dev, 1e-3);
  // Members stay rigidly attached: pairwise distances unchanged.
  const auto& p = sim.particles();
  EXPECT_NEAR((p.x[0] - p.x[1]).norm(), (t.offsets[0] - t.offsets[1]).norm(), 1e-12);
}

}  // namespace
}  // namespace tillage::test
