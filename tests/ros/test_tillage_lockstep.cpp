// rostest of the node set in lockstep: the blade's depth comes out at the commanded 20 mm (the
// DEM carried the tool on the poses tractor_hitch_node published), each tick's wrench arrives,
// the soil state and online metrics are published, and every metric agrees with a headless
// tillage_run of the same scenario to 1e-9 relative (same core, same bed, the same tick-sampled
// poses: the TF path carries them unchanged).
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/WrenchStamped.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "headless_run.h"

namespace {

TEST(TillageLockstep, BladePassThroughTheNodeSet) {
  ros::NodeHandle nh;
  std::map<std::string, std::string> metrics;
  int wrenches = 0, heights = 0, online = 0;
  double last_wrench_t = -1;
  bool wrench_monotone = true;
  auto m = nh.subscribe<diagnostic_msgs::DiagnosticArray>("/soil_dem/metrics", 1, [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& a) {
    for (const auto& s : a->status)
      for (const auto& kv : s.values) metrics[kv.key] = kv.value;
  });
  auto w = nh.subscribe<geometry_msgs::WrenchStamped>("/soil_dem/wrench/blade", 1000, [&](const geometry_msgs::WrenchStamped::ConstPtr& x) {
    wrench_monotone = wrench_monotone && x->header.stamp.toSec() > last_wrench_t;
    last_wrench_t = x->header.stamp.toSec();
    ++wrenches;
  });
  auto h = nh.subscribe<sensor_msgs::PointCloud2>("/soil/height_map", 10, [&](const sensor_msgs::PointCloud2::ConstPtr&) { ++heights; });
  auto o = nh.subscribe<diagnostic_msgs::DiagnosticArray>("/metrics/online", 1000, [&](const diagnostic_msgs::DiagnosticArray::ConstPtr&) { ++online; });
  // The same scenario headless, while the node set prepares its bed.
  // Fresh folders for both runs, so no file from an earlier run can stand in for this one's.
  std::string node_out;
  ASSERT_TRUE(ros::NodeHandle("~").getParam("node_out", node_out));
  // It inherits OMP_WAIT_POLICY=passive from tillage_lockstep.test (see there why).
  const std::string out = tillage_test::run_headless(std::string(TILLAGE_SOURCE_DIR) +
                                                     "/tests/unit/fixtures/scenarios/blade_pass.yaml --bed-cache '' --threads 2");
  ASSERT_FALSE(out.empty());
  const auto j = nlohmann::json::parse(std::ifstream(out + "/metrics.json"));
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(150.0);
  while (metrics.empty() && ros::WallTime::now() < deadline) {
    ros::spinOnce();
    ros::WallDuration(0.01).sleep();
  }
  ASSERT_FALSE(metrics.empty()) << "no final metrics from soil_dem_node";
  EXPECT_NEAR(std::stod(metrics.at("tillage_depth_mm_mean")), 20.0, 1e-3);
  EXPECT_NEAR(std::stod(metrics.at("sim_time_s")), 0.2, 1e-3);
  const double draft = std::stod(metrics.at("draft_force_N_mean"));
  EXPECT_GT(draft, 0.5);
  EXPECT_GT(wrenches, 30);  // 0.2 s at 5 ms ticks: 40
  EXPECT_TRUE(wrench_monotone);
  EXPECT_GT(heights, 1);
  EXPECT_GT(online, 30);

  // Everything but the clocks on the wall.
  const auto node = nlohmann::json::parse(std::ifstream(node_out + "/metrics.json"));
  const int compared = tillage_test::expect_same_metrics(j["metrics"], node["metrics"], "blade_pass");
  EXPECT_GE(compared, 10);
  if (!::testing::Test::HasFailure()) std::filesystem::remove_all(out);
  // metrics_node wrote its file when the final metrics arrived.
  for (int i = 0; i < 200 && !std::filesystem::exists(node_out + "/metrics_ros.json"); ++i) {
    ros::spinOnce();
    ros::WallDuration(0.01).sleep();
  }
  EXPECT_TRUE(std::filesystem::exists(node_out + "/metrics_ros.json"));
  if (!::testing::Test::HasFailure()) std::filesystem::remove_all(node_out);  // a failed run's folder stays to be read
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_tillage_lockstep");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
