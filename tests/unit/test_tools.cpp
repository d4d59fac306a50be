// Tools in the soil: particle-mesh contacts against the analytic wall, continuity across shared
// edges, torque bookkeeping, and passive rotation by soil contact.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "dem/mesh.h"
#include "dem/tool_contact.h"
#include "dem_fixtures.h"
#include "metrics/bed_metrics.h"
#include "scene/repose_rig.h"
#include "scene/scene_builder.h"

namespace tillage::test {
namespace {

constexpr double kG = 1e7, kNu = 0.3, kRho = 2650.0, kR = 0.005;

std::shared_ptr<dem::Trajectory> moving(const Vec3& start, const Vec3& v) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = start;
  return std::make_shared<dem::LinearTrajectory>(t, v, 0.0);
}

// Normal rebound ratio of a sphere dropped at 1 m/s on a plane: analytic wall or a mesh tool
// (translating with v_tool, or spinning about the vertical at w_tool).
double rebound(bool mesh, const Vec3& v_tool, double w_tool, double e) {
  dem::PairParameters pp;
  pp.set("restitution", e);
  pp.set("friction", 0.3);
  dem::Simulation sim(one_material(kG, kNu, kRho, pp, true), config("hertz_mindlin", "mindlin", 2e-6));
  auto& p = sim.particles();
  p.add_sphere(Vec3(0.02, 0.01, kR + 1e-6), kR, kRho, 0);
  p.v[0] = Vec3(0, 0, -1.0);
  if (mesh) {
    dem::ToolSet& tools = sim.enable_tools();
    dem::ToolLinkSpec s;
    s.name = "plate";
    s.mesh = dem::make_rectangle(0.4, 0.4, 3, 3);
    s.material = 1;
    if (w_tool != 0.0) {
      s.joint = dem::JointKind::driven;
      s.axis = Vec3::UnitZ();
      s.speed = w_tool;
    }
    tools.add(s, moving(Vec3::Zero(), v_tool));
  } else {
    dem::PlaneWall w;
    w.material = 1;
    sim.walls().add(w);
  }
  for (long s = 0; s < 100000; ++s) {
    sim.step();
    if (s > 10 && p.x[0].z() > kR + 1e-6) break;
  }
  return p.v[0].z() / 1.0;
}

TEST(ToolContact, MeshPlaneReboundsLikeTheAnalyticPlane) {
  for (double e : {0.3, 0.7}) {
    const double wall = rebound(false, Vec3::Zero(), 0.0, e);
    EXPECT_NEAR(wall / e, 1.0, 0.02);
    EXPECT_NEAR(rebound(true, Vec3::Zero(), 0.0, e) / wall, 1.0, 0.02) << "static mesh, e " << e;
    EXPECT_NEAR(rebound(true, Vec3(1.0, 0, 0), 0.0, e) / wall, 1.0, 0.02) << "moving mesh, e " << e;
    EXPECT_NEAR(rebound(true, Vec3::Zero(), 5.0, e) / wall, 1.0, 0.02) << "rotating mesh, e " << e;
  }
}

TEST(ToolContact, SlidingAcrossASharedEdgeIsOneContinuousContact) {
  // A sphere resting on a frictionless plate of two triangles while the plate slides beneath it:
  // the contact crosses the diagonal edge. One contact at every step, normal force m g to 1 %.
  dem::PairParameters pp;
  pp.set("restitution", 0.3);
  pp.set("friction", 0.0);
  dem::Simulation sim(one_material(kG, kNu, kRho, pp, true), config("hertz_mindlin", "mindlin", 1e-5, Vec3(0, 0, -9.81)));
  auto& p = sim.particles();
  p.add_sphere(Vec3(0, 0, kR), kR, kRho, 0);
  dem::ToolSet& tools = sim.enable_tools();
  dem::ToolLinkSpec s;
  s.name = "plate";
  s.mesh = dem::make_rectangle(0.1, 0.1, 1, 1);  // the diagonal runs through the origin
  s.material = 1;
  // Plate centre (0.01, 0.005) - t (0.1, 0.05): the sphere, at the origin, is over the diagonal
  // (x = y in the plate frame) at t = 0.1 s, in the middle of the measured 0.05-0.15 s.
  tools.add(s, moving(Vec3(0.01, 0.005, 0), Vec3(-0.1, -0.05, 0)));
  tools.record_contacts = true;
  sim.initialize();
  sim.run(5000);  // settle on the plate (0.05 s)
  const double mg = p.mass[0] * 9.81;
  double worst = 0.0;
  int crossings = 0;
  bool side = false;
  for (int k = 0; k < 10000; ++k) {
    sim.step();
    ASSERT_EQ(tools.last_contacts.size(), 1u) << "step " << k;
    worst = std::max(worst, std::fabs(tools.last_contacts[0].force.z() / -mg - 1.0));
    const Vec3 rel = p.x[0] - tools.link(0).pose(sim.time()).transform.translation();
    const bool now = rel.x() > rel.y();
    if (k > 0 && now != side) ++crossings;
    side = now;
  }
  EXPECT_GE(crossings, 1);
  EXPECT_LT(worst, 0.01);
}

TEST(ToolContact, ReportedTorqueIsTheSumOfMomentsOfTheContactForces) {
  dem::PairParameters pp;
  pp.set("restitution", 0.3);
  pp.set("friction", 0.5);
  dem::Simulation sim(one_material(kG, kNu, kRho, pp, true), config("hertz_mindlin", "mindlin", 5e-5, Vec3(0, 0, -9.81)));
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) sim.particles().add_sphere(Vec3(-0.03 + 0.011 * i, -0.03 + 0.011 * j, 0.02), kR, kRho, 0);
  dem::PlaneWall floor;
  floor.material = 1;
  sim.walls().add(floor);
  dem::ToolSet& tools = sim.enable_tools();
  dem::ToolLinkSpec blade;
  blade.name = "blade";
  blade.mesh = dem::make_box(Vec3(0.09, 0.01, 0.004));  // tip 5 mm above the floor, into the layer
  blade.material = 1;
  blade.joint = dem::JointKind::driven;
  blade.axis = Vec3::UnitY();
  blade.speed = 6.0;
  tools.add(blade, moving(Vec3(0, 0, 0.05), Vec3::Zero()));
  tools.record_contacts = true;
  sim.initialize();
  int checked = 0;
  for (int k = 0; k < 4000; ++k) {
    sim.step();
    if (tools.last_contacts.empty()) continue;
    const dem::Pose pose = tools.link(0).pose(sim.time());
    Vec3 sum = Vec3::Zero();
    for (const auto& c : tools.last_contacts) sum += (c.point - pose.transform.translation()).cross(c.force);
    const dem::LinkLoads& l = tools.link(0).loads();
    EXPECT_LT((sum - l.torque).norm(), 1e-9 * std::max(1.0, l.torque.norm()));
    EXPECT_NEAR(l.shaft_power, -l.shaft_torque * 6.0, 1e-12);
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

// A thin wheel on a passive axle pulled over a settled bed turns by soil contact.
double disc_spin(double bearing_friction, double* v_over_wr) {
  scene::Scenario s;
  s.name = "disc";
  s.materials = {{{"soil", 2650, 1e7, 0.3}}, {{"steel", 7850, 7.9e10, 0.3}}};
  dem::PairParameters pp;
  pp.set("restitution", 0.3);
  pp.set("friction", 0.6);
  pp.set("rolling_friction", 0.4);  // seed 001's soil: a bed that carries the disc instead of flowing away
  dem::PairParameters ps = pp;
  ps.set("friction", 0.8);
  s.interactions = {{"soil", "soil", pp}, {"soil", "steel", ps}};
  s.sim.dt = 4e-5;
  // As in the seed 001 and 002 scenes: EDEM's constant torque on each grain's own spin at this mu_r
  // let the settling bed blow up (docs/contact_models.md).
  s.sim.model.rolling = "epsd";
  s.sim.guard.max_overlap_fraction = 0.3;  // the poured grains land on each other at up to 23 %
  s.sim.time_step.max_impact_speed = 2.0;
  s.bin = {0.6, 0.1, 0.2, "steel", true};
  s.particles.count = 5000;  // a bed about 4 cm deep
  s.particles.radius_mean = 0.004;
  s.particles.radius_std = 0.0004;
  s.particles.seed = 5;
  s.run.settle_time = 1.0;
  s.run.rest_kinetic_energy = 1e-7;
  auto sim = scene::build_simulation(s);
  sim->initialize();
  scene::settle(*sim, s);
  // Bed surface: median over 1 cm columns of the highest sphere top.
  const double top = metrics::surface_height(sim->particles(), {Vec3(0.05, -0.04, 0), Vec3(0.55, 0.04, 0)}, 0.01);
  const double R = 0.06, v = 1.0;
  dem::ToolSet& tools = sim->enable_tools();
  dem::ToolLinkSpec d;
  d.name = "disc";
  d.mesh = dem::make_cylinder(R, 0.03, 48);
  d.material = 1;
  d.joint = dem::JointKind::passive;
  d.axis = Vec3::UnitY();
  d.inertia = 1e-4;  // spins up within ~0.1 s under the ~0.02 N m soil torque
  d.bearing_friction = bearing_friction;
  // Axle R above the surface minus 3 mm of sinkage; the disc rolls forward (+x): spin about +y.
  // It enters from above: 8 mm down over the first 0.08 m, then level.
  auto path = std::make_shared<dem::SampledTrajectory>();
  const double t0 = sim->time();
  auto at = [](double x, double z) {
    Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
    p.translation() = Vec3(x, 0, z);
    return p;
  };
  path->add(t0, at(0.08, top + R + 0.005));
  const double sink = 0.003;
  path->add(t0 + 0.08, at(0.16, top + R - sink));
  path->add(t0 + 0.45, at(0.53, top + R - sink));
  tools.add(d, path);
  sim->initialize();
  // Mean spin over the last 0.25 s of level travel (individual particle hits make it flicker),
  // and the contact radius measured from the contacts: force-weighted distance from the axle.
  tools.record_contacts = true;
  double w_sum = 0.0, fr = 0.0, f = 0.0;
  long samples = 0;
  while (sim->time() < t0 + 0.45) {
    sim->step();
    if (sim->time() <= t0 + 0.2) continue;
    w_sum += tools.link(0).angular_speed();
    ++samples;
    const dem::Pose pose = tools.link(0).pose(sim->time());
    for (const auto& c : tools.last_contacts) {
      Vec3 rel = c.point - pose.transform.translation();
      rel.y() = 0.0;  // distance from the axle (y axis)
      fr += c.force.norm() * rel.norm();
      f += c.force.norm();
    }
  }
  const double w = w_sum / static_cast<double>(samples);
  const double r_contact = fr / f;
  EXPECT_GT(r_contact, R * std::cos(dem::kPi / 48) - 1e-9);  // on the rim of the 48-gon
  EXPECT_LT(r_contact, R + 1e-9);
  // Rolling without slip at the contact would give w = v / r_contact.
  *v_over_wr = v / (w * r_contact);
  return w;
}

TEST(ToolContact, FreeDiscRollsAtVOverRContactAndAStuckBearingHolds) {
  double ratio = 0.0;
  const double w = disc_spin(1e-5, &ratio);
  EXPECT_GT(w, 0.0);
  // A free disc towed over loose grains rolls with some skid (v > w r). Beds alike give 1.12 and
  // 1.20 (particle seeds 5 and 6), and 1.20-1.21 with the roundings of another build of the same
  // physics: the disc turns at its rolling speed less a fifth, never faster than it.
  EXPECT_GT(ratio, 0.95);
  EXPECT_LT(ratio, 1.3);
  EXPECT_EQ(disc_spin(1e6, &ratio), 0.0);
}

TEST(Mesh, StlRoundTripsAndWeldsSharedFeatures) {
  const dem::TriangleMesh rect = dem::make_rectangle(1.0, 0.5, 1, 1);
  EXPECT_EQ(rect.vertices.size(), 4u);
  EXPECT_EQ(rect.edges.size(), 5u);  // 4 sides + the shared diagonal
  const auto dir = std::filesystem::temp_directory_path();
  const dem::TriangleMesh cyl = dem::make_cylinder(0.25, 0.1, 64);
  dem::save_stl_binary(cyl, (dir / "cyl.stl").string());
  dem::save_stl_ascii(cyl, (dir / "cyl_ascii.stl").string());
  for (const char* f : {"cyl.stl", "cyl_ascii.stl"}) {
    const dem::TriangleMesh back = dem::load_stl((dir / f).string());
    EXPECT_EQ(back.triangles.size(), cyl.triangles.size()) << f;
    EXPECT_EQ(back.vertices.size(), cyl.vertices.size()) << f;  // STL repeats vertices; welding undoes it
    EXPECT_NEAR(back.area(), cyl.area(), 1e-6 * cyl.area()) << f;
  }
  // A truncated file is refused.
  std::filesystem::resize_file(dir / "cyl.stl", 500);
  EXPECT_THROW(dem::load_stl((dir / "cyl.stl").string()), dem::ConfigError);
}

TEST(Mesh, VerticesThatTheWeldingGridCannotHoldAreRefused) {
  // A float STL can hold 3e38 or NaN; welding keys them as integers, which must not overflow.
  for (double bad : {1e19, -3e38, std::nan("")}) {
    dem::TriangleMesh m = dem::make_rectangle(1.0, 0.5, 1, 1);
    m.vertices[2].y() = bad;
    try {
      m.finalize();
      ADD_FAILURE() << bad << " was accepted";
    } catch (const dem::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("mesh vertex 2"), std::string::npos) << e.what();
    }
  }
  dem::TriangleMesh edge = dem::make_rectangle(1.0, 0.5, 1, 1);
  edge.vertices[2].y() = dem::TriangleMesh::kMaxCoordinate;  // the limit itself is kept
  EXPECT_NO_THROW(edge.finalize());
}

TEST(Mesh, MassPropertiesOfClosedMeshesMatchClosedForms) {
  double v;
  Vec3 c;
  dem::Mat3 inertia;
  dem::make_box(Vec3(0.2, 0.1, 0.05)).mass_properties(v, c, inertia);
  EXPECT_NEAR(v, 0.2 * 0.1 * 0.05, 1e-15);
  EXPECT_NEAR(inertia(0, 0), v * (0.1 * 0.1 + 0.05 * 0.05) / 12.0, 1e-15);
  // 256-gon cylinder: volume and axial inertia of the polygon prism, within 0.02 % of the circle.
  dem::make_cylinder(0.25, 0.1, 256).mass_properties(v, c, inertia);
  EXPECT_NEAR(v / (dem::kPi * 0.25 * 0.25 * 0.1), 1.0, 2e-4);
  EXPECT_NEAR(inertia(1, 1) / (0.5 * v * 0.25 * 0.25), 1.0, 2e-4);
  EXPECT_LT(c.norm(), 1e-12);
}

TEST(Mesh, SphericalCapDiscHasTheRequestedDiameterAndConcavity) {
  const dem::TriangleMesh d = dem::make_spherical_cap_disc(0.46, 0.04, 0.004, 64, 16);
  const Vec3 lo = d.lower(), hi = d.upper();
  EXPECT_NEAR(hi.x() - lo.x(), 0.46, 1e-9);
  EXPECT_NEAR(-lo.y(), 0.04, 1e-9);                // apex of the convex face
  EXPECT_NEAR(hi.y(), 0.004, 1e-9);                // rim of the back face
}

// Seed 000's funnel (outlet 9 mm, top 60 mm, 133 mm high, 96 facets). Cutting it into bands must
// leave every facet where it was: from a point on the axis at height z the wall lies at the
// facet plane's distance r(z) cos(pi/n) cos(beta), beta the facet's slope from the vertical,
// tan(beta) = (r1 - r0) cos(pi/n) / h; and no band's triangle may reach across the funnel.
TEST(Mesh, FunnelBandsKeepTheFacetsAndShrinkTheTriangles) {
  const double r0 = 0.009, r1 = 0.060, h = 0.133;
  const int n = 96, rings = scene::funnel_rings(r1, h, n);
  EXPECT_EQ(rings, static_cast<int>(std::ceil(h / (2 * dem::kPi * r1 / n))));
  const double c = std::cos(dem::kPi / n), cos_beta = std::cos(std::atan((r1 - r0) * c / h));
  for (int bands : {1, rings}) {
    const dem::TriangleMesh m = scene::make_funnel(r0, r1, h, n, bands);
    ASSERT_EQ(m.size(), static_cast<size_t>(2 * n * bands));
    double tallest = 0.0;
    for (size_t t = 0; t < m.size(); ++t) {
      double lo = 1.0, hi = -1.0;
      for (uint32_t v : m.triangles[t]) {
        lo = std::min(lo, m.vertices[v].z());
        hi = std::max(hi, m.vertices[v].z());
      }
      tallest = std::max(tallest, hi - lo);
    }
    EXPECT_NEAR(tallest, h / bands, 1e-12) << bands;
    for (double z : {0.02, 0.0665, 0.11}) {
      const Vec3 axis(0, 0, z);
      double nearest = 1.0;
      for (uint32_t t = 0; t < m.size(); ++t) nearest = std::min(nearest, (dem::closest_point_on_triangle(m, t, axis).point - axis).norm());
      EXPECT_NEAR(nearest, (r0 + (r1 - r0) * z / h) * c * cos_beta, 1e-12) << bands << " bands, z " << z;
    }
  }
  EXPECT_THROW(scene::make_funnel(r0, r1, h, n, 0), dem::ConfigError);
}

// Grains falling through seed 000's funnel, once with each sphere's triangle look-up kept from
// step to step (while the sphere stays within its slack) and once walking the tree every step:
// the look-ups only save work, so every position, velocity and spin must come out bit for bit the
// same, and the kept run must have reused most of its look-ups.
dem::ToolSet* funnel_pour(dem::Simulation& sim, bool reuse) {
  auto& p = sim.particles();
  const double r = 0.0025, r0 = 0.009, r1 = 0.060, h = 0.133;
  for (double z = 0.03; z < 0.07; z += 2.2 * r)
    for (double x = -0.05; x < 0.05; x += 2.2 * r)
      for (double y = -0.05; y < 0.05; y += 2.2 * r)
        if (std::hypot(x, y) < r0 + (r1 - r0) * z / h - 1.6 * r) p.add_sphere(Vec3(x, y, z), r, kRho, 0);
  dem::ToolSet& tools = sim.enable_tools();
  dem::ToolLinkSpec s;
  s.name = "funnel";
  s.mesh = scene::make_funnel(r0, r1, h, 24, scene::funnel_rings(r1, h, 24));
  s.material = 1;
  tools.add(s, moving(Vec3::Zero(), Vec3::Zero()));
  tools.reuse_lookups = reuse;
  sim.initialize();
  return &tools;
}

TEST(ToolContact, KeptTriangleLookupsGiveTheSameRunAsFreshOnes) {
  dem::PairParameters pp;
  pp.set("restitution", 0.3);
  pp.set("friction", 0.5);
  const auto materials = one_material(kG, kNu, kRho, pp, true);
  const auto cfg = config("hertz_mindlin", "mindlin", 1e-5, Vec3(0, 0, -9.81));
  dem::Simulation kept(materials, cfg), fresh(materials, cfg);
  dem::ToolSet* kept_tools = funnel_pour(kept, true);
  dem::ToolSet* fresh_tools = funnel_pour(fresh, false);
  ASSERT_GT(kept.particles().size(), 200u);
  int most_contacts = 0;
  for (int k = 0; k < 4000; ++k) {
    kept.step();
    fresh.step();
    most_contacts = std::max(most_contacts, kept_tools->link(0).loads().contacts);
  }
  EXPECT_GT(most_contacts, 20);  // the grains lean on the funnel wall
  const auto& a = kept.particles();
  const auto& b = fresh.particles();
  for (size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.x[i], b.x[i]) << "sphere " << i;
    ASSERT_EQ(a.v[i], b.v[i]) << "sphere " << i;
    ASSERT_EQ(a.omega[i], b.omega[i]) << "sphere " << i;
  }
  EXPECT_EQ(fresh_tools->lookups_reused, 0);
  EXPECT_GT(kept_tools->lookups_reused, 10 * kept_tools->lookups_made);
}

}  // namespace
}  // namespace tillage::test

