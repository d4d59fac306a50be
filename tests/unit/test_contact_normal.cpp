// Head-on Hertz impacts against the analytic solution.
//  - Undamped: contact time 2.87 (m*^2 / (R* E*^2 v))^(1/5) (Hertz, e.g. Johnson, Contact
//    Mechanics, sec. 11.4) within 2 %, kinetic energy conserved within 0.1 %.
//  - Damped: the rebound/impact speed ratio equals the input restitution within 2 %.
#include <gtest/gtest.h>

#include "dem_fixtures.h"

namespace tillage::test {
namespace {

constexpr double kG = 1e7, kNu = 0.3, kRho = 2650.0, kR = 0.005;

double e_star_pair() {
  const double E = 2 * kG * (1 + kNu);
  return 1.0 / (2 * (1 - kNu * kNu) / E);
}

struct ImpactResult {
  double contact_time, energy_ratio, speed_ratio;
};

ImpactResult sphere_sphere(double v, double restitution, const std::string& damping) {
  dem::PairParameters pp;
  pp.set("restitution", restitution);
  pp.set("friction", 0.5);
  const double m = kRho * 4.0 / 3.0 * dem::kPi * kR * kR * kR;
  // dt small enough for the 2 % timing accuracy: 1/400 of the contact time.
  const double tc = dem::hertz_contact_time(0.5 * m, 0.5 * kR, e_star_pair(), v);
  dem::Simulation sim(one_material(kG, kNu, kRho, pp, false), config(damping, "mindlin", tc / 400));
  auto& q = sim.particles();
  q.add_sphere(Vec3(0, 0, 0), kR, kRho, 0);
  q.add_sphere(Vec3(2 * kR + 1e-9, 0, 0), kR, kRho, 0);
  q.v[0] = Vec3(0.5 * v, 0, 0);
  q.v[1] = Vec3(-0.5 * v, 0, 0);
  const double ke0 = sim.kinetic_energy();
  const double tcont = run_through_contact(
      sim, [&] { return (q.x[1] - q.x[0]).norm() < 2 * kR; }, 100000);
  const double vrel = (q.v[0] - q.v[1]).x();
  return {tcont / tc, sim.kinetic_energy() / ke0, -vrel / v};
}

ImpactResult sphere_wall(double v, double restitution, const std::string& damping) {
  dem::PairParameters pp;
  pp.set("restitution", restitution);
  pp.set("friction", 0.5);
  const double m = kRho * 4.0 / 3.0 * dem::kPi * kR * kR * kR;
  // Wall of the same material: E* = E / (2 (1 - nu^2)), R* = R, m* = m.
  const double tc = dem::hertz_contact_time(m, kR, e_star_pair(), v);
  dem::Simulation sim(one_material(kG, kNu, kRho, pp, true), config(damping, "mindlin", tc / 400));
  auto& p = sim.particles();
  p.add_sphere(Vec3(0, 0, kR + 1e-9), kR, kRho, 0);
  p.v[0] = Vec3(0, 0, -v);
  dem::PlaneWall w;
  w.name = "floor";
  w.material = 1;
  sim.walls().add(w);
  const double ke0 = sim.kinetic_energy();
  const double tcont = run_through_contact(sim, [&] { return p.x[0].z() < kR; }, 100000);
  return {tcont / tc, sim.kinetic_energy() / ke0, p.v[0].z() / v};
}

TEST(HertzImpact, UndampedSphereSphereContactTimeAndEnergy) {
  for (double v : {0.1, 1.0, 5.0}) {
    const ImpactResult r = sphere_sphere(v, 1.0, "none");
    EXPECT_NEAR(r.contact_time, 1.0, 0.02) << "v = " << v;
    EXPECT_NEAR(r.energy_ratio, 1.0, 1e-3) << "v = " << v;
  }
}

TEST(HertzImpact, UndampedSphereWallContactTimeAndEnergy) {
  for (double v : {0.1, 1.0, 5.0}) {
    const ImpactResult r = sphere_wall(v, 1.0, "none");
    EXPECT_NEAR(r.contact_time, 1.0, 0.02) << "v = " << v;
    EXPECT_NEAR(r.energy_ratio, 1.0, 1e-3) << "v = " << v;
  }
}

class DampedImpact : public ::testing::TestWithParam<std::tuple<double, double>> {};

TEST_P(DampedImpact, SphereSphereRestitution) {
  const auto [e, v] = GetParam();
  EXPECT_NEAR(sphere_sphere(v, e, "hertz_mindlin").speed_ratio / e, 1.0, 0.02);
}

TEST_P(DampedImpact, SphereWallRestitution) {
  const auto [e, v] = GetParam();
  EXPECT_NEAR(sphere_wall(v, e, "hertz_mindlin").speed_ratio / e, 1.0, 0.02);
}

INSTANTIATE_TEST_SUITE_P(RestitutionAndSpeed, DampedImpact,
                         ::testing::Combine(::testing::Values(0.1, 0.3, 0.5, 0.7, 0.9), ::testing::Values(0.1, 5.0)));

}  // namespace
}  // namespace tillage::test
