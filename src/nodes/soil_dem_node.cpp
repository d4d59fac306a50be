// soil_dem_node: owns /clock and advances the DEM core in lockstep control ticks of simulated
// time. It only reads parameters, calls the core, and converts results to messages.
//   ~scenario (string, path)  ~profile (string)  ~out (string, dir)  ~control_period (s)
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>

#include "nodes/ros_conversions.h"
#include "scene/runner.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "soil_dem_node");
  ros::NodeHandle nh, pnh("~");
  std::string scenario_path, profile, out;
  double control_period = 0.01;
  if (!pnh.getParam("scenario", scenario_path)) {
    ROS_FATAL("soil_dem_node: parameter ~scenario (path of the scenario YAML) is required");
    return 2;
  }
  pnh.param<std::string>("profile", profile, "");
  pnh.param<std::string>("out", out, "results/ros_run");
  pnh.param("control_period", control_period, 0.01);
  if (!(control_period > 0.0)) {
    ROS_FATAL("soil_dem_node: ~control_period = %g must be > 0 s", control_period);
    return 2;
  }
  ros::Publisher clock_pub = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
  ros::Publisher metrics_pub = pnh.advertise<diagnostic_msgs::DiagnosticArray>("metrics", 1, true);
  try {
    tillage::scene::ScenarioRunner runner(tillage::scene::load_scenario(scenario_path, profile));
    runner.prepare();
    ROS_INFO("soil_dem_node: %s (profile %s), %zu particles, dt %g s", runner.scenario().name.c_str(),
             runner.scenario().profile.c_str(), runner.simulation().particles().size(), runner.simulation().dt());
    rosgraph_msgs::Clock clock;
    clock.clock = tillage::nodes::to_ros_time(0.0);
    clock_pub.publish(clock);
    double tick = 0.0;
    while (ros::ok()) {
      tick += control_period;
      const bool more = runner.advance_to(tick);
      clock.clock = tillage::nodes::to_ros_time(runner.time());
      clock_pub.publish(clock);
      ros::spinOnce();
      if (!more) break;
    }
    const auto metrics = runner.metrics();
    tillage::scene::write_run_outputs(out, runner, metrics);
    metrics_pub.publish(tillage::nodes::to_diagnostics(runner.scenario().name, metrics,
                                                       runner.active_modules(), clock.clock));
    ROS_INFO("soil_dem_node: finished at t = %g s; outputs in %s", runner.time(), out.c_str());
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
