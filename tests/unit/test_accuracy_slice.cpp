// The CI slice of `make accuracy`: the blade-pass scene at two resolutions (7 mm and 5 mm grains
// filling the same bin), each headline metric closer to a stored reference from a much finer run
// (2.5 mm grains, tests/unit/fixtures/accuracy/blade_pass_reference.json) at the finer resolution.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace {

nlohmann::json run_blade(const std::string& profile) {
  const std::string out = "/tmp/tillage_accuracy_slice_" + profile;
  const std::string cmd = std::string(TILLAGE_RUN_BIN) + " " + TILLAGE_SOURCE_DIR +
                          "/tests/unit/fixtures/scenarios/blade_pass.yaml --profile " + profile +
                          " --threads 1 --bed-cache '' --quiet --out " + out;
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return nlohmann::json::parse(std::ifstream(out + "/metrics.json"))["metrics"];
}

TEST(AccuracySlice, FinerGrainsAreCloserToTheReference) {
  const auto ref = nlohmann::json::parse(std::ifstream(std::string(TILLAGE_SOURCE_DIR) +
                                                       "/tests/unit/fixtures/accuracy/blade_pass_reference.json"))["metrics"];
  const auto coarse = run_blade("coarse");
  const auto fine = run_blade("default");
  ASSERT_EQ(coarse["particles"].get<double>(), 656);
  ASSERT_EQ(fine["particles"].get<double>(), 1800);
  for (const char* key : {"draft_force_N_mean", "bed_bulk_density_kg_m3"}) {
    const double r = ref[key].get<double>();
    const double e_coarse = std::fabs(coarse[key].get<double>() - r) / r;
    const double e_fine = std::fabs(fine[key].get<double>() - r) / r;
    EXPECT_LT(e_fine, e_coarse) << key << ": 5 mm error " << e_fine << " vs 7 mm error " << e_coarse;
  }
}

}  // namespace
