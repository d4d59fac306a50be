// Lateral periodicity: a strip of a wide machine without side walls. Spheres leave through one
// side and come back through the other, and collide with their neighbours across the boundary
// exactly as in the bulk.
#include <gtest/gtest.h>

#include "dem/mesh.h"
#include "dem/tool_contact.h"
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
    pp.set("restitution", e);
    pp.set("friction", 0.5);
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

// A standing tool link of one mesh, in the wall material, at `pose` in the world.
dem::ToolSet& still_tool(dem::Simulation& sim, const std::string& name, dem::TriangleMesh mesh,
                         const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity()) {
  dem::ToolSet& tools = sim.enable_tools();
  dem::ToolLinkSpec s;
  s.name = name;
  s.mesh = std::move(mesh);
  s.material = 1;
  tools.add(s, std::make_shared<dem::LinearTrajectory>(pose, Vec3::Zero(), 0.0));
  return tools;
}

// Hertz, sphere of radius kR on a plane of the same elastic constants (G 1e7 Pa, nu 0.3):
// E* = E / (2 (1 - nu^2)), E = 2 G (1 + nu).
double hertz_on_plane(double overlap) {
  const double e_star = 2 * 1e7 * 1.3 / (2 * (1 - 0.09));
  return 4.0 / 3.0 * e_star * std::sqrt(kR * overlap) * overlap;
}

// A tool wider than the section: a plate under all of it and beyond, a block A inside the section
// whose +y face (y = 0.0461) lies 3.9 mm from the seam at +W/2, and a block B outside it (its +y
// face at y = -0.0539, beyond the seam at -W/2). The section sees the tool's part inside it through
// whichever image of a sphere touches it, once.
dem::ToolSet& wide_tool(dem::Simulation& sim) {
  dem::TriangleMesh mesh = dem::make_rectangle(0.4, 1.0);  // z = 0, y from -0.5 to 0.5 m: ten periods
  for (const Vec3& centre : {Vec3(0.1, 0.0361, 0.05), Vec3(-0.1, -0.0639, 0.05)}) {
    dem::TriangleMesh block = dem::make_box(Vec3(0.02, 0.02, 0.02));
    Eigen::Isometry3d at = Eigen::Isometry3d::Identity();
    at.translation() = centre;
    block.transform(at);
    mesh.append(block);
  }
  mesh.finalize();
  return still_tool(sim, "wide_tool", std::move(mesh));
}

TEST(Periodic, AToolActsOnTheSectionThroughItsPartInsideIt) {
  dem::PairParameters pp;
  pp.set("restitution", 0.5);
  pp.set("friction", 0.5);
  dem::Simulation sim(one_material(1e7, 0.3, 2650, pp, true), periodic_config(0.5));
  auto& p = sim.particles();
  const double overlap = 1e-4;
  p.add_sphere(Vec3(0.1, -0.049, 0.05), kR, 2650, 0);            // 0: its image at y = 0.051 touches A
  p.add_sphere(Vec3(-0.1, -0.049, 0.05), kR, 2650, 0);           // 1: touches B, outside the section
  p.add_sphere(Vec3(0.0, 0.0495, kR - overlap), kR, 2650, 0);    // 2: on the plate at the seam
  p.add_sphere(Vec3(0.0, -0.0495, kR - overlap), kR, 2650, 0);   // 3: on the plate at the other seam
  dem::ToolSet& tools = wide_tool(sim);
  tools.periodic_tools = dem::PeriodicTools::section;
  EXPECT_NO_THROW(dem::check_tools_fold_into_section(tools, sim.config().periodic_y, 0.0));
  tools.record_contacts = true;
  sim.initialize();
  sim.step();  // at rest: the Hertz force of the overlap, no damping, no friction
  const double hertz = hertz_on_plane(overlap);
  std::vector<int> contacts(4, 0);
  std::vector<Vec3> on_tool(4, Vec3::Zero());
  for (const auto& c : tools.last_contacts) {
    ++contacts.at(c.particle);
    on_tool[c.particle] += c.force;
    EXPECT_GE(c.point.y(), -0.5 * kW);
    EXPECT_LT(c.point.y(), 0.5 * kW);
  }
  EXPECT_EQ(contacts, (std::vector<int>{1, 0, 1, 1}));
  EXPECT_NEAR(on_tool[0].y() / -hertz, 1.0, 1e-6);  // the sphere is pushed away from A, across the seam
  EXPECT_NEAR(on_tool[0].norm() / hertz, 1.0, 1e-6);
  for (int i : {2, 3}) EXPECT_NEAR(on_tool[i].z() / -hertz, 1.0, 1e-6) << "sphere " << i << ": one plate contact, not one per image";
}

