// Lateral periodicity: a strip of a wide machine without side walls. Spheres leave through one
// side and come back through the other, and collide with their neighbours across the boundary
// exactly as in the bulk.
#include <gtest/gtest.h>

#include "dem/mesh.h"
#include "dem_fixtures.h"

namespace tillage::test {
namespace {

constexpr double kR = 0.005, kW = 0.1;

dem::SimulationConfig periodic_config(double e) {
  (void)e;
  dem::SimulationConfig c = config("hertz_mindlin", "mindlin", 2e-6);
  c.periodic_y = {true, -0.5 * kW, kW};
  return c;
}

TEST(Periodic, CollisionAcrossTheBoundaryMatchesTheBulk) {
  for (double e : {0.3, 0.8}) {
    dem::PairParameters pp;
    pp.restitution = e;
    pp.friction = 0.5;
    auto run = [&](bool across) {
      dem::Simulation sim(one_material(1e7, 0.3, 2650, pp, false), periodic_config(e));
      auto& p = sim.particles();
      // Across: centres at +-(W/2 - R - gap/2), approaching through y = +-W/2.
      const double y = across ? 0.5 * kW - kR - 1e-6 : kR + 1e-6;
      p.add_sphere(Vec3(0, across ? y : -y, 0), kR, 2650, 0);
      p.add_sphere(Vec3(0, across ? -y : y, 0), kR, 2650, 0);
      p.v[0] = Vec3(0, 0.5, 0);
      p.v[1] = Vec3(0, -0.5, 0);
      const double py0 = p.mass[0] * p.v[0].y() + p.mass[1] * p.v[1].y();
      sim.initialize();
      sim.run(6000);  // the contact lasts ~2000 steps
      const double py = p.mass[0] * p.v[0].y() + p.mass[1] * p.v[1].y();
      EXPECT_NEAR(py, py0, 1e-12);
      // Positions stay inside the period.
      for (size_t i = 0; i < 2; ++i) {
        EXPECT_GE(p.x[i].y(), -0.5 * kW);
        EXPECT_LT(p.x[i].y(), 0.5 * kW);
      }
      return (p.v[1].y() - p.v[0].y()) / 1.0;  // separation speed / approach speed
    };
    const double bulk = run(false), across = run(true);
    EXPECT_NEAR(bulk / e, 1.0, 0.02);
    EXPECT_NEAR(across / bulk, 1.0, 1e-5);  // same collision, positions near +-W/2 instead of 0
  }
}

TEST(Periodic, ASphereLeavingOneSideReturnsThroughTheOther) {
  dem::PairParameters pp;
  dem::Simulation sim(one_material(1e7, 0.3, 2650, pp, false), periodic_config(0.5));
  auto& p = sim.particles();
  p.add_sphere(Vec3(0, 0.04, 0), kR, 2650, 0);
  p.add_sphere(Vec3(0.5, 0, 0), kR, 2650, 0);  // far away, keeps the grid non-trivial
  p.v[0] = Vec3(0, 1.0, 0);
  sim.initialize();
  sim.run(10000);  // 0.02 s: 20 mm, crossing y = 0.05
  EXPECT_NEAR(p.x[0].y(), 0.04 + 0.02 - kW, 1e-9);
  EXPECT_NEAR(p.v[0].y(), 1.0, 1e-12);
}

TEST(Periodic, TooNarrowAPeriodIsRefused) {
  dem::PairParameters pp;
  dem::SimulationConfig c = config("hertz_mindlin", "mindlin", 2e-6);
  c.periodic_y = {true, -0.01, 0.02};  // two sphere diameters: fewer than 3 neighbour cells
  dem::Simulation sim(one_material(1e7, 0.3, 2650, pp, false), c);
  sim.particles().add_sphere(Vec3(0, 0, 0), kR, 2650, 0);
  EXPECT_THROW(sim.initialize(), dem::ConfigError);
}

}  // namespace
}  // namespace tillage::test
