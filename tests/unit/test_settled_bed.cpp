// A settled bed: 10 000 equal spheres poured into a box come to rest at a packing fraction
// between random loose (0.55) and random close (0.64) packing of equal spheres
// (Onoda & Liniger 1990; Scott & Kilgour 1969).
#include <gtest/gtest.h>

#include "scene/runner.h"

namespace tillage::scene {
namespace {

TEST(SettledBed, TenThousandSpheresComeToRestInTheRandomPackingRange) {
  Scenario s = load_scenario(std::string(TILLAGE_SOURCE_DIR) + "/config/scenarios/settled_bed.yaml");
  ASSERT_EQ(s.particles.count, 10000);
  ScenarioRunner runner(s);
  runner.prepare();
  while (runner.advance_to(runner.time() + 0.1)) {
  }
  std::map<std::string, double> m;
  for (const auto& kv : runner.metrics()) m[kv.key] = kv.value;
  EXPECT_EQ(m["settled"], 1.0) << "kinetic energy " << m["kinetic_energy_J"];
  EXPECT_LT(m["kinetic_energy_J"] / 10000.0, s.run.rest_kinetic_energy * 1.0001);
  EXPECT_GT(m["packing_fraction"], 0.55);
  EXPECT_LT(m["packing_fraction"], 0.64);
}

}  // namespace
}  // namespace tillage::scene
