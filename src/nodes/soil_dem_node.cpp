// soil_dem_node: owns /clock and advances the DEM core in lockstep control ticks of simulated
// time. It only reads parameters, calls the core, and converts results to messages.
//   ~scenario (path)  ~profile  ~out (dir)  ~bed_cache (dir, "" = none)
//   ~control_period (s; 0 = the scenario's run.control_period, which tillage_run uses too)
//   ~follow_tf (bool, tillage scenes): take the implement pose from TF (tractor_hitch_node) at every
//     tick, waiting for it; false: the core's own hitch kinematics  ~tf_timeout (wall s)
//   ~cloud_period (s of simulated time between soil/particles clouds; 0 = none)
// Publishes /clock (machine time: 0 when the pass starts), ~metrics (latched, at the end),
// ~wrench/<link> (soil on each tool link, link frame), implement/draft (total, map axes),
// implement/joint_states (passive joints, and those of the repeats a periodic bin stands for),
// soil/particles (PointCloud2 in map).
#include <geometry_msgs/WrenchStamped.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/transform_listener.h>

#include <map>

#include "nodes/ros_conversions.h"
#include "scene/runner.h"

namespace {

using tillage::nodes::to_ros_time;

struct Publishers {
  ros::Publisher clock, metrics, draft, joints, cloud;
  std::map<std::string, ros::Publisher> wrench;
};

void publish_tools(Publishers& pub, const tillage::scene::ScenarioRunner& run, double sim_t,
                   const ros::Time& stamp) {
  const auto* pass = run.pass();
  const tillage::dem::ToolSet& tools = *run.simulation().tools();
  tillage::dem::Vec3 total = tillage::dem::Vec3::Zero(), total_torque = tillage::dem::Vec3::Zero();
  sensor_msgs::JointState js;
  js.header.stamp = stamp;
  for (size_t i = 0; i < tools.size(); ++i) {
    const tillage::dem::ToolLink& l = tools.link(i);
    const tillage::dem::LinkLoads& ld = l.loads();
    total += ld.force;
    total_torque += ld.torque;
    auto it = pub.wrench.find(l.name());
    const Eigen::Matrix3d r = l.pose(sim_t).transform.linear().transpose();  // world -> link axes
    it->second.publish(tillage::nodes::to_wrench(r * ld.force, r * ld.torque, l.name(), stamp));
    if (l.spec().joint == tillage::dem::JointKind::passive) {
      js.name.push_back(pass->joint_of_link()[i]);
      js.position.push_back(l.angle());
      js.velocity.push_back(l.angular_speed());
    }
  }
  for (const auto& r : pass->repeat_joints()) {
    js.name.push_back(r.joint);
    js.position.push_back(tools.link(r.link).angle());
    js.velocity.push_back(tools.link(r.link).angular_speed());
  }
  pub.draft.publish(tillage::nodes::to_wrench(total, total_torque, "map", stamp));
  if (!js.name.empty()) pub.joints.publish(js);
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "soil_dem_node");
  ros::NodeHandle nh, pnh("~");
  std::string scenario_path, profile, out, bed_cache;
  double control_period = 0.0, tf_timeout = 30.0, cloud_period = 0.0;
  bool follow_tf = true;
  if (!pnh.getParam("scenario", scenario_path)) {
    ROS_FATAL("soil_dem_node: parameter ~scenario (path of the scenario YAML) is required");
    return 2;
  }
  pnh.param<std::string>("profile", profile, "");
  pnh.param<std::string>("out", out, "results/ros_run");
  pnh.param<std::string>("bed_cache", bed_cache, "");
  pnh.param("control_period", control_period, 0.0);
  pnh.param("follow_tf", follow_tf, true);
  pnh.param("tf_timeout", tf_timeout, 30.0);
  pnh.param("cloud_period", cloud_period, 0.0);
  if (!(control_period >= 0.0) || !(tf_timeout > 0.0) || !(cloud_period >= 0.0)) {
    ROS_FATAL("soil_dem_node: ~control_period (%g) and ~cloud_period (%g) must be >= 0, ~tf_timeout (%g) > 0",
              control_period, cloud_period, tf_timeout);
    return 2;
  }
  Publishers pub;
  pub.clock = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
  pub.metrics = pnh.advertise<diagnostic_msgs::DiagnosticArray>("metrics", 1, true);
  pub.draft = nh.advertise<geometry_msgs::WrenchStamped>("implement/draft", 10);
  pub.joints = nh.advertise<sensor_msgs::JointState>("implement/joint_states", 10);
  pub.cloud = nh.advertise<sensor_msgs::PointCloud2>("soil/particles", 2);
  tf2_ros::Buffer tf(ros::Duration(60.0));
  tf2_ros::TransformListener listener(tf);
  try {
    tillage::scene::ScenarioRunner runner(tillage::scene::load_scenario(scenario_path, profile), bed_cache);
    const bool tillage = runner.scenario().kind == "tillage";
    if (control_period == 0.0) control_period = runner.scenario().run.control_period;
    if (control_period != runner.scenario().run.control_period)
      ROS_WARN("soil_dem_node: ~control_period %g s differs from the scenario's run.control_period %g s: the metrics will "
               "not match tillage_run's", control_period, runner.scenario().run.control_period);
    const bool from_tf = tillage && follow_tf;
    // The two TF hops are looked up separately: a direct parent-child lookup at the newest stamp
    // hands back the published numbers unchanged, so the DEM sees the very poses tillage_run
    // samples from the same kinematics.
    const auto hop = [&](const char* parent, const char* child, const ros::Time& stamp) {
      return tf2::transformToEigen(tf.lookupTransform(parent, child, stamp));
    };
    const auto wait_pose = [&](const ros::Time& stamp) -> tillage::machine::HitchPose {
      const ros::WallTime give_up = ros::WallTime::now() + ros::WallDuration(tf_timeout);
      while (ros::ok() && !(tf.canTransform("map", "base_link", stamp) && tf.canTransform("base_link", "implement_hitch", stamp))) {
        if (ros::WallTime::now() > give_up)
          throw std::runtime_error("no map -> base_link -> implement_hitch transform for t = " + std::to_string(stamp.toSec()) +
                                   " s within " + std::to_string(tf_timeout) + " s: is tractor_hitch_node running?");
        ros::WallDuration(0.001).sleep();
      }
      return {hop("map", "base_link", stamp), hop("base_link", "implement_hitch", stamp)};
    };
    rosgraph_msgs::Clock clock;
    clock.clock = to_ros_time(0.0);
    if (from_tf) {
      // tractor_hitch_node answers its first /clock with the pose at time 0 and every later one
      // with the pose one tick ahead. Time 0 can only be asked for as "the newest", so the stamp
      // is checked; /clock is repeated only while no pose has come at all (a late subscriber).
      runner.use_external_hitch([&]() {
        const ros::WallTime give_up = ros::WallTime::now() + ros::WallDuration(tf_timeout);
        ros::WallTime resend = ros::WallTime::now();
        while (ros::ok() && !tf.canTransform("map", "implement_hitch", ros::Time(0))) {
          if (ros::WallTime::now() >= resend) {
            pub.clock.publish(clock);
            resend += ros::WallDuration(2.0);
          }
          if (ros::WallTime::now() > give_up) throw std::runtime_error("no implement pose from TF: is tractor_hitch_node running?");
          ros::WallDuration(0.001).sleep();
        }
        const auto base = tf.lookupTransform("map", "base_link", ros::Time(0));
        const auto hitch = tf.lookupTransform("base_link", "implement_hitch", ros::Time(0));
        if (!base.header.stamp.isZero() || !hitch.header.stamp.isZero())
          throw std::runtime_error("the first implement pose on TF is not for t = 0 (is a second tractor node publishing?)");
        return tillage::machine::HitchPose{tf2::transformToEigen(base), tf2::transformToEigen(hitch)};
      });
    }
    runner.prepare();
    const double t0 = runner.start_time();
    ROS_INFO("soil_dem_node: %s (profile %s), %zu particles, dt %g s%s", runner.scenario().name.c_str(),
             runner.scenario().profile.c_str(), runner.simulation().particles().size(), runner.simulation().dt(),
             from_tf ? ", implement pose from TF" : "");
    if (tillage) {
      // Advertised before the first tick and given a moment, so subscribers get every wrench.
      const tillage::dem::ToolSet& tools = *runner.simulation().tools();
      for (size_t i = 0; i < tools.size(); ++i)
        pub.wrench.emplace(tools.link(i).name(), pnh.advertise<geometry_msgs::WrenchStamped>("wrench/" + tools.link(i).name(), 100));
      ros::WallDuration(0.5).sleep();
    }
    pub.clock.publish(clock);
    const Eigen::Isometry3d world_from_map = tillage ? runner.pass()->world_from_map() : Eigen::Isometry3d::Identity();
    // Tick k is at k x control_period in whole nanoseconds, as tractor_hitch_node counts them
    // (ros::Duration arithmetic) and as the core samples its own kinematics.
    const int64_t period_ns = tillage::machine::period_nanoseconds(control_period);
    if (ros::Duration(control_period).toNSec() != period_ns) throw std::logic_error("tick arithmetic differs from ros::Duration");
    double next_cloud = 0.0;
    for (int64_t k = 1; ros::ok(); ++k) {
      const double machine_t = tillage::machine::tick_seconds(k, period_ns);
      ros::Time stamp;
      stamp.fromNSec(static_cast<uint64_t>(k * period_ns));
      if (from_tf) runner.add_hitch_pose(machine_t, wait_pose(stamp));
      const bool more = runner.advance_to(t0 + machine_t);
      clock.clock = more ? stamp : to_ros_time(runner.time() - t0);
      if (tillage) publish_tools(pub, runner, runner.time(), clock.clock);
      if (cloud_period > 0 && machine_t >= next_cloud - 1e-12) {
        pub.cloud.publish(tillage::nodes::to_cloud(runner.simulation(), world_from_map.inverse(), "map", clock.clock));
        next_cloud += cloud_period;
      }
      pub.clock.publish(clock);
      ros::spinOnce();
      if (!more) break;
    }
    const auto metrics = runner.metrics();
    tillage::scene::write_run_outputs(out, runner, metrics);
    pub.metrics.publish(tillage::nodes::to_diagnostics(runner.scenario().name, metrics, runner.active_modules(), clock.clock));
    ROS_INFO("soil_dem_node: finished at t = %g s; outputs in %s", clock.clock.toSec(), out.c_str());
    // Stay up briefly so latched metrics reach late subscribers, then exit on our own.
    ros::WallDuration(1.0).sleep();
    ros::spinOnce();
  } catch (const tillage::dem::ConfigError& e) {
    ROS_FATAL("soil_dem_node: configuration error: %s", e.what());
    return 3;
  } catch (const std::exception& e) {
    ROS_FATAL("soil_dem_node: %s", e.what());
    return 1;
  }
  return 0;
}
