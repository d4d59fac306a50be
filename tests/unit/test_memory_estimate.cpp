// The memory estimate made from a scenario before a run: its parts against sizes derived by hand
// (the particle arrays, the force buffers) and measured on a prepared, bonded bed (the neighbour
// list, the bonds); a run's peak resident memory within it; a run that does not fit refused with
// the estimate and the limit, before anything is allocated.
#include <gtest/gtest.h>
#include <omp.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "scene/bed_preparation.h"
#include "scene/memory_estimate.h"
#include "scene/runner.h"
#include "scene/scene_builder.h"

namespace tillage::scene {
namespace {

namespace fs = std::filesystem;

// A bonded two-layer bed of 800 spheres (the bed tests' scene).
const char* kBed = R"(
scenario: bonded_bed
materials:
  - {name: soil, density: 2650, shear_modulus: 1.0e6, poisson: 0.3}
  - {name: steel, density: 7850, shear_modulus: 7.9e10, poisson: 0.3}
interactions:
  - {pair: [soil, soil], restitution: 0.3, friction: 0.6}
  - {pair: [soil, steel], restitution: 0.3, friction: 0.5}
time_step: {dt: 5.0e-5, max_impact_speed: 2.0}
bin: {length: 0.1, width: 0.06, depth: 0.2}
particles: {count: 800, radius_mean: 0.003, radius_std: 0.0003, seed: 11}
bed:
  layers:
    - {name: top, material: soil, depth: [0.0, 0.02]}
  bonds: {normal_stiffness: 4.0e6, shear_stiffness: 5.5e6, critical_normal_stress: 4.0e5,
          critical_shear_stress: 9.0e5, formation_ratio: 1.05}
run: {settle_time: 1.0, rest_kinetic_energy: 1.0e-8}
)";

double part(const MemoryEstimate& e, const std::string& name) {
  for (const auto& [n, b] : e.parts)
    if (n == name) return b;
  ADD_FAILURE() << "no part " << name << " in " << e.describe();
  return 0.0;
}

TEST(MemoryEstimate, TheParticleArraysAndForceBuffersAreTheirElementSizes) {
  // x, v, omega, force, torque and x0 (six 24-byte vectors), radius, mass, inv_mass, inv_inertia
  // (four doubles), clump (4), material (2), layer (1), id (4): 187 bytes a sphere.
  EXPECT_EQ(dem::Particles::bytes_per_sphere(), 6u * 24 + 4 * 8 + 4 + 2 + 1 + 4);
  Scenario s = parse_scenario(kBed);
  s.particles.count = 1000;
  const MemoryEstimate e = estimate_memory(s, 3);
  EXPECT_DOUBLE_EQ(part(e, "particles"), 1000.0 * (187 + 24));  // an applied force would add 24
  // Force and torque for threads 1 and 2; thread 0 adds into the particles' own arrays.
  EXPECT_DOUBLE_EQ(part(e, "force buffers"), 2 * 1000.0 * 2 * 24);
  // Clumps of three spheres: three times the spheres, their clump records besides.
  s.particles.shapes = {{"three_sphere", 1.0}};
  const MemoryEstimate c = estimate_memory(s, 3);
  EXPECT_DOUBLE_EQ(c.spheres, 3000.0);
  EXPECT_DOUBLE_EQ(part(c, "particles"), 3000.0 * (187 + 24));
  EXPECT_GT(part(c, "clumps"), 1000.0 * (4 * 24 + 32 + 8 + 24));
}

TEST(MemoryEstimate, TheNeighbourListAndBondsOfAPreparedBedAreAsEstimated) {
  omp_set_num_threads(2);
  const Scenario s = parse_scenario(kBed);
  auto sim = build_empty_simulation(s);
  prepare_bed(*sim, s, "");
  sim->run(200);
  const double n = static_cast<double>(sim->particles().size());
  const MemoryEstimate e = estimate_memory(s, 2);
  ASSERT_EQ(n, e.spheres);
  // Half-list entries a sphere in the settled bed (touching neighbours and those within the skin).
  const double measured = static_cast<double>(sim->neighbor_list().neighbors().size()) / n;
  std::printf("[ measured ] %.3f half-list entries a sphere (estimate %.3f), %.0f bonds for %.0f spheres\n", measured,
              e.neighbours_per_sphere, static_cast<double>(sim->bonds()->formed()), n);
  EXPECT_GE(e.neighbours_per_sphere, measured);
  EXPECT_LT(e.neighbours_per_sphere, 1.4 * measured) << "measured " << measured;
  // The list's memory: what it holds between rebuilds up to twice that (old and new) at one.
  const double list = static_cast<double>(sim->neighbor_list().bytes());
  EXPECT_GT(part(e, "neighbour list"), list);
  EXPECT_LT(part(e, "neighbour list"), 3.0 * list);
  // Bonds: one a touching pair of the bed.
  const double bonds = static_cast<double>(sim->bonds()->formed());
  EXPECT_GT(part(e, "bonds"), bonds * sizeof(dem::Bond));
  EXPECT_LT(part(e, "bonds"), 1.4 * bonds * (sizeof(dem::Bond) + 1.0) + 8.0 * n + 4.0 * 64.0 * n) << "bonds formed: " << bonds;
  EXPECT_GT(part(e, "particles"), static_cast<double>(sim->particles().bytes()));
}

// A run's peak resident memory (the kernel's count, from wait4; no pictures: their python is not the run) is under the estimate, and the
// estimate is not so far above it that it would turn away runs that fit.
TEST(MemoryEstimate, ARunsPeakResidentMemoryIsWithinTheEstimate) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer's shadow memory and quarantine are not the run's";
#endif
  const std::string scenario = std::string(TILLAGE_SOURCE_DIR) + "/tests/unit/fixtures/scenarios/blade_pass.yaml";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    setenv("OMP_WAIT_POLICY", "passive", 1);
    execl(TILLAGE_RUN_BIN, TILLAGE_RUN_BIN, scenario.c_str(), "--bed-cache", "", "--threads", "2", "--quiet", "--out",
          "/tmp/tillage_memory_estimate_run", "--no-figures", static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  struct rusage use {};
  ASSERT_EQ(wait4(pid, &status, 0, &use), pid);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  fs::remove_all("/tmp/tillage_memory_estimate_run");
  const double peak = 1024.0 * static_cast<double>(use.ru_maxrss);
  const double estimate = estimate_memory(load_scenario(scenario), 2).total();
  std::printf("[ measured ] peak resident %.1f MiB, estimate %.1f MiB\n", peak / 1048576, estimate / 1048576);
  EXPECT_LT(peak, estimate) << "peak " << peak / 1048576 << " MiB";
  EXPECT_GT(peak, estimate / 2.5) << "peak " << peak / 1048576 << " MiB, estimate " << estimate / 1048576 << " MiB";
}

TEST(MemoryEstimate, ARunThatDoesNotFitIsRefusedWithTheEstimateAndTheLimit) {
  Scenario s = parse_scenario(kBed);
  s.particles.count = 20000000;
  try {
    require_memory(s, 2, 1024.0 * 1048576);
    ADD_FAILURE() << "a 20 million sphere bed fit in 1 GiB";
  } catch (const dem::ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("needs about"), std::string::npos) << m;
    EXPECT_NE(m.find("1024 MiB available"), std::string::npos) << m;
    EXPECT_NE(m.find("neighbour list"), std::string::npos) << m;
    EXPECT_NE(m.find("particles.count"), std::string::npos) << m;
  }
  EXPECT_NO_THROW(require_memory(parse_scenario(kBed), 2, 1024.0 * 1048576));
  // Through the runner, with the limit from the environment: refused at once, nothing built.
  setenv("TILLAGE_MEMORY_LIMIT_MB", "256", 1);
  std::string source;
  EXPECT_DOUBLE_EQ(available_memory_bytes(&source), 256.0 * 1048576);
  EXPECT_EQ(source, "TILLAGE_MEMORY_LIMIT_MB");
  ScenarioRunner runner(s, "");
  const auto start = std::chrono::steady_clock::now();
  EXPECT_THROW(runner.prepare(), dem::ConfigError);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
  unsetenv("TILLAGE_MEMORY_LIMIT_MB");
}

}  // namespace
}  // namespace tillage::scene
