// Checks a robot description the way our nodes rely on it: urdfdom parses it, it has one root,
// every moving joint has a unit axis, every link with mass has a positive mass and a positive
// definite inertia, and an implement has the hitch frames tractor_hitch_node attaches it by.
#pragma once

#include <Eigen/Geometry>
#include <map>
#include <string>
#include <vector>

namespace tillage::machine {

struct UrdfSummary {
  std::string name, root;
  std::vector<std::string> links;
  std::map<std::string, std::string> joint_types;  // joint name -> fixed, continuous, revolute, ...
  double total_mass = 0.0;
};

// The frames an implement must have: its root and the three hitch points, and the depth reference.
const std::vector<std::string>& implement_frames();

// Throws dem::ConfigError naming the file and what is wrong.
UrdfSummary check_urdf(const std::string& path, bool implement);

// Pose of `link` in the root link's frame with every joint at 0 (composes the joint origins).
Eigen::Isometry3d link_pose_at_zero(const std::string& path, const std::string& link);

}  // namespace tillage::machine
