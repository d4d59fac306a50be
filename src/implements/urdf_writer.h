// A small URDF document model written with fixed number formatting, so the same parameters
// always give the same bytes (the committed files are checked by regenerating them).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "implements/shapes.h"

namespace tillage::implements {

struct UrdfLink {
  std::string name;
  std::vector<std::string> meshes;        // package:// names, used for visual and collision
  std::optional<MassProperties> inertial;  // frames without mass have none
};

struct UrdfJoint {
  std::string name, type;  // fixed, continuous, revolute
  std::string parent, child;
  Vec3 xyz = Vec3::Zero(), rpy = Vec3::Zero();
  Vec3 axis = Vec3::UnitY();
  double lower = 0.0, upper = 0.0;  // revolute only (rad)
  double effort = 1e4, velocity = 50.0;
};

UrdfJoint make_joint(const std::string& name, const std::string& type, const std::string& parent, const std::string& child,
                     const Vec3& xyz, const Vec3& rpy = Vec3::Zero(), const Vec3& axis = Vec3::UnitY());

struct UrdfRobot {
  std::string name;
  std::vector<std::string> comment_lines;  // provenance: generator and parameters
  std::vector<UrdfLink> links;
  std::vector<UrdfJoint> joints;
  std::string to_xml() const;
  const UrdfLink* link(const std::string& name) const;
};

std::string format_number(double v);  // fixed 6 decimals, no "-0.000000"

}  // namespace tillage::implements
