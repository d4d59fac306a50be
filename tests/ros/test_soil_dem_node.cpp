// rostest: soil_dem_node starts, drives /clock forward in control ticks, and publishes the final
// metrics of the tiny bed: the particle count of the fixture, the simulated time the clock
// reached, and a packing fraction between random loose (0.55) and random close (0.64) packing
// of equal spheres (Scott & Kilgour 1969; Onoda & Liniger 1990), with a margin for the small bed.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>

#include <map>
#include <string>

namespace {

struct Listener {
  int clock_messages = 0;
  double last_clock = -1.0;
  bool clock_monotone = true;
  std::map<std::string, std::string> metrics;
  void on_clock(const rosgraph_msgs::Clock& c) {
    const double t = c.clock.toSec();
    if (t < last_clock) clock_monotone = false;
    last_clock = t;
    ++clock_messages;
  }
  void on_metrics(const diagnostic_msgs::DiagnosticArray& a) {
    for (const auto& s : a.status)
      for (const auto& kv : s.values) metrics[kv.key] = kv.value;
  }
};

TEST(SoilDemNode, ClockAdvancesAndMetricsArrive) {
  ros::NodeHandle nh;
  Listener l;
  ros::Subscriber cs = nh.subscribe("/clock", 1000, &Listener::on_clock, &l);
  ros::Subscriber ms = nh.subscribe("/soil_dem/metrics", 1, &Listener::on_metrics, &l);
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(100.0);
  while (l.metrics.empty() && ros::WallTime::now() < deadline) {
    ros::spinOnce();
    ros::WallDuration(0.01).sleep();
  }
  ASSERT_FALSE(l.metrics.empty()) << "no metrics from soil_dem_node within 100 s";
  EXPECT_GT(l.clock_messages, 10);
  EXPECT_TRUE(l.clock_monotone);
  EXPECT_EQ(std::stod(l.metrics.at("particles")), 600.0);
  const double sim_time = std::stod(l.metrics.at("sim_time_s"));
  EXPECT_GT(sim_time, 0.05);
  EXPECT_NEAR(l.last_clock, sim_time, 1e-6);
  const double phi = std::stod(l.metrics.at("packing_fraction"));
  EXPECT_GT(phi, 0.52);
  EXPECT_LT(phi, 0.66);
  EXPECT_NE(l.metrics.at("active_modules").find("pair_force"), std::string::npos);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_soil_dem_node");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