// One repeat of a machine built of repeats (a disc unit) acts in every period: a block outside
// the section, its +y face at y = -0.0559, meets a sphere at y = 0.049 as its repeat one period
// up (face at 0.0441). As a section's tool the same block is another section's and meets nothing.
TEST(Periodic, ARepeatActsInEveryPeriodAndASectionOnlyInItself) {
  for (const auto mode : {dem::PeriodicTools::repeat, dem::PeriodicTools::section}) {
    dem::PairParameters pp;
    dem::Simulation sim(one_material(1e7, 0.3, 2650, pp, true), periodic_config(0.5));
    const double overlap = 1e-4;
    sim.particles().add_sphere(Vec3(-0.1, 0.049, 0.05), kR, 2650, 0);
    dem::TriangleMesh block = dem::make_box(Vec3(0.02, 0.02, 0.02));
    Eigen::Isometry3d at = Eigen::Isometry3d::Identity();
    at.translation() = Vec3(-0.1, 0.049 - (kR - overlap) - 0.1 - 0.01, 0.05);
    block.transform(at);
    dem::ToolSet& tools = still_tool(sim, "block", std::move(block));
    tools.periodic_tools = mode;
    tools.record_contacts = true;
    sim.initialize();
    sim.step();
    const double hertz = hertz_on_plane(overlap);
    if (mode == dem::PeriodicTools::repeat) {
      ASSERT_EQ(tools.last_contacts.size(), 1u);
      EXPECT_NEAR(tools.last_contacts[0].force.y() / -hertz, 1.0, 1e-6);
      EXPECT_NEAR(tools.last_contacts[0].force.norm() / hertz, 1.0, 1e-6);
    } else {
      EXPECT_TRUE(tools.last_contacts.empty());
    }
  }
}

// The link frame turned a quarter turn about z: the bar, 40 mm long along its own x, runs along
// the world's y from -0.12 to -0.08 m, one period below the section; its repeat one period up
// spans y -0.02 to 0.02 m, and its +x face in the world (its own -y face) is at x = 0.002 m. A
// sphere at y = 0.01 meets that face through its image at y = -0.09, which lies 11 mm outside the
// bar's extent in the link's own y: the image test must use the turned link's extent in the world.
TEST(Periodic, ATurnedRepeatMeetsSpheresAlongItsLengthInTheWorld) {
  dem::PairParameters pp;
  dem::Simulation sim(one_material(1e7, 0.3, 2650, pp, true), periodic_config(0.5));
  const double overlap = 1e-4;
  sim.particles().add_sphere(Vec3(0.002 + kR - overlap, 0.01, 0.05), kR, 2650, 0);
  Eigen::Isometry3d pose(Eigen::AngleAxisd(0.5 * M_PI, Vec3::UnitZ()));
  pose.translation() = Vec3(0, -0.1, 0.05);
  dem::ToolSet& tools = still_tool(sim, "bar", dem::make_box(Vec3(0.04, 0.004, 0.02)), pose);
  tools.periodic_tools = dem::PeriodicTools::repeat;
  tools.record_contacts = true;
  sim.initialize();
  sim.step();
  ASSERT_EQ(tools.last_contacts.size(), 1u);
  const double hertz = hertz_on_plane(overlap);
  EXPECT_NEAR(tools.last_contacts[0].force.x() / -hertz, 1.0, 1e-6);
  EXPECT_NEAR(tools.last_contacts[0].force.norm() / hertz, 1.0, 1e-6);
  EXPECT_NEAR(tools.last_contacts[0].point.y(), 0.01 - kW, 1e-12);  // on the bar, where the image touches it
}

TEST(Periodic, AToolPartCutOpenByASeamIsRefused) {
  dem::PairParameters pp;
  auto tools_with = [](const dem::TriangleMesh& part, dem::Simulation& sim) -> dem::ToolSet& {
    return still_tool(sim, "part", part);
  };
  const dem::PeriodicY section{true, -0.5 * kW, kW};
  {
    dem::Simulation sim(one_material(1e7, 0.3, 2650, pp, true), periodic_config(0.5));
    EXPECT_NO_THROW(dem::check_tools_fold_into_section(tools_with(dem::make_rectangle(0.4, 1.0), sim), section, 0.0));
  }
  {
    dem::Simulation sim(one_material(1e7, 0.3, 2650, pp, true), periodic_config(0.5));
    dem::TriangleMesh tooth = dem::make_box(Vec3(0.02, 0.02, 0.02));
    Eigen::Isometry3d at = Eigen::Isometry3d::Identity();
    at.translation() = Vec3(0, 0.5 * kW, 0.05);  // across the seam at +W/2
    tooth.transform(at);
    tooth.finalize();
    EXPECT_THROW(dem::check_tools_fold_into_section(tools_with(tooth, sim), section, 0.0), dem::ConfigError);
  }
  {
    dem::Simulation sim(one_material(1e7, 0.3, 2650, pp, true), periodic_config(0.5));
    dem::TriangleMesh slope = dem::make_rectangle(0.4, 1.0);
    slope.transform(Eigen::Isometry3d(Eigen::AngleAxisd(0.2, Vec3::UnitX())));  // rises along y
    slope.finalize();
    EXPECT_THROW(dem::check_tools_fold_into_section(tools_with(slope, sim), section, 0.0), dem::ConfigError);
  }
}

}  // namespace
}  // namespace tillage::test
