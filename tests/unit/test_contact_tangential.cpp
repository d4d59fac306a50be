// Oblique sphere-wall impacts against rigid-body impulse theory (e.g. Brach, Mechanical Impact
// Dynamics, ch. 4) for a solid sphere (I = 2/5 m R^2):
//  - gross sliding throughout the contact: tangential impulse = mu x normal impulse, so
//    dv_t = -mu (1 + e) v_n and the spin gained is w = 5/2 mu (1 + e) v_n / R;
//  - rolling without slip on arrival: the contact point does not move, no tangential force
//    arises, so v_t and w are unchanged.
#include <gtest/gtest.h>

#include "dem_fixtures.h"

namespace tillage::test {
namespace {

// Stiff spheres (G = 1 GPa): the overlap stays below 1 % of R, so the lever arm of the friction
// force is R as rigid-body theory assumes.
constexpr double kG = 1e9, kNu = 0.3, kRho = 2650.0, kR = 0.005;

struct Rebound {
  Vec3 v, w;
  double positive_normal_impulse;  // integral of max(F_n, 0) dt over the contact
};

Rebound impact(const Vec3& v0, const Vec3& w0, double e, double mu) {
  dem::PairParameters pp;
  pp.set("restitution", e);
  pp.set("friction", mu);
  dem::Simulation sim(one_material(kG, kNu, kRho, pp, true), config("hertz_mindlin", "mindlin", 2e-7));
  auto& p = sim.particles();
  p.add_sphere(Vec3(0, 0, kR + 1e-9), kR, kRho, 0);
  p.v[0] = v0;
  p.omega[0] = w0;
  dem::PlaneWall w;
  w.material = 1;
  sim.walls().add(w);
  double jn = 0.0;
  for (long s = 0; s < 1000000; ++s) {
    sim.step();
    jn += std::max(p.force[0].z(), 0.0) * sim.dt();
    if (s > 10 && p.x[0].z() >= kR) break;
  }
  return {p.v[0], p.omega[0], jn};
}

TEST(ObliqueImpact, GrossSlidingFollowsCoulombImpulse) {
  const double mu = 0.3, vn = 1.0, vt = 5.0;  // vt > 3.5 mu (1 + e) vn: slides throughout
  for (double e : {0.5, 0.9}) {
    const Rebound r = impact(Vec3(vt, 0, -vn), Vec3::Zero(), e, mu);
    const double m = kRho * 4.0 / 3.0 * dem::kPi * kR * kR * kR;
    const double dvt = r.v.x() - vt;
    // Coulomb: the tangential impulse is mu times the (compressive) normal impulse.
    EXPECT_NEAR(-dvt * m / (mu * r.positive_normal_impulse), 1.0, 0.01) << "e " << e;
    // Rigid sphere: the friction impulse J spins it up by J R / I = 5/2 |dvt| / R.
    EXPECT_NEAR(r.w.y() / (2.5 * -dvt / kR), 1.0, 0.01) << "e " << e;
    EXPECT_NEAR(r.v.z() / (e * vn), 1.0, 0.02) << "e " << e;
  }
  // Closed form with the normal impulse m (1 + e) vn. The EDEM dashpot pulls slightly just before
  // separation, so the compressive impulse exceeds m (1 + e) vn a little; at e = 0.9 the excess is
  // well inside 2 %.
  const Rebound r = impact(Vec3(vt, 0, -vn), Vec3::Zero(), 0.9, mu);
  EXPECT_NEAR((r.v.x() - vt) / (-mu * 1.9 * vn), 1.0, 0.02);
  EXPECT_NEAR(r.w.y() / (2.5 * mu * 1.9 * vn / kR), 1.0, 0.02);
}

TEST(ObliqueImpact, RollingWithoutSlipKeepsVelocityAndSpin) {
  const double vn = 0.5, vt = 2.0;
  // Contact point velocity v + w x (-R z) = vt - R w_y = 0 for w_y = vt / R.
  const Rebound r = impact(Vec3(vt, 0, -vn), Vec3(0, vt / kR, 0), 0.5, 0.5);
  EXPECT_NEAR(r.v.x() / vt, 1.0, 0.02);
  EXPECT_NEAR(r.w.y() / (vt / kR), 1.0, 0.02);
}

TEST(ObliqueImpact, AngularMomentumAboutTheContactPointIsConserved) {
  // All contact forces act at the contact point, so L = m R v_t + I w_y about it is conserved
  // (here in the sticking, high-friction regime where the Mindlin spring does the work).
  const double vn = 0.5, vt = 0.2;
  const Rebound r = impact(Vec3(vt, 0, -vn), Vec3::Zero(), 0.5, 5.0);
  const double m = 1.0, I = 0.4 * m * kR * kR;
  const double before = m * vt * kR;
  const double after = m * r.v.x() * kR + I * r.w.y();
  EXPECT_NEAR(after / before, 1.0, 0.03);
}

}  // namespace
}  // namespace tillage::test
