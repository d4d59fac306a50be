// rostest of one scenario through the node set (tests/ros/scenario_run.launch): /clock advances,
// the TF tree reaches every listed frame, a wrench per tool link arrives at every control tick and
// the soil state at its cloud period, the run ends by itself, metrics.json holds every expected key
// with a finite value (metric_keys: values checked elsewhere, by the unit tests and make validate)
// and every bounded one inside bounds the scene sets (metric_ranges: the depth the hitch or the
// wheels hold, the sign of a draft), every metric agrees with a headless tillage_run of the
// scenario (tests/ros/headless_run.h), metrics_node wrote its files, and the bag holds the
// recorded topics. Expectations: tests/ros/scenarios/<scenario>.yaml.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/WrenchStamped.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_ros/transform_listener.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "headless_run.h"

namespace {

std::vector<std::string> string_list(ros::NodeHandle& pnh, const std::string& key) {
  std::vector<std::string> v;
  EXPECT_TRUE(pnh.getParam(key, v)) << "~" << key << " missing in the expectations file";
  return v;
}

std::map<std::string, std::array<double, 2>> ranges(ros::NodeHandle& pnh) {
  XmlRpc::XmlRpcValue x;
  std::map<std::string, std::array<double, 2>> r;
  if (!pnh.getParam("metric_ranges", x) || x.getType() != XmlRpc::XmlRpcValue::TypeStruct) {
    ADD_FAILURE() << "~metric_ranges missing";
    return r;
  }
  const auto num = [](XmlRpc::XmlRpcValue& v) {
    if (v.getType() == XmlRpc::XmlRpcValue::TypeInt) return static_cast<double>(static_cast<int>(v));
    if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble) return static_cast<double>(v);
    ADD_FAILURE() << "~metric_ranges: a bound is not a number";
    return std::nan("");
  };
  for (auto& [key, value] : x) {
    if (value.getType() != XmlRpc::XmlRpcValue::TypeArray || value.size() != 2) {
      ADD_FAILURE() << "~metric_ranges/" << key << " must be [low, high]";
      continue;
    }
    r[key] = {num(value[0]), num(value[1])};
  }
  return r;
}

// The topics in a bag, read with the rosbag Python API (python3-rosbag).
std::set<std::string> bag_topics(const std::string& bag) {
  const std::string cmd = "/usr/bin/python3 -c \"import rosbag,sys; b=rosbag.Bag(sys.argv[1]); "
                          "print('\\n'.join(b.get_type_and_topic_info().topics))\" " + bag;
  std::set<std::string> topics;
  std::unique_ptr<FILE, int (*)(FILE*)> p(popen(cmd.c_str(), "r"), pclose);
  char line[512];
  while (p && fgets(line, sizeof line, p.get())) {
    std::string s(line);
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
    topics.insert(s);
  }
  return topics;
}

void check_scenario_run();

TEST(ScenarioRun, NodeSetRunsTheScenarioToTheEnd) {
  try {
    check_scenario_run();
  } catch (const std::exception& e) {
    FAIL() << e.what();
  }
}