namespace tillage {
namespace {

// Between samples the pose is interpolated; past the newest one it moves on at the last twist
// (a DEM step may end just after it), never stops.
TEST(SampledTrajectory, InterpolatesAndContinuesAtTheEndTwist) {
  dem::SampledTrajectory t;
  Eigen::Isometry3d a = Eigen::Isometry3d::Identity(), b = a;
  b.translation() = dem::Vec3(1.0, 0.0, 0.0);
  b.linear() = Eigen::AngleAxisd(0.2, dem::Vec3::UnitY()).toRotationMatrix();
  t.add(0.0, a);
  t.add(1.0, b);
  EXPECT_NEAR(t.at(0.25).transform.translation().x(), 0.25, 1e-15);
  EXPECT_NEAR(t.at(1.5).transform.translation().x(), 1.5, 1e-15);
  EXPECT_NEAR(t.at(1.5).linear_velocity.x(), 1.0, 1e-15);
  EXPECT_NEAR(Eigen::AngleAxisd(t.at(1.5).transform.linear()).angle(), 0.3, 1e-12);
  EXPECT_NEAR(t.at(-0.5).transform.translation().x(), -0.5, 1e-15);
  EXPECT_NEAR(t.at(1.5).angular_velocity.y(), 0.2, 1e-12);
}

}  // namespace
}  // namespace tillage
