// Same input and thread count give identical results: two runs of the same pour, through
// neighbour rebuilds and spatial re-sorting, end bit for bit equal; and the neighbour list holds
// exactly the pairs a search of every pair finds, in index order, however the grid is cut.
#include <gtest/gtest.h>

#include <omp.h>

#include <chrono>
#include <cstring>
#include <map>
#include <random>

#include "dem/neighbor_list.h"
#include "scene/runner.h"

namespace tillage::scene {
namespace {

std::vector<dem::Vec3> positions_by_id(const dem::Simulation& sim) {
  const dem::Particles& p = sim.particles();
  std::vector<dem::Vec3> out(p.size());
  for (size_t i = 0; i < p.size(); ++i) out[p.id[i]] = p.x[i];
  return out;
}

std::vector<dem::Vec3> run_once() {
  Scenario s = load_scenario(std::string(TILLAGE_SOURCE_DIR) + "/config/scenarios/settled_bed.yaml", "quick");
  omp_set_num_threads(2);
  s.sim.sort_every = 2;  // re-sort often so the test crosses many permutations
  auto sim = build_simulation(s);
  sim->initialize();
  sim->run(3000);
  EXPECT_GT(sim->neighbor_list().builds(), 10);
  return positions_by_id(*sim);
}

TEST(Determinism, SameInputSameThreadsSameBits) {
  const auto a = run_once();
  const auto b = run_once();
  ASSERT_EQ(a.size(), b.size());
  size_t differing = 0;
  for (size_t i = 0; i < a.size(); ++i) differing += std::memcmp(a[i].data(), b[i].data(), sizeof(double) * 3) != 0;
  EXPECT_EQ(differing, 0u);
}

// The force buffers are one a thread. A scene initialised on one thread and stepped on three
// (omp_set_num_threads between) must give what three threads from the start give, bit for bit;
// with buffers for one thread, the other two wrote past them.
std::vector<dem::Vec3> run_with_threads(int at_initialize, int when_stepping) {
  Scenario s = load_scenario(std::string(TILLAGE_SOURCE_DIR) + "/config/scenarios/settled_bed.yaml", "quick");
  omp_set_num_threads(at_initialize);
  auto sim = build_simulation(s);
  sim->initialize();
  omp_set_num_threads(when_stepping);
  sim->run(300);
  return positions_by_id(*sim);
}

TEST(Determinism, AThreadCountChangedAfterInitializeGetsBuffersForEveryThread) {
  const auto changed = run_with_threads(1, 3);
  const auto three = run_with_threads(3, 3);
  omp_set_num_threads(2);
  ASSERT_EQ(changed.size(), three.size());
  size_t differing = 0;
  for (size_t i = 0; i < changed.size(); ++i) differing += std::memcmp(changed[i].data(), three[i].data(), sizeof(double) * 3) != 0;
  EXPECT_EQ(differing, 0u);
  // And the buffers themselves refuse a thread they were not sized for.
  dem::ForceBuffers b;
  b.resize(1, 4);
  EXPECT_THROW(b.force(1), std::logic_error);
}

// Thread 0 adds into the particles' own arrays; the other threads' buffers are added in thread
// order and left cleared, and a step that never reached its reduction leaves nothing behind.
TEST(Determinism, ForceBuffersAddThreadsInOrderAndClearAsTheyReduce) {
  dem::Particles p;
  for (int k = 0; k < 3; ++k) p.add_sphere(dem::Vec3(k, 0, 0), 0.01, 2650, 0);
  dem::ForceBuffers b;
  b.resize(3, p.size());
  EXPECT_EQ(b.bytes(), 2u * 2 * 3 * sizeof(dem::Vec3));  // threads 1 and 2: force and torque
  EXPECT_THROW(b.force(0), std::logic_error);            // thread 0's arrays are bound per step
  p.force.assign(3, dem::Vec3(1, 0, 0));
  b.begin_step(p);
  EXPECT_EQ(b.force(0), p.force.data());
  b.force(0)[1] += dem::Vec3(0.5, 0, 0);
  b.force(1)[1] += dem::Vec3(0.25, 0, 0);
  b.force(2)[1] += dem::Vec3(0.125, 0, 0);
  b.torque(2)[2] += dem::Vec3(0, 0, 2);
  b.reduce_into(p);
  EXPECT_EQ(p.force[1].x(), 1.875);
  EXPECT_EQ(p.force[0].x(), 1.0);
  EXPECT_EQ(p.torque[2].z(), 2.0);
  // Reduced buffers are clear: a second reduction adds nothing.
  b.reduce_into(p);
  EXPECT_EQ(p.force[1].x(), 1.875);
  // A step stopped before its reduction (an engine threw) is cleared by the next begin_step.
  b.force(1)[0] += dem::Vec3(7, 0, 0);
  b.begin_step(p);
  b.reduce_into(p);
  EXPECT_EQ(p.force[0].x(), 1.0);
  // One thread: no buffers, and the reduction leaves the particles' sums as they are.
  b.resize(1, p.size());
  EXPECT_EQ(b.bytes(), 0u);
  b.begin_step(p);
  b.force(0)[2] += dem::Vec3(3, 0, 0);
  b.reduce_into(p);
  EXPECT_EQ(p.force[2].x(), 4.0);
}

// The parts of a step are timed without overlap: on a bed with walls and no bonds or tools, each
// part that runs has time, none that does not, and together they are no more than the wall time.
TEST(Determinism, StepCostsSplitTheStepsWallTimeWithoutCountingTwice) {
  Scenario s = load_scenario(std::string(TILLAGE_SOURCE_DIR) + "/tests/ros/fixtures/tiny_bed.yaml");
  ScenarioRunner runner(s);
  runner.prepare();
  runner.simulation().reset_step_costs();
  const auto t0 = std::chrono::steady_clock::now();
  runner.simulation().run(200);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::map<std::string, double> cost(runner.simulation().step_costs().begin(), runner.simulation().step_costs().end());
  double sum = 0.0;
  for (const auto& [part, seconds] : cost) sum += seconds;
  for (const char* part : {"integration", "neighbor_list", "pair_force", "wall_force", "force_reduction", "stability_guard"})
    EXPECT_GT(cost[part], 0.0) << part;
  EXPECT_EQ(cost.count("bonds") + cost.count("tool_force"), 0u);
  EXPECT_LE(sum, wall);
  EXPECT_GT(sum, 0.5 * wall);  // the steps are nearly all of run(): the loop adds a call each
}

// A scenario's run.threads holds inside each of the runner's calls (its steps run on 3 threads,
// the count its force buffers are sized for) and the caller's count is back after each.
TEST(Determinism, TheRunnerUsesItsThreadCountOnlyInsideItsCalls) {
  Scenario s = load_scenario(std::string(TILLAGE_SOURCE_DIR) + "/tests/ros/fixtures/tiny_bed.yaml");
  s.run.threads = 3;
  omp_set_num_threads(1);
  ScenarioRunner runner(s);
  runner.prepare();
  EXPECT_EQ(omp_get_max_threads(), 1);
  runner.advance_to(0.01);
  EXPECT_EQ(omp_get_max_threads(), 1);
  EXPECT_EQ(runner.simulation().threads(), 3);
  runner.metrics();
  EXPECT_EQ(omp_get_max_threads(), 1);
  omp_set_num_threads(2);
}

// A heap of 3375 touching 1.2 mm grains in a 40 mm cube, and 30 grains rolled out across a
// 0.5 m plate (what a funnel run looks like): the box is sparse, the heap dense.
TEST(NeighborList, HoldsEveryPairWithinReachOfADenseHeapOnAWidePlate) {
  dem::Particles p;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> jitter(-0.0002, 0.0002), plate(-0.25, 0.25);
  const double r = 0.0012;
  for (int i = 0; i < 15; ++i)
    for (int j = 0; j < 15; ++j)
      for (int k = 0; k < 15; ++k)
        p.add_sphere(dem::Vec3(i * 2.1 * r + jitter(rng), j * 2.1 * r + jitter(rng), k * 2.1 * r + jitter(rng)), r, 2650, 0);
  for (int k = 0; k < 30; ++k) p.add_sphere(dem::Vec3(plate(rng), plate(rng), r), r, 2650, 0);
  const double skin = 0.3 * r, range = 0.0001;
  dem::NeighborList list(skin, {});
  list.set_interaction_range(range);
  list.build(p, nullptr);
  std::vector<uint32_t> expected_offsets{0}, expected;
  for (uint32_t i = 0; i < p.size(); ++i) {
    for (uint32_t j = i + 1; j < p.size(); ++j)
      if ((p.x[j] - p.x[i]).norm() < 2 * r + range + skin) expected.push_back(j);
    expected_offsets.push_back(static_cast<uint32_t>(expected.size()));
  }
  EXPECT_GT(expected.size(), 9000u);  // nearly all of the 3 x 14 x 15 x 15 = 9450 lattice pairs
  EXPECT_EQ(list.offsets(), expected_offsets);
  EXPECT_EQ(list.neighbors(), expected);
}

}  // namespace
}  // namespace tillage::scene