void check_scenario_run() {
  ros::NodeHandle nh, pnh("~");
  std::string scenario, out;
  double control_period = 0, cloud_period = 0;
  ASSERT_TRUE(pnh.getParam("scenario", scenario));
  ASSERT_TRUE(pnh.getParam("out", out));
  ASSERT_TRUE(pnh.getParam("control_period", control_period));
  ASSERT_TRUE(pnh.getParam("cloud_period", cloud_period));
  const auto frames = string_list(pnh, "frames");
  const auto links = string_list(pnh, "wrench_links");
  const auto recorded = string_list(pnh, "bag_topics");
  const auto expected = ranges(pnh);
  const auto present = string_list(pnh, "metric_keys");

  tf2_ros::Buffer tf(ros::Duration(100.0));
  tf2_ros::TransformListener listener(tf);
  bool done = false;
  double last_clock = 0.0;
  int clocks = 0, clouds = 0, heights = 0;
  std::map<std::string, int> wrenches;
  std::vector<ros::Subscriber> subs;
  subs.push_back(nh.subscribe<diagnostic_msgs::DiagnosticArray>("/soil_dem/metrics", 1, [&](const diagnostic_msgs::DiagnosticArray::ConstPtr&) { done = true; }));
  subs.push_back(nh.subscribe<rosgraph_msgs::Clock>("/clock", 1000, [&](const rosgraph_msgs::Clock::ConstPtr& c) {
    last_clock = std::max(last_clock, c->clock.toSec());
    ++clocks;
  }));
  subs.push_back(nh.subscribe<sensor_msgs::PointCloud2>("/soil/particles", 100, [&](const sensor_msgs::PointCloud2::ConstPtr&) { ++clouds; }));
  subs.push_back(nh.subscribe<sensor_msgs::PointCloud2>("/soil/height_map", 100, [&](const sensor_msgs::PointCloud2::ConstPtr&) { ++heights; }));
  for (const auto& l : links)
    subs.push_back(nh.subscribe<geometry_msgs::WrenchStamped>("/soil_dem/wrench/" + l, 10000, [&wrenches, l](const geometry_msgs::WrenchStamped::ConstPtr&) { ++wrenches[l]; }));

  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(280.0);
  while (!done && ros::WallTime::now() < deadline) {
    ros::spinOnce();
    ros::WallDuration(0.005).sleep();
  }
  ASSERT_TRUE(done) << scenario << ": the run did not end by itself (no final metrics)";
  for (int i = 0; i < 100; ++i) {  // the last queued messages
    ros::spinOnce();
    ros::WallDuration(0.01).sleep();
  }

  const auto j = nlohmann::json::parse(std::ifstream(out + "/metrics.json"));
  const auto& m = j.at("metrics");
  // Every listed metric is there and finite; the bounded ones inside their bounds.
  std::vector<std::string> listed = present;
  for (const auto& [key, range] : expected) listed.push_back(key);
  for (const auto& key : listed) {
    ASSERT_TRUE(m.contains(key)) << scenario << ": metrics.json lacks " << key;
    ASSERT_TRUE(m[key].is_number() && std::isfinite(m[key].get<double>())) << scenario << ": " << key << " is not finite (" << m[key] << ")";
  }
  for (const auto& [key, range] : expected) {
    const double v = m[key].get<double>();
    EXPECT_TRUE(v >= range[0] && v <= range[1])
        << scenario << ": " << key << " = " << v << " outside [" << range[0] << ", " << range[1] << "]";
  }
  EXPECT_FALSE(j.at("active_modules").empty());
  // The same scenario headless: what the node set computed is what tillage_run computes.
  const std::string headless = tillage_test::run_headless(std::string(TILLAGE_SOURCE_DIR) + "/config/scenarios/" + scenario +
                                                          ".yaml --profile ci --bed-cache '' --threads 0");
  if (!headless.empty()) {
    const auto h = nlohmann::json::parse(std::ifstream(headless + "/metrics.json"));
    EXPECT_GE(tillage_test::expect_same_metrics(h.at("metrics"), m, scenario), 5);
    if (!::testing::Test::HasFailure()) std::filesystem::remove_all(headless);
  }

  // Time advanced to the end of the run (the clock counts machine time, the pass's sim_time_s).
  const double sim_time = m.at("sim_time_s").get<double>();
  EXPECT_GT(clocks, 10);
  if (!links.empty()) EXPECT_NEAR(last_clock, sim_time, 2 * control_period);
  // Rates: a wrench per link per tick, a cloud (and its height map) per cloud period. A few may be
  // in flight when the final metrics arrive.
  const double ticks = std::floor(last_clock / control_period + 1e-9);
  for (const auto& l : links) EXPECT_GE(wrenches[l], 0.95 * ticks - 2) << l << ": " << wrenches[l] << " wrenches for " << ticks << " ticks";
  const double cloud_ticks = std::floor(last_clock / cloud_period + 1e-9);
  EXPECT_GE(clouds, 0.9 * cloud_ticks - 1) << clouds << " clouds for " << cloud_ticks << " periods";
  EXPECT_GE(heights, 0.9 * cloud_ticks - 2) << heights << " height maps for " << cloud_ticks << " periods";

  // The TF tree: every listed frame reaches map.
  for (const auto& f : frames)
    EXPECT_TRUE(tf.canTransform("map", f, ros::Time(0), ros::Duration(0.0))) << "no TF from map to " << f;

  // metrics_node wrote its outputs when the final metrics arrived.
  for (int i = 0; i < 300 && !std::filesystem::exists(out + "/metrics_ros.json"); ++i) ros::WallDuration(0.01).sleep();
  EXPECT_TRUE(std::filesystem::exists(out + "/metrics_ros.json"));
  EXPECT_TRUE(std::filesystem::exists(out + "/online_timeseries.csv"));

  // Stop the recorder so the bag is closed, then read its topics.
  const std::string bag = out + "/run.bag";
  int killed = -1;
  for (int attempt = 0; attempt < 5 && killed != 0; ++attempt) {
    if (attempt) ros::WallDuration(1.0).sleep();
    killed = std::system(("rosnode kill /recorder > " + out + "/rosnode_kill.log 2>&1").c_str());
  }
  ASSERT_EQ(killed, 0) << "rosnode kill /recorder failed: see " << out << "/rosnode_kill.log";
  for (int i = 0; i < 1000 && !std::filesystem::exists(bag); ++i) ros::WallDuration(0.01).sleep();
  ASSERT_TRUE(std::filesystem::exists(bag)) << bag << " was not closed";
  const auto topics = bag_topics(bag);
  for (const auto& t : recorded) EXPECT_TRUE(topics.count(t)) << bag << " lacks " << t;
  if (!::testing::Test::HasFailure()) std::filesystem::remove_all(out);  // a failed run's folder stays to be read
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_scenario_run");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
