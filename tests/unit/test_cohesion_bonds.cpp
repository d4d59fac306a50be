// JKR cohesion and parallel bonds against closed-form values.
//  - JKR as EDEM's Hertz-Mindlin with JKR cohesion prints it, gamma = `surface_energy`:
//    F = -4 sqrt(pi gamma E*) a^1.5 + 4 E* a^3 / (3 R*), overlap = a^2 / R* - 2 sqrt(pi gamma a / E*).
//    The test evaluates those two equations itself (parametrised by the contact radius a) and
//    compares the model's force at that overlap; the reach is the least overlap of that curve, and
//    under displacement control the largest tensile force is the pull-off 3 pi gamma R*.
//  - Bond: axial force = kn A dx and shear force = kt A dy for small relative displacements;
//    it breaks when kn dx reaches the critical normal stress or kt dy the critical shear stress.
#include <gtest/gtest.h>

#include "dem/contact_models.h"
#include "dem_fixtures.h"

namespace tillage::test {
namespace {

using JkrModel = dem::ContactModel<dem::HertzNormal, dem::JkrCohesion, dem::NoDamping, dem::NoTangential, dem::NoRolling>;

JkrModel::Coefficients jkr_constants(double gamma) {
  dem::MaterialTable t;
  t.add({"soil", 2650, 1e6, 0.3});
  dem::PairParameters pp;
  pp.set("surface_energy", gamma);
  t.set_pair(0, 0, pp);
  return t.coefficients<JkrModel>(0, 0);
}

double jkr_force(const JkrModel::Coefficients& pc, double overlap, double r_eff) {
  dem::ContactGeometry g{};
  g.n = Vec3::UnitX();
  g.overlap = overlap;
  g.r_eff = r_eff;
  g.m_eff = 1.0;
  g.v_rel = Vec3::Zero();
  g.omega_i = Vec3::Zero();
  g.omega_j = Vec3::Zero();
  dem::ContactResult r;
  dem::evaluate_contact<JkrModel>(g, pc, 1e-6, nullptr, r);
  return r.normal_force;
}

// EDEM's printed JKR equations, as functions of the contact radius a.
struct EdemJkr {
  double gamma, e_star, r_eff;
  double overlap(double a) const { return a * a / r_eff - 2.0 * std::sqrt(dem::kPi * gamma * a / e_star); }
  double force(double a) const {
    return -4.0 * std::sqrt(dem::kPi * gamma * e_star) * std::pow(a, 1.5) + 4.0 * e_star * a * a * a / (3.0 * r_eff);
  }
  // d overlap / da = 2 a / R* - sqrt(pi gamma / (E* a)) = 0: the least overlap the curve reaches.
  double a_at_reach() const { return std::cbrt(r_eff * r_eff * dem::kPi * gamma / (4.0 * e_star)); }
};

TEST(Jkr, ForceIsEdemsPrintedEquationAtEveryOverlap) {
  for (double gamma : {0.25, 4.19, 50.0}) {
    const JkrModel::Coefficients pc = jkr_constants(gamma);
    const EdemJkr edem{gamma, pc.normal.e_star, 0.0025};
    const double pull_off = 3.0 * dem::kPi * gamma * edem.r_eff;
    // From just above the reach (tensile, negative overlap) to 20 times it (compressive).
    for (double f : {1.001, 1.05, 1.3, 1.8, 2.5, 4.0, 7.0, 12.0, 20.0}) {
      const double a = f * edem.a_at_reach();
      const double expected = edem.force(a);
      EXPECT_NEAR(jkr_force(pc, edem.overlap(a), edem.r_eff), expected, 1e-9 * std::max(std::fabs(expected), pull_off))
          << "gamma " << gamma << " a/a_c " << f;
    }
  }
}

// The contact radius is the root of EDEM's overlap equation: walking its curve by a and solving
// back from the overlap gives the same a. At the reach the root is double (d overlap / da = 0), so
// near it an overlap's rounding moves a by more; everywhere else to round-off.
TEST(Jkr, ContactRadiusSolvesEdemsOverlapEquation) {
  for (double gamma : {0.25, 4.19, 50.0}) {
    const JkrModel::Coefficients pc = jkr_constants(gamma);
    for (double r_eff : {0.0005, 0.0025, 0.0055}) {
      const EdemJkr edem{gamma, pc.normal.e_star, r_eff};
      const double k = 2.0 * std::sqrt(dem::kPi * gamma / edem.e_star);  // overlap R* = a^2 - k R* sqrt(a)
      EXPECT_NEAR(pc.cohesion.root_factor / k, 1.0, 1e-15);
      // cbrt(16): zero overlap, the root a = (k R*)^(2/3) between the tensile and compressive halves.
      for (double f : {1.001, 1.01, 1.05, 1.2, 2.0, std::cbrt(16.0), 3.0, 5.0, 10.0, 30.0, 100.0}) {
        const double a = f * edem.a_at_reach();
        const double tolerance = f < 1.05 ? 1e-9 : 1e-13;
        EXPECT_NEAR(dem::JkrCohesion::contact_radius(edem.overlap(a), r_eff, k) / a, 1.0, tolerance)
            << "gamma " << gamma << " R* " << r_eff << " a/a_c " << f;
      }
    }
  }
}

TEST(Jkr, ReachIsTheLeastOverlapOfEdemsCurve) {
  for (double gamma : {0.25, 4.19, 50.0}) {
    const JkrModel::Coefficients pc = jkr_constants(gamma);
    const EdemJkr edem{gamma, pc.normal.e_star, 0.0025};
    const double reach = -edem.overlap(edem.a_at_reach());
    EXPECT_NEAR(dem::JkrCohesion::range(pc.cohesion, edem.r_eff) / reach, 1.0, 1e-9) << "gamma " << gamma;
    // The stationary point is the minimum: a scan of the curve finds nothing lower.
    double lowest = 0.0;
    for (int k = 1; k <= 20000; ++k) lowest = std::min(lowest, edem.overlap(4.0 * edem.a_at_reach() * k / 20000.0));
    EXPECT_NEAR(-lowest / reach, 1.0, 1e-6);
  }
}

TEST(Jkr, QuasiStaticPullOffIs3PiGammaR) {
  for (double gamma : {0.25, 4.19, 50.0}) {
    const JkrModel::Coefficients pc = jkr_constants(gamma);
    const double r_eff = 0.0025;
    const double range = dem::JkrCohesion::range(pc.cohesion, r_eff);
    ASSERT_GT(range, 0.0);
    double most_tensile = 0.0;
    const int n = 200000;
    for (int k = 0; k <= n; ++k) {  // slow separation from 10 % overlap to the cut-off gap
      const double overlap = 0.1 * r_eff - (0.1 * r_eff + range) * k / n;
      most_tensile = std::min(most_tensile, jkr_force(pc, overlap, r_eff));
    }
    EXPECT_NEAR(-most_tensile / (3.0 * dem::kPi * gamma * r_eff), 1.0, 0.02) << "gamma " << gamma;
  }
}

TEST(Jkr, ForceIsZeroBeyondTheSeparationGapAndHertzWithoutEnergy) {
  const JkrModel::Coefficients pc = jkr_constants(4.19);
  const double r_eff = 0.0025, range = dem::JkrCohesion::range(pc.cohesion, r_eff);
  EXPECT_LT(jkr_force(pc, -0.999 * range, r_eff), 0.0);  // still attached just inside the gap
  // At zero surface energy the model is plain Hertz: 4/3 E* sqrt(R*) d^1.5.
  const JkrModel::Coefficients hertz = jkr_constants(0.0);
  const double d = 1e-5;
  EXPECT_NEAR(jkr_force(hertz, d, r_eff), 4.0 / 3.0 * hertz.normal.e_star * std::sqrt(r_eff) * std::pow(d, 1.5), 1e-12);
}

struct BondPair {
  dem::Particles p;
  dem::ForceBuffers buffers;
  std::unique_ptr<dem::BondEngine> engine;
  double dt = 1e-5;
  double t = 0.0;
  long step = 0;
  BondPair(const dem::BondParameters& bp, double r) {
    p.add_sphere(Vec3(0, 0, 0), r, 2650, 0);
    p.add_sphere(Vec3(2 * r, 0, 0), r, 2650, 0);
    engine = std::make_unique<dem::BondEngine>(bp);
    EXPECT_EQ(engine->form(p), 1u);
    buffers.resize(dem::omp_threads(), 2);
  }
  // Moves particle 1 with velocity u for one step, returns the bond force on particle 0.
  Vec3 move(const Vec3& u) {
    p.v[1] = u;
    p.x[1] += u * dt;
    p.force[0].setZero();
    p.force[1].setZero();
    buffers.begin_step(p);
    dem::StepContext ctx{p, buffers, dt, t, step};
    engine->compute(ctx);
    buffers.reduce_into(p);
    t += dt;
    ++step;
    return p.force[0];
  }
};

dem::BondParameters seed001_bond() {
  dem::BondParameters bp;  // seed 001 values
  bp.normal_stiffness = 4000.0;
  bp.shear_stiffness = 5500.0;
  bp.critical_normal_stress = 4000.0;
  bp.critical_shear_stress = 9000.0;
  bp.formation_ratio = 1.01;
  return bp;
}

TEST(Bond, AxialStiffnessAndTensileBreak) {
  const double r = 0.003, u = 0.01;
  BondPair b(seed001_bond(), r);
  const double area = dem::kPi * r * r;
  const Vec3 f = b.move(Vec3(u, 0, 0));
  EXPECT_NEAR(f.x() / (4000.0 * area * u * b.dt), 1.0, 1e-9);  // pulled towards particle 1
  // Break when kn dx = critical normal stress: dx = 4000 / 4000 = 1 m at u = 0.01 m/s -> 100 s.
  // Shorten: scale the stress limit instead of running 1e7 steps.
  dem::BondParameters bp = seed001_bond();
  bp.critical_normal_stress = 4000.0 * 1e-3;  // breaks at dx = 1 mm
  BondPair c(bp, r);
  while (c.engine->bonds().size() == 1 && c.step < 1000000) c.move(Vec3(u, 0, 0));
  ASSERT_EQ(c.engine->breaks().size(), 1u);
  EXPECT_EQ(c.engine->breaks()[0].cause, dem::BreakCause::tension);
  EXPECT_NEAR(c.engine->breaks()[0].time * u / 1e-3, 1.0, 0.02);
}

TEST(Bond, ShearStiffnessAndShearBreak) {
  const double r = 0.003, u = 0.01;
  dem::BondParameters bp = seed001_bond();
  bp.critical_shear_stress = 5500.0 * 5e-4;  // breaks at dy = 0.5 mm
  BondPair b(bp, r);
  const double area = dem::kPi * r * r;
  const Vec3 f = b.move(Vec3(0, u, 0));
  EXPECT_NEAR(f.y() / (5500.0 * area * u * b.dt), 1.0, 1e-6);
  while (b.engine->bonds().size() == 1 && b.step < 1000000) b.move(Vec3(0, u, 0));
  ASSERT_EQ(b.engine->breaks().size(), 1u);
  EXPECT_EQ(b.engine->breaks()[0].cause, dem::BreakCause::shear);
  EXPECT_NEAR(b.engine->breaks()[0].time * u / 5e-4, 1.0, 0.02);
}

TEST(Bond, EndsWithItsContactBeyondTheFormationRange) {
  // Formed at 2r with range 1.01 x 2r = 2.02 r: pulled apart at u, the bond ends once the gap
  // passes 0.02 r (t = 0.02 r / u), long before the stress limit (1 m of stretch) - and without
  // ends_with_contact it holds on.
  const double r = 0.003, u = 0.01;
  dem::BondParameters bp = seed001_bond();
  bp.ends_with_contact = true;
  BondPair b(bp, r);
  while (b.engine->bonds().size() == 1 && b.step < 100000) b.move(Vec3(u, 0, 0));
  ASSERT_EQ(b.engine->breaks().size(), 1u);
  EXPECT_EQ(b.engine->breaks()[0].cause, dem::BreakCause::separation);
  EXPECT_NEAR(b.engine->breaks()[0].time, 0.02 * r / u, 2 * b.dt);
  BondPair held(seed001_bond(), r);
  for (int k = 0; k < 2000; ++k) held.move(Vec3(u, 0, 0));  // 0.2 mm: 3x the range
  EXPECT_EQ(held.engine->bonds().size(), 1u);
}

TEST(Bond, BondsWorkedInBlocksEachTakeTheirOwnLoadAndThoseBeyondTheRangeEnd) {
  // 100 separate bonded pairs (the bond loop works blocks of 32), each pulled apart in one step by
  // its own stretch: every ninth far beyond the 0.02 r range, which ends it; every other one
  // carries kn A stretch on both of its particles, and nothing else.
  const double r = 0.003, dt = 1e-5;
  const int pairs = 100;
  dem::BondParameters bp = seed001_bond();
  bp.ends_with_contact = true;
  dem::Particles p;
  for (int k = 0; k < pairs; ++k) {
    p.add_sphere(Vec3(0, 0.05 * k, 0), r, 2650, 0);
    p.add_sphere(Vec3(2 * r, 0.05 * k, 0), r, 2650, 0);
  }
  dem::BondEngine engine(bp);
  ASSERT_EQ(engine.form(p), static_cast<size_t>(pairs));
  const auto stretch = [&](int k) { return k % 9 == 4 ? 0.1 * r : 1e-9 * (k + 1); };
  for (int k = 0; k < pairs; ++k) {
    p.v[2 * k + 1] = Vec3(stretch(k) / dt, 0, 0);
    p.x[2 * k + 1].x() += stretch(k);
  }
  dem::ForceBuffers buffers;
  buffers.resize(dem::omp_threads(), p.size());
  buffers.begin_step(p);
  dem::StepContext ctx{p, buffers, dt, 0.0, 0};
  engine.compute(ctx);
  buffers.reduce_into(p);
  const double area = dem::kPi * r * r;
  std::vector<uint32_t> ended;
  for (const dem::BondBreak& b : engine.breaks()) {
    EXPECT_EQ(b.cause, dem::BreakCause::separation);
    ended.push_back(b.id_i / 2);
  }
  std::vector<uint32_t> expected;
  for (int k = 0; k < pairs; ++k)
    if (k % 9 == 4) expected.push_back(k);
  EXPECT_EQ(ended, expected);  // in bond order
  EXPECT_EQ(engine.bonds().size(), pairs - expected.size());
  for (int k = 0; k < pairs; ++k) {
    const double load = k % 9 == 4 ? 0.0 : 4000.0 * area * stretch(k);
    EXPECT_NEAR(p.force[2 * k].x(), load, 1e-9 * load + 1e-30) << "pair " << k;
    EXPECT_NEAR(p.force[2 * k + 1].x(), -load, 1e-9 * load + 1e-30) << "pair " << k;
    EXPECT_EQ(p.force[2 * k].y(), 0.0);
    EXPECT_EQ(p.torque[2 * k].norm(), 0.0);
  }
}

TEST(Bond, FormsOnlyWithinTheFormationDistance) {
  dem::Particles p;
  p.add_sphere(Vec3(0, 0, 0), 0.003, 2650, 0);
  p.add_sphere(Vec3(0.00605, 0, 0), 0.003, 2650, 0);   // gap 0.05 mm: inside 1.01 x (ri + rj)
  p.add_sphere(Vec3(0.02, 0, 0), 0.003, 2650, 0);      // far
  p.add_sphere(Vec3(0.02 + 0.0061, 0, 0), 0.003, 2650, 0);  // gap 0.1 mm: outside (0.06 mm limit)
  dem::BondEngine e(seed001_bond());
  EXPECT_EQ(e.form(p), 1u);
}

}  // namespace
}  // namespace tillage::test
