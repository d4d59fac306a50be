// What metrics_node and soil_state_node publish, computed without a master: the online draft means
// (metrics::OnlineLoads), the bonds broken per region since the first cloud
// (metrics::BondBreakageByRegion) and the height map's cell tops (metrics::cell_tops). Every
// expected number is worked out by hand from the readings below.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>

#include "metrics/online_loads.h"
#include "metrics/soil_state.h"

namespace fs = std::filesystem;
using namespace tillage::metrics;
using tillage::dem::ConfigError;

namespace {

// Window 1 s; drafts 10, 20, 30, 60 N at t = 0, 1, 2, 3 s. At t = 3 the window holds t >= 2 (30
// and 60: mean 45), a reading exactly one window old included; since the start 120 / 4 = 30.
TEST(OnlineLoads, TheWindowMeanHoldsTheLastWindowAndTheRunningMeanEveryReading) {
  OnlineLoads loads(1.0);
  const OnlineMeans first = loads.add({0.0, 10.0, 1.0, 0.5});
  EXPECT_DOUBLE_EQ(first.draft_window_mean, 10.0);
  EXPECT_DOUBLE_EQ(first.draft_running_mean, 10.0);
  const OnlineMeans second = loads.add({1.0, 20.0, 2.0, 0.5});
  EXPECT_DOUBLE_EQ(second.draft_window_mean, 15.0);  // t = 0 is exactly one window old: kept
  EXPECT_DOUBLE_EQ(second.draft_running_mean, 15.0);
  const OnlineMeans third = loads.add({2.0, 30.0, 3.0, 0.5});
  EXPECT_DOUBLE_EQ(third.draft_window_mean, 25.0);  // 20 and 30
  EXPECT_DOUBLE_EQ(third.draft_running_mean, 20.0);
  const OnlineMeans fourth = loads.add({3.0, 60.0, 4.0, 0.5});
  EXPECT_DOUBLE_EQ(fourth.draft_window_mean, 45.0);
  EXPECT_DOUBLE_EQ(fourth.draft_running_mean, 30.0);
  // A gap longer than the window leaves the new reading alone in it.
  const OnlineMeans late = loads.add({10.0, 5.0, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(late.draft_window_mean, 5.0);
  EXPECT_DOUBLE_EQ(late.draft_running_mean, 25.0);  // 125 / 5
}

TEST(OnlineLoads, AWindowThatIsNotPositiveIsRefused) {
  EXPECT_THROW(OnlineLoads(0.0), ConfigError);
  EXPECT_THROW(OnlineLoads(-0.1), ConfigError);
  EXPECT_THROW(OnlineLoads(std::numeric_limits<double>::quiet_NaN()), ConfigError);
}

TEST(OnlineLoads, TheSeriesAndTheSummaryAreWrittenWhole) {
  OnlineLoads loads(0.5);
  loads.add({0.25, 100.0, -20.0, 3.0});
  loads.add({0.5, 300.0, -40.0, -1.0});
  EXPECT_EQ(loads.timeseries_csv(), "time_s,draft_N,vertical_N,lateral_N\n0.25,100,-20,3\n0.5,300,-40,-1\n");
  const nlohmann::ordered_json j = loads.summary({{"draft_force_N_mean", "210.5"}, {"inversion_pct", "88"}});
  EXPECT_EQ(j["final"]["draft_force_N_mean"], "210.5");
  EXPECT_EQ(j["final"]["inversion_pct"], "88");
  EXPECT_DOUBLE_EQ(j["online"]["draft_force_N_running_mean"].get<double>(), 200.0);
  EXPECT_EQ(j["online"]["samples"], 2);

  const fs::path dir = fs::temp_directory_path() / ("test_online_metrics_" + std::to_string(::getpid())) / "run";
  loads.write(dir.string(), {{"draft_force_N_mean", "210.5"}});
  std::ifstream csv(dir / "online_timeseries.csv"), json(dir / "metrics_ros.json");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(csv), {}), loads.timeseries_csv());
  EXPECT_EQ(nlohmann::ordered_json::parse(json), loads.summary({{"draft_force_N_mean", "210.5"}}));
  fs::remove_all(dir.parent_path());
}

TEST(OnlineLoads, WithoutAReadingTheSummaryHasNoMeanAndNoSamples) {
  const nlohmann::ordered_json j = OnlineLoads(0.1).summary({});
  EXPECT_FALSE(j["online"].contains("draft_force_N_running_mean"));
  EXPECT_EQ(j["online"]["samples"], 0);
}

// Regions of 0.1 m. First cloud: grains 1, 2, 3 at x = 0.05, 0.15, 0.25 m holding 4, 4, 2 bonds.
// Second: grain 1 has moved to x = 0.12 and holds 2 (2 ends lost, now in region [0.1, 0.2)), grain
// 2 still 4, grain 3 holds 0 (2 ends in [0.2, 0.3)), and grain 4, new, holds 1 (its start). A bond
// has two ends: one bond in each of the two regions.
TEST(BondBreakageByRegion, EndsLostSinceEachGrainsFirstCloudAreCountedWhereTheGrainIsNow) {
  BondBreakageByRegion breakage(0.1);
  EXPECT_TRUE(breakage.update({{1, 0.05, 4.0f}, {2, 0.15, 4.0f}, {3, 0.25, 2.0f}}).empty());
  const std::vector<RegionBreakage> second =
      breakage.update({{1, 0.12, 2.0f}, {2, 0.15, 4.0f}, {3, 0.25, 0.0f}, {4, 0.05, 1.0f}});
  ASSERT_EQ(second.size(), 2u);
  EXPECT_DOUBLE_EQ(second[0].region_start, 0.1);
  EXPECT_EQ(second[0].bonds_broken, 1);
  EXPECT_DOUBLE_EQ(second[1].region_start, 0.2);
  EXPECT_EQ(second[1].bonds_broken, 1);
  // Third: grain 4 lost its bond's end and grain 2 two ends, both behind the origin now; the count
  // is since the first cloud, so grain 1 and 3 still count where they are.
  const std::vector<RegionBreakage> third =
      breakage.update({{1, 0.12, 2.0f}, {2, -0.05, 2.0f}, {3, 0.25, 0.0f}, {4, -0.01, 0.0f}});
  ASSERT_EQ(third.size(), 3u);
  EXPECT_DOUBLE_EQ(third[0].region_start, -0.1);
  EXPECT_EQ(third[0].bonds_broken, 1);  // 2 + 1 ends = 3: one whole bond
  EXPECT_DOUBLE_EQ(third[1].region_start, 0.1);
  EXPECT_EQ(third[1].bonds_broken, 1);
  EXPECT_DOUBLE_EQ(third[2].region_start, 0.2);
  EXPECT_EQ(third[2].bonds_broken, 1);
  EXPECT_THROW(BondBreakageByRegion(0.0), ConfigError);
}

// A 3 x 2 grid of 0.02 m cells from (1, -0.5) with one empty cell: five tops at the cells' centres.
TEST(CellTops, EveryCellHoldingSoilGivesItsCentreAtItsHeight) {
  HeightGrid g;
  g.x0 = 1.0, g.y0 = -0.5, g.cell = 0.02, g.nx = 3, g.ny = 2;
  const double none = std::numeric_limits<double>::quiet_NaN();
  g.height = {0.10, none, 0.12, 0.13, 0.14, 0.15};
  const std::vector<tillage::dem::Vec3> tops = cell_tops(g);
  ASSERT_EQ(tops.size(), 5u);
  EXPECT_DOUBLE_EQ(tops[0].x(), 1.01);
  EXPECT_DOUBLE_EQ(tops[0].y(), -0.49);
  EXPECT_DOUBLE_EQ(tops[0].z(), 0.10);
  EXPECT_DOUBLE_EQ(tops[1].x(), 1.05);  // (1, 0) is empty
  EXPECT_DOUBLE_EQ(tops[1].z(), 0.12);
  EXPECT_DOUBLE_EQ(tops[2].x(), 1.01);
  EXPECT_DOUBLE_EQ(tops[2].y(), -0.47);
  EXPECT_DOUBLE_EQ(tops[4].x(), 1.05);
  EXPECT_DOUBLE_EQ(tops[4].y(), -0.47);
  EXPECT_DOUBLE_EQ(tops[4].z(), 0.15);
}

}  // namespace
