// Time-step limits, the stability guard, and the stiff/extreme case table.
#include <gtest/gtest.h>

#include <algorithm>

#include "dem/stability_cases.h"
#include "dem_fixtures.h"

namespace tillage::test {
namespace {

TEST(TimeStep, RayleighTimeMatchesHandValue) {
  // pi * 0.005 * sqrt(2650 / 1e6) / (0.1631 * 0.3 + 0.8766) = 0.015708 * 0.051478 / 0.92553
  EXPECT_NEAR(dem::rayleigh_time(0.005, 2650, 1e6, 0.3), 8.7368e-4, 1e-7);
}

TEST(TimeStep, HertzContactTimeMatchesHandValue) {
  // 2.87 (m*^2 / (R* E*^2 v))^(1/5) with m* = 1e-3 kg, R* = 2.5e-3 m, E* = 1e6 Pa, v = 1 m/s:
  // (1e-6 / (2.5e-3 * 1e12))^0.2 = (4e-16)^0.2 = exp(0.2 ln 4e-16) = 8.3255e-4
  EXPECT_NEAR(dem::hertz_contact_time(1e-3, 2.5e-3, 1e6, 1.0), 2.87 * 8.3255e-4, 1e-7);
}

dem::Simulation one_sphere(double dt, bool unsafe) {
  dem::PairParameters pp;
  dem::SimulationConfig c = config("hertz_mindlin", "mindlin", dt);
  c.time_step.allow_unsafe = unsafe;
  c.time_step.max_impact_speed = 7.0;
  dem::Simulation sim(one_material(1e6, 0.3, 2650, pp, true), c);
  sim.particles().add_sphere(Vec3(0, 0, 0.1), 0.005, 2650, 0);
  return sim;
}

TEST(TimeStep, DefaultIsTwentyPercentOfRayleigh) {
  dem::Simulation sim = one_sphere(0.0, false);
  sim.initialize();
  EXPECT_NEAR(sim.dt(), 0.2 * dem::rayleigh_time(0.005, 2650, 1e6, 0.3), 1e-12);
}

TEST(TimeStep, StepAboveTheLimitIsRefusedWithBothNumbers) {
  const double tr = dem::rayleigh_time(0.005, 2650, 1e6, 0.3);
  dem::Simulation sim = one_sphere(1.5 * tr, false);
  try {
    sim.initialize();
    FAIL() << "a step of 150 % of Rayleigh was accepted";
  } catch (const dem::ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("150 % of the Rayleigh time"), std::string::npos) << m;
    EXPECT_NE(m.find("0.000873"), std::string::npos) << m;  // the Rayleigh time itself
    EXPECT_NE(m.find("Hertz contact time"), std::string::npos) << m;
    EXPECT_NE(m.find("allow_unsafe"), std::string::npos) << m;
  }
  dem::Simulation forced = one_sphere(1.5 * tr, true);
  EXPECT_NO_THROW(forced.initialize());
  EXPECT_FALSE(forced.time_step_report().accepted);
}

TEST(Guard, NonFiniteVelocityStopsTheRunNamingTheParticle) {
  dem::Simulation sim = one_sphere(1e-5, false);
  sim.initialize();
  sim.particles().v[0] = Vec3(std::nan(""), 0, 0);
  try {
    sim.run(sim.config().guard.check_interval);
    FAIL() << "NaN went through";
  } catch (const dem::StabilityError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("non-finite"), std::string::npos) << m;
    EXPECT_NE(m.find("particle id 0"), std::string::npos) << m;
  }
}

TEST(Guard, RunawaySpeedAndDeepOverlapStopTheRun) {
  dem::Simulation fast = one_sphere(1e-5, false);
  fast.initialize();
  fast.particles().v[0] = Vec3(0, 0, 5e3);
  EXPECT_THROW(fast.run(fast.config().guard.check_interval), dem::StabilityError);
  // A 60 % overlap pushes the spheres apart within a few steps; the guard must still see it at
  // its next check because the force loop records the deepest overlap of every step.
  dem::PairParameters pp;
  dem::SimulationConfig cfg = config("hertz_mindlin", "mindlin", 1e-5);
  cfg.guard.max_speed = 1e6;  // let the overlap, not the ejection speed, trip the guard
  dem::Simulation deep(one_material(1e6, 0.3, 2650, pp, true), cfg);
  deep.particles().add_sphere(Vec3(0, 0, 0.1), 0.005, 2650, 0);
  deep.particles().add_sphere(Vec3(0.004, 0, 0.1), 0.005, 2650, 0);
  deep.initialize();
  try {
    deep.run(cfg.guard.check_interval);
    FAIL() << "deep overlap went through";
  } catch (const dem::StabilityError& e) {
    EXPECT_NE(std::string(e.what()).find("overlap"), std::string::npos) << e.what();
  }
}

// Every stiff/extreme case either runs with bounded energy and the input restitution, or is
// refused/stopped with a message that names what to change.
TEST(StabilityCases, EachCaseRunsCorrectlyOrIsRefusedOrStopped) {
  for (const auto& c : dem::standard_stability_cases()) {
    const dem::StabilityOutcome o = dem::run_stability_case(c);
    SCOPED_TRACE(::testing::Message() << "G " << c.shear_modulus << " dt/T_R " << c.rayleigh_fraction << " v "
                                      << c.impact_speed << " e " << c.restitution << " gamma " << c.surface_energy
                                      << ": " << dem::to_string(o.status) << " " << o.message);
    switch (o.status) {
      case dem::StabilityOutcome::Status::ran:
        EXPECT_LE(o.energy_ratio, 1.0 + 1e-3);
        if (c.surface_energy == 0.0) {
          // 5 % relative, or 0.01 absolute for nearly plastic impacts (e = 0.01 rebounds at ~0).
          EXPECT_NEAR(o.restitution_measured, c.restitution, std::max(0.05 * c.restitution, 0.01));
        }
        break;
      case dem::StabilityOutcome::Status::refused:
        EXPECT_NE(o.message.find("Rayleigh"), std::string::npos);
        EXPECT_TRUE(c.rayleigh_fraction > 0.4 || o.steps_per_contact < 5.0 || o.message.find("contact") != std::string::npos);
        break;
      case dem::StabilityOutcome::Status::stopped:
        EXPECT_NE(o.message.find("stability guard"), std::string::npos);
        break;
    }
  }
  // The stable region must not be refused: the default 20 % step at tool speeds runs.
  EXPECT_EQ(dem::run_stability_case({1e6, 0.2, 1.0, 0.5, 0.0}).status, dem::StabilityOutcome::Status::ran);
  EXPECT_EQ(dem::run_stability_case({7.9e10, 0.2, 1.0, 0.5, 0.0}).status, dem::StabilityOutcome::Status::ran);
  EXPECT_EQ(dem::run_stability_case({1e6, 1.5, 1.0, 0.5, 0.0}).status, dem::StabilityOutcome::Status::refused);
}

}  // namespace
}  // namespace tillage::test
