// Checks tractor_hitch_node through TF as any ROS user sees it: the tree from map through the
// tractor and the hitch to the implement, the implement's depth reference at the commanded depth
// (to 1 mm), the travel speed (to 0.1 %), and the tractor's hitch points on the implement's.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <tf2_ros/transform_listener.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace {

geometry_msgs::Vector3 origin(const tf2_ros::Buffer& tf, const std::string& parent, const std::string& child, const ros::Time& t) {
  return tf.lookupTransform(parent, child, t, ros::Duration(5.0)).transform.translation;
}

TEST(TractorHitchNode, TreeDepthSpeedAndHitchPoints) {
  ros::NodeHandle nh;
  tf2_ros::Buffer tf(ros::Duration(30.0));
  tf2_ros::TransformListener listener(tf);
  std::set<std::string> joints;
  ros::Subscriber js = nh.subscribe<sensor_msgs::JointState>("joint_states", 10, [&](const sensor_msgs::JointState::ConstPtr& m) {
    for (const auto& n : m->name) joints.insert(n);
  });
  // The listener holds TF only from when it connected: pick the sample times after that (and after
  // the 0.5 s start ramp), on the node's 0.02 s tick grid, and wait until both have been published.
  const ros::WallTime give_up = ros::WallTime::now() + ros::WallDuration(60.0);
  while (ros::ok() && ros::Time::now().toSec() <= 0.0 && ros::WallTime::now() < give_up) ros::WallDuration(0.01).sleep();
  const double first = ros::Time::now().toSec();
  const double a = std::ceil((std::max(first, 0.5) + 0.3) / 0.02) * 0.02;
  const ros::Time t1(a), t2(a + 1.0);
  while (ros::ok() && ros::Time::now() < t2 + ros::Duration(0.5) && ros::WallTime::now() < give_up) {
    ros::spinOnce();
    ros::WallDuration(0.02).sleep();
  }
  ASSERT_GE(ros::Time::now().toSec(), (t2 + ros::Duration(0.5)).toSec()) << "simulated time from tractor_hitch_node stalled";

  const double depth = 0.2, speed = 5.75 / 3.6;
  const auto ref = origin(tf, "map", "depth_reference", t1);
  EXPECT_NEAR(ref.z, -depth, 1e-3) << "the share edge is not at the commanded depth";
  const double x1 = origin(tf, "map", "base_link", t1).x, x2 = origin(tf, "map", "base_link", t2).x;
  EXPECT_NEAR((x2 - x1) / (t2 - t1).toSec(), speed, 1e-3 * speed);
  // After the 0.5 s ramp: x(t) = start + v (t - ramp / 2).
  EXPECT_NEAR(x1, -1.5 + speed * (t1.toSec() - 0.25), 1e-6);

  // The tree: tractor links from robot_state_publisher, implement links hang off the hitch.
  for (const char* f : {"base_link", "rear_wheel_left", "rockshaft", "lift_rod_left", "lower_link_left", "top_link",
                        "pto_shaft", "implement_hitch", "implement_frame", "plough_body"})
    EXPECT_TRUE(tf.canTransform("map", f, t1, ros::Duration(2.0))) << f;
  std::string parent;
  EXPECT_TRUE(tf._getParent("implement_hitch", t1, parent));
  EXPECT_EQ(parent, "base_link");

  // The tractor's link chain ends where the implement's hitch points are (closed linkage).
  for (const auto& [tractor_frame, implement_frame] :
       std::vector<std::pair<std::string, std::string>>{{"lower_link_left_pin", "implement_lower_pin_left"},
                                                        {"lower_link_right_pin", "implement_lower_pin_right"},
                                                        {"top_link_pin", "implement_top_pin"}}) {
    const auto a = origin(tf, "base_link", tractor_frame, t1), b = origin(tf, "base_link", implement_frame, t1);
    EXPECT_LT(std::hypot(a.x - b.x, a.y - b.y, a.z - b.z), 1e-3) << tractor_frame << " vs " << implement_frame;
  }
  // The lift rod's end meets the lower link at its attachment point (0.40 m from the pivot).
  const auto rod = origin(tf, "lower_link_left", "lift_rod_left_end", t1);
  EXPECT_NEAR(rod.x, -0.40, 1e-3);
  EXPECT_NEAR(rod.z, 0.0, 1e-3);
  for (const char* j : {"rockshaft_joint", "lower_link_left_joint", "top_link_joint", "rear_wheel_left_joint"})
    EXPECT_TRUE(joints.count(j)) << j;
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_tractor_hitch_node");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
