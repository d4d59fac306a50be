// Same input and thread count give identical results: two runs of the same pour, through
// neighbour rebuilds and spatial re-sorting, end bit for bit equal.
#include <gtest/gtest.h>

#include <omp.h>

#include <cstring>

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

}  // namespace
}  // namespace tillage::scene
