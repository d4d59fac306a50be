// Sliding and rolling friction against rigid-body mechanics.
//  - A flat four-sphere clump on a plane tilted by theta stays put for tan(theta) < mu and slides with
//    a = g (sin theta - mu cos theta) for tan(theta) > mu.
//  - A sphere rolling without slip with the constant rolling torque mu_r F_n R decelerates at
//    a = 5/7 mu_r g (I = 2/5 m R^2), so it stops after s = 7 v0^2 / (10 mu_r g).
//  - A sphere on a plane tilted by theta with tan(theta) < mu_r must not roll at all.
//  - EDEM's constant directional torque on unequal spheres: tau_i = -mu_r F_n R_i w_i / |w_i| on
//    each sphere with its own lever R_i (centre to contact point) and its own spin w_i.
//  - The epsd spring, at its cap, gives EDEM's constant-torque magnitude for the same mu_r.
#include <gtest/gtest.h>

#include <memory>

#include "dem/clumps.h"
#include "dem/contact_models.h"
#include "dem_fixtures.h"

namespace tillage::test {
namespace {

constexpr double kG = 1e7, kNu = 0.3, kRho = 2650.0, kR = 0.005, kGrav = 9.81;

// Displacement along the slope after `seconds`, gravity tilted by theta (same as tilting the plane).
double slide(double theta_deg, double mu, double seconds, double* accel) {
  dem::PairParameters pp;
  pp.set("restitution", 0.3);
  pp.set("friction", mu);
  const double th = theta_deg * dem::kPi / 180.0;
  dem::Simulation sim(one_material(kG, kNu, kRho, pp, true),
                      config("hertz_mindlin", "mindlin", 2e-6, Vec3(kGrav * std::sin(th), 0, -kGrav * std::cos(th))));
  // A flat four-sphere clump (a "sledge"): four feet keep it from tipping or rolling.
  const dem::ClumpTemplate sledge = dem::make_clump_template(
      "sledge", {Vec3(-2 * kR, -2 * kR, 0), Vec3(2 * kR, -2 * kR, 0), Vec3(-2 * kR, 2 * kR, 0), Vec3(2 * kR, 2 * kR, 0)},
      {kR, kR, kR, kR});
  dem::add_clump(sim.particles(), sim.clumps(), sledge, Vec3(0, 0, kR - 1e-6), dem::Quat::Identity(), kRho, 0);
  dem::PlaneWall w;
  w.material = 1;
  sim.walls().add(w);
  sim.initialize();
  sim.run(static_cast<long>(0.05 / sim.dt()));  // settle the elastic contacts
  const double x0 = sim.clumps().x[0].x();
  const double v0 = sim.clumps().v[0].x();
  sim.run(static_cast<long>(seconds / sim.dt()));
  const double dx = sim.clumps().x[0].x() - x0;
  *accel = 2.0 * (dx - v0 * seconds) / (seconds * seconds);
  return dx;
}

TEST(Friction, ClumpSlidesExactlyAboveTheFrictionAngle) {
  const double mu = 0.5, phi = std::atan(mu) * 180.0 / dem::kPi;
  double a = 0.0;
  EXPECT_LT(std::fabs(slide(phi - 1.0, mu, 0.1, &a)), 1e-5);  // only elastic creep
  const double th = (phi + 1.0) * dem::kPi / 180.0;
  const double dx = slide(phi + 1.0, mu, 0.1, &a);
  EXPECT_GT(dx, 1e-4);
  EXPECT_NEAR(a / (kGrav * (std::sin(th) - mu * std::cos(th))), 1.0, 0.05);
}

// One sphere of radius kR touching the plane z = 0, with pair parameters pp for sphere and plane.
std::unique_ptr<dem::Simulation> sphere_on_plane(const dem::PairParameters& pp, const dem::SimulationConfig& c) {
  auto sim = std::make_unique<dem::Simulation>(one_material(kG, kNu, kRho, pp, true), c);
  sim->particles().add_sphere(Vec3(0, 0, kR), kR, kRho, 0);
  dem::PlaneWall w;
  w.material = 1;
  sim->walls().add(w);
  return sim;
}

double rolling_stop_distance(const std::string& model, double mu_r, double v0) {
  dem::PairParameters pp;
  pp.set("restitution", 0.3);
  pp.set("friction", 0.8);
  pp.set("rolling_friction", mu_r);
  dem::SimulationConfig c = config("hertz_mindlin", "mindlin", 1e-5, Vec3(0, 0, -kGrav));
  c.model.rolling = model;
  const auto owner = sphere_on_plane(pp, c);
  dem::Simulation& sim = *owner;
  auto& p = sim.particles();
  sim.run(2000);  // rest on the plane
  p.v[0] = Vec3(v0, 0, 0);
  p.omega[0] = Vec3(0, v0 / kR, 0);
  const double x0 = p.x[0].x();
  for (long s = 0; s < 10000000; ++s) {
    sim.step();
    if (p.v[0].x() <= 1e-4 * v0) break;
  }
  return p.x[0].x() - x0;
}

TEST(RollingFriction, ConstantTorqueStopsAtThePredictedDistance) {
  const double mu_r = 0.1, v0 = 0.3;
  EXPECT_NEAR(rolling_stop_distance("constant_torque", mu_r, v0) / (7 * v0 * v0 / (10 * mu_r * kGrav)), 1.0, 0.03);
}

TEST(RollingFriction, EpsdStopsAtThePredictedDistance) {
  const double mu_r = 0.1, v0 = 0.3;
  EXPECT_NEAR(rolling_stop_distance("epsd", mu_r, v0) / (7 * v0 * v0 / (10 * mu_r * kGrav)), 1.0, 0.05);
}

TEST(RollingFriction, NoRollingResistanceKeepsRolling) {
  const double v0 = 0.3;
  dem::PairParameters pp;
  pp.set("restitution", 0.3);
  pp.set("friction", 0.8);
  const auto owner = sphere_on_plane(pp, config("hertz_mindlin", "mindlin", 1e-5, Vec3(0, 0, -kGrav)));
  dem::Simulation& sim = *owner;
  auto& p = sim.particles();
  sim.run(2000);
  p.v[0] = Vec3(v0, 0, 0);
  p.omega[0] = Vec3(0, v0 / kR, 0);
  sim.run(50000);  // 0.5 s
  EXPECT_NEAR(p.v[0].x() / v0, 1.0, 1e-3);
}

// A sphere resting on a plane tilted by theta: the rolling torque about the contact point is
// m g sin(theta) R against at most mu_r m g cos(theta) R, so for tan(theta) < mu_r it must stay.
// Returns how far it moved down the slope in `seconds` after settling.
double slope_creep(const std::string& model, double theta_deg, double mu_r, double dt, double seconds) {
  dem::PairParameters pp;
  pp.set("restitution", 0.6);
  pp.set("friction", 0.6);
  pp.set("rolling_friction", mu_r);
  const double th = theta_deg * dem::kPi / 180.0;
  dem::SimulationConfig c = config("hertz_mindlin", "mindlin", dt, Vec3(kGrav * std::sin(th), 0, -kGrav * std::cos(th)));
  c.model.rolling = model;
  c.time_step.allow_unsafe = true;  // the larger steps are the point of the comparison
  const auto owner = sphere_on_plane(pp, c);
  dem::Simulation& sim = *owner;
  auto& p = sim.particles();
  sim.run(static_cast<long>(0.02 / dt));
  const double x0 = p.x[0].x();
  sim.run(static_cast<long>(seconds / dt));
  return p.x[0].x() - x0;
}

// Seeds 001/002's soil has mu_r = 0.4: a 10 deg slope (tan = 0.18) is well inside what it holds.
TEST(RollingFriction, EpsdHoldsASlopeBelowTheRollingAngleAtAnyStep) {
  const double coarse = slope_creep("epsd", 10.0, 0.4, 4e-5, 0.25), fine = slope_creep("epsd", 10.0, 0.4, 1e-5, 0.25);
  EXPECT_LT(std::fabs(coarse), 1e-3 * kR);  // the elastic give of the rolling spring only (0.6 um)
  EXPECT_LT(std::fabs(fine), 1e-3 * kR);
  EXPECT_NEAR(coarse, fine, 2e-4 * kR);
}

// Why the seeds 001/002 scenes use epsd: the constant torque flips sign every step while the
// sphere should stand still (it only knows the direction of the spin), and each flip lets the
// sphere turn by a step's worth of the gravity torque - it creeps down a slope it should hold, by
// a distance proportional to the time step. In a bed this is a step-dependent softening (see
// docs/accuracy.md, strip tiller).
TEST(RollingFriction, ConstantTorqueCreepsDownAHeldSlopeInProportionToTheStep) {
  const double coarse = slope_creep("constant_torque", 10.0, 0.4, 4e-5, 0.25), fine = slope_creep("constant_torque", 10.0, 0.4, 1e-5, 0.25);
  // Each step's turn is ~ (torque / inertia) dt^2 and there are seconds / dt steps: creep ~ dt.
  EXPECT_GT(coarse, 5e-3 * kR);  // 44 um in 0.25 s, 70 times epsd's elastic give
  EXPECT_NEAR(coarse / fine, 4.0, 0.4);
}

// Two unequal spheres pressed together along x, each spinning about its own axis; after one tiny
// step the torques are read from the particles and compared with EDEM's equation written here.
TEST(RollingFriction, ConstantTorqueIsEdemsPerParticleTorqueOnUnequalSpheres) {
  const double ri = 0.004, rj = 0.010, overlap = 2e-5, mu_r = 0.3;
  dem::PairParameters pp;
  pp.set("restitution", 0.5);
  pp.set("friction", 0.5);
  pp.set("rolling_friction", mu_r);
  dem::SimulationConfig c = config("none", "none", 1e-9);
  c.model.rolling = "constant_torque";
  dem::Simulation sim(one_material(kG, kNu, kRho, pp, false), c);
  auto& p = sim.particles();
  p.add_sphere(Vec3(0, 0, 0), ri, kRho, 0);
  p.add_sphere(Vec3(ri + rj - overlap, 0, 0), rj, kRho, 0);
  const Vec3 wi(0.0, 3.0, 4.0), wj(-2.0, 0.0, 1.0);
  p.omega[0] = wi;
  p.omega[1] = wj;
  sim.initialize();
  sim.step();
  // Hertz load, and each centre's distance to the contact point in the middle of the overlap.
  const double e_star = 2.0 * kG * (1.0 + kNu) / (2.0 * (1.0 - kNu * kNu));
  const double r_eff = ri * rj / (ri + rj);
  const double fn = 4.0 / 3.0 * e_star * std::sqrt(r_eff) * std::pow(overlap, 1.5);
  const Vec3 contact(ri - 0.5 * overlap, 0, 0);
  const double lever_i = contact.norm(), lever_j = (p.x[1] - contact).norm();
  const Vec3 expect_i = -mu_r * fn * lever_i * wi.normalized();
  const Vec3 expect_j = -mu_r * fn * lever_j * wj.normalized();
  EXPECT_LT((p.torque[0] - expect_i).norm(), 1e-4 * expect_i.norm()) << p.torque[0].transpose();
  EXPECT_LT((p.torque[1] - expect_j).norm(), 1e-4 * expect_j.norm()) << p.torque[1].transpose();
}

// Two equal spheres turned against each other until the epsd spring holds at its cap: its torque
// is then EDEM's constant-torque magnitude mu_r F_n R for the same printed mu_r.
TEST(RollingFriction, EpsdCapIsEdemsConstantTorqueForEqualSpheres) {
  const double r = 0.005, overlap = 2e-5, mu_r = 0.4;
  dem::PairParameters pp;
  pp.set("rolling_friction", mu_r);
  const dem::MaterialTable t = one_material(kG, kNu, kRho, pp, false);
  using Model = dem::ContactModel<dem::HertzNormal, dem::NoCohesion, dem::NoDamping, dem::NoTangential, dem::EpsdRolling>;
  const Model::Coefficients pc = t.coefficients<Model>(0, 0);
  dem::ContactGeometry g{};
  g.n = Vec3::UnitX();
  g.overlap = overlap;
  g.r_eff = 0.5 * r;
  g.m_eff = 1.0;
  g.lever_i = g.lever_j = r - 0.5 * overlap;
  g.v_rel = Vec3::Zero();
  g.omega_i = Vec3(0, 5.0, 0);
  g.omega_j = Vec3(0, -5.0, 0);
  double h[3] = {0, 0, 0};
  dem::ContactResult res;
  for (int s = 0; s < 100000; ++s) {
    res = dem::ContactResult{};
    dem::evaluate_contact<Model>(g, pc, 1e-6, h, res);
  }
  EXPECT_NEAR(res.rolling_torque_i.norm() / (mu_r * res.normal_force * g.lever_i), 1.0, 1e-12);
  EXPECT_NEAR(res.rolling_torque_i.y() / res.rolling_torque_i.norm(), -1.0, 1e-12);  // against i's spin
}

}  // namespace
}  // namespace tillage::test
