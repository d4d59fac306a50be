#include "nodes/ros_conversions.h"

#include <tf2_eigen/tf2_eigen.h>

#include <cmath>
#include <sstream>

namespace tillage::nodes {

ros::Time to_ros_time(double seconds) {
  const double whole = std::floor(seconds);
  ros::Time t;
  t.sec = static_cast<uint32_t>(whole);
  t.nsec = static_cast<uint32_t>(std::llround((seconds - whole) * 1e9));
  if (t.nsec >= 1000000000u) {
    t.sec += 1;
    t.nsec -= 1000000000u;
  }
  return t;
}

geometry_msgs::TransformStamped to_transform(const Eigen::Isometry3d& t, const std::string& parent,
                                             const std::string& child, const ros::Time& stamp) {
  geometry_msgs::TransformStamped m = tf2::eigenToTransform(t);
  m.header.stamp = stamp;
  m.header.frame_id = parent;
  m.child_frame_id = child;
  return m;
}

sensor_msgs::JointState to_joint_state(const machine::JointSample& j, const ros::Time& stamp) {
  sensor_msgs::JointState m;
  m.header.stamp = stamp;
  m.name = j.names;
  m.position = j.positions;
  m.velocity = j.velocities;
  return m;
}

diagnostic_msgs::DiagnosticArray to_diagnostics(const std::string& name, const std::vector<scene::Metric>& metrics,
                                                const std::vector<std::string>& modules, const ros::Time& stamp) {
  diagnostic_msgs::DiagnosticArray a;
  a.header.stamp = stamp;
  diagnostic_msgs::DiagnosticStatus s;
  s.name = name;
  s.level = diagnostic_msgs::DiagnosticStatus::OK;
  s.message = "run finished";
  for (const auto& m : metrics) {
    diagnostic_msgs::KeyValue kv;
    kv.key = m.key;
    std::ostringstream v;
    v.precision(17);
    v << m.value;
    kv.value = v.str();
    s.values.push_back(kv);
  }
  std::string mods;
  for (const auto& m : modules) mods += (mods.empty() ? "" : ";") + m;
  diagnostic_msgs::KeyValue kv;
  kv.key = "active_modules";
  kv.value = mods;
  s.values.push_back(kv);
  a.status.push_back(s);
  return a;
}

}  // namespace tillage::nodes
