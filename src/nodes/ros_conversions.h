// Conversions between core types and ROS messages; the only place the two meet.
#pragma once

#include <diagnostic_msgs/DiagnosticArray.h>
#include <ros/time.h>

#include <string>
#include <vector>

#include "scene/runner.h"

namespace tillage::nodes {

ros::Time to_ros_time(double seconds);
diagnostic_msgs::DiagnosticArray to_diagnostics(const std::string& name, const std::vector<scene::Metric>& metrics,
                                                const std::vector<std::string>& modules, const ros::Time& stamp);

}  // namespace tillage::nodes
