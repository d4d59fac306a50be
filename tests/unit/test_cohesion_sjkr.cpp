// LIGGGHTS' simplified JKR cohesion (sjkr) against its printed law, F = k A with
//   A = pi/4 (d-Ri-Rj)(d+Ri-Rj)(d-Ri+Rj)(d+Ri+Rj) / d^2   (LIGGGHTS' doc, gran cohesion sjkr),
// evaluated here by hand (its magnitude: the first factor is minus the overlap), on top of Hertz
// 4/3 E* sqrt(R*) d^1.5; only in contact. A scene selecting it loads, and two touching spheres of
// that scene feel the extra attraction.
#include <gtest/gtest.h>

#include <cmath>

#include "dem/cohesion_sjkr.h"
#include "dem/contact_model_spec.h"
#include "dem/simulation.h"
#include "scene/scenario.h"

namespace tillage::test {
namespace {

using dem::Vec3;
using SjkrModel = dem::ContactModel<dem::HertzNormal, dem::SjkrCohesion, dem::NoDamping, dem::NoTangential, dem::NoRolling>;

constexpr double kG = 1e6, kNu = 0.3, kRho = 2650.0;

double e_star_same_material() {
  const double e = 2.0 * kG * (1.0 + kNu);
  return e / (2.0 * (1.0 - kNu * kNu));
}
double hertz(double r_eff, double overlap) {
  return 4.0 / 3.0 * e_star_same_material() * std::sqrt(r_eff) * std::pow(overlap, 1.5);
}
// LIGGGHTS' printed area, as printed, for centres d apart.
double liggghts_area(double ri, double rj, double d) {
  return std::fabs(dem::kPi / 4.0 * ((d - ri - rj) * (d + ri - rj) * (d - ri + rj) * (d + ri + rj)) / (d * d));
}

double model_force(double k, double ri, double rj, double overlap) {
  dem::MaterialTable t;
  t.add({"soil", kRho, kG, kNu});
  dem::PairParameters pp;
  pp.set("cohesion_energy_density", k);
  t.set_pair(0, 0, pp);
  dem::ContactGeometry g{};
  g.n = Vec3::UnitX();
  g.overlap = overlap;
  g.r_eff = rj > 0.0 ? ri * rj / (ri + rj) : ri;
  g.radius_i = ri;
  g.radius_j = rj;
  g.m_eff = 1.0;
  g.v_rel = g.omega_i = g.omega_j = Vec3::Zero();
  dem::ContactResult r;
  dem::evaluate_contact<SjkrModel>(g, t.coefficients<SjkrModel>(0, 0), 1e-6, nullptr, r);
  return r.normal_force;
}

TEST(Sjkr, ForceIsHertzLessEnergyDensityTimesLiggghtsArea) {
  const double k = 2e5;
  for (const auto& [ri, rj] : {std::pair{0.004, 0.006}, std::pair{0.005, 0.005}}) {
    const double r_eff = ri * rj / (ri + rj);
    for (double overlap : {1e-6, 1e-5, 1e-4, 4e-4}) {
      const double area = liggghts_area(ri, rj, ri + rj - overlap);
      const double expected = hertz(r_eff, overlap) - k * area;
      EXPECT_NEAR(model_force(k, ri, rj, overlap), expected, 1e-9 * std::fabs(expected)) << ri << " " << rj << " " << overlap;
      // For a shallow overlap the circle is sjkr2's 2 pi R* overlap (LIGGGHTS' gran cohesion sjkr2).
      if (overlap <= 1e-5) {
        EXPECT_NEAR(area / (2.0 * dem::kPi * r_eff * overlap), 1.0, 2e-3);
      }
    }
  }
}

TEST(Sjkr, AgainstAWallTheCircleIsTheSphereCapTheLimitOfALargeSphere) {
  const double k = 2e5, ri = 0.005;
  for (double overlap : {1e-6, 1e-4, 4e-4}) {
    const double cap = dem::kPi * overlap * (2.0 * ri - overlap);
    EXPECT_NEAR(liggghts_area(ri, 1e4, ri + 1e4 - overlap) / cap, 1.0, 1e-6);  // a sphere 10 km across
    const double expected = hertz(ri, overlap) - k * cap;
    EXPECT_NEAR(model_force(k, ri, 0.0, overlap), expected, 1e-9 * std::fabs(expected));
  }
}

TEST(Sjkr, NothingBeyondTouchingAndPlainHertzWithoutEnergyDensity) {
  for (double gap : {0.0, -1e-7, -1e-4}) EXPECT_EQ(model_force(2e5, 0.005, 0.005, gap), 0.0) << gap;
  EXPECT_NEAR(model_force(0.0, 0.005, 0.005, 1e-4), hertz(0.0025, 1e-4), 1e-12);
  dem::ContactModelSpec spec;
  spec.cohesion = "sjkr";
  EXPECT_FALSE(spec.reaches_beyond_contact());
  EXPECT_EQ(spec.history_stride(), 3);  // Mindlin's, nothing of its own
}

const char* kScene = R"(
scenario: sjkr
materials:
  - {name: soil, density: 2650, shear_modulus: 1.0e6, poisson: 0.3}
  - {name: steel, density: 7850, shear_modulus: 7.9e10, poisson: 0.3}
interactions:
  - {pair: [soil, soil], restitution: 1.0, friction: 0.6, cohesion_energy_density: ENERGY}
  - {pair: [soil, steel], restitution: 0.3, friction: 0.5}
contact_model: {cohesion: COHESION}
gravity: [0, 0, 0]
bin: {length: 0.1, width: 0.1, depth: 0.1}
particles: {count: 2, radius_mean: 0.005}
)";

scene::Scenario scene_with(const std::string& cohesion, const std::string& energy) {
  std::string y = kScene;
  y.replace(y.find("ENERGY"), 6, energy);
  y.replace(y.find("COHESION"), 8, cohesion);
  return scene::parse_scenario(y, "");
}

// Two 5 mm spheres of the scene pressed 10 um into each other, at rest (restitution 1: no
// dashpot): after one step each moves apart with a speed in proportion to the contact force, so
// the speed with sjkr over the speed without is (F_hertz - k A) / F_hertz.
double speed_after_one_step(const scene::Scenario& s) {
  const double r = 0.005, overlap = 1e-5;
  dem::SimulationConfig cfg = s.sim;
  cfg.dt = 1e-7;
  dem::Simulation sim(scene::build_material_table(s), cfg);
  sim.particles().add_sphere(Vec3(0, 0, 0), r, kRho, 0);
  sim.particles().add_sphere(Vec3(2 * r - overlap, 0, 0), r, kRho, 0);
  sim.initialize();
  sim.step();
  return -sim.particles().v[0].x();
}

TEST(Sjkr, ASceneSelectingItLoadsAndTwoTouchingSpheresFeelTheExtraAttraction) {
  const scene::Scenario s = scene_with("sjkr", "5.0e3");
  EXPECT_EQ(s.sim.model.cohesion, "sjkr");
  EXPECT_DOUBLE_EQ(s.interactions[0].params.get("cohesion_energy_density"), 5e3);
  EXPECT_DOUBLE_EQ(s.interactions[1].params.get("cohesion_energy_density"), 0.0);
  const double r = 0.005, overlap = 1e-5;
  const double f_hertz = hertz(0.5 * r, overlap);
  const double attraction = 5e3 * liggghts_area(r, r, 2 * r - overlap);
  ASSERT_GT(attraction, 0.2 * f_hertz);  // a visible share, so the ratio below tests something
  const double with = speed_after_one_step(s), without = speed_after_one_step(scene_with("none", "5.0e3"));
  ASSERT_GT(without, 0.0);
  EXPECT_NEAR(with / without, (f_hertz - attraction) / f_hertz, 1e-6);
}

TEST(Sjkr, AMisspelledEnergyDensityIsRefusedNamingTheKnownKey) {
  try {
    scene_with("sjkr", "5.0e3, cohesion_energy_densty: 1");
    ADD_FAILURE() << "no ConfigError";
  } catch (const dem::ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("cohesion_energy_densty"), std::string::npos) << m;
    EXPECT_NE(m.find("cohesion_energy_density"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace tillage::test
