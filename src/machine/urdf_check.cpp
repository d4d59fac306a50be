#include "machine/urdf_check.h"

#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Dense>
#include <cmath>
#include <fstream>
#include <sstream>

#include "dem/types.h"

namespace tillage::machine {

using dem::ConfigError;

const std::vector<std::string>& implement_frames() {
  static const std::vector<std::string> f{"implement_hitch", "implement_lower_pin_left", "implement_lower_pin_right",
                                          "implement_top_pin", "depth_reference"};
  return f;
}

namespace {
urdf::ModelInterfaceSharedPtr parse(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError("cannot open URDF '" + path + "'");
  std::stringstream text;
  text << in.rdbuf();
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(text.str());
  } catch (const std::exception& e) {
    throw ConfigError("URDF '" + path + "' is malformed: " + e.what());
  }
  // urdfdom prints its reason to the console and returns null (two roots, a dangling joint, ...).
  if (!model) throw ConfigError("URDF '" + path + "' is malformed or not a tree with one root (see urdfdom's message)");
  return model;
}
}  // namespace

Eigen::Isometry3d link_pose_at_zero(const std::string& path, const std::string& name) {
  const auto model = parse(path);
  auto link = model->getLink(name);
  if (!link) throw ConfigError("URDF '" + path + "' has no link '" + name + "'");
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  while (link->parent_joint) {
    const auto& o = link->parent_joint->parent_to_joint_origin_transform;
    Eigen::Isometry3d j = Eigen::Isometry3d::Identity();
    j.translation() = Eigen::Vector3d(o.position.x, o.position.y, o.position.z);
    j.linear() = Eigen::Quaterniond(o.rotation.w, o.rotation.x, o.rotation.y, o.rotation.z).toRotationMatrix();
    t = j * t;
    link = link->getParent();
  }
  return t;
}

UrdfSummary check_urdf(const std::string& path, bool implement) {
  const auto model = parse(path);
  UrdfSummary s;
  s.name = model->getName();
  s.root = model->getRoot()->name;
  for (const auto& [name, link] : model->links_) {
    s.links.push_back(name);
    if (!link->inertial) continue;
    const auto& i = *link->inertial;
    if (!(i.mass > 0) || !std::isfinite(i.mass))
      throw ConfigError("URDF '" + path + "': link '" + name + "' has mass " + std::to_string(i.mass) + " (must be > 0)");
    Eigen::Matrix3d t;
    t << i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz;
    const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(t).eigenvalues();
    if (!(ev.minCoeff() > 0))
      throw ConfigError("URDF '" + path + "': link '" + name + "' has an inertia tensor that is not positive definite");
    s.total_mass += i.mass;
  }
  for (const auto& [name, joint] : model->joints_) {
    static const std::map<int, std::string> types{{urdf::Joint::FIXED, "fixed"},         {urdf::Joint::CONTINUOUS, "continuous"},
                                                  {urdf::Joint::REVOLUTE, "revolute"},   {urdf::Joint::PRISMATIC, "prismatic"},
                                                  {urdf::Joint::FLOATING, "floating"},   {urdf::Joint::PLANAR, "planar"}};
    const auto t = types.find(joint->type);
    s.joint_types[name] = t == types.end() ? "unknown" : t->second;
    if (joint->type == urdf::Joint::FIXED) continue;
    const auto& a = joint->axis;
    const double n = std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z);
    if (!(std::fabs(n - 1.0) < 1e-6))
      throw ConfigError("URDF '" + path + "': joint '" + name + "' axis has length " + std::to_string(n) + " (must be 1)");
  }
  if (implement) {
    if (s.root != "implement_hitch")
      throw ConfigError("URDF '" + path + "': an implement's root link must be 'implement_hitch', not '" + s.root + "'");
    for (const auto& f : implement_frames())
      if (!model->getLink(f)) throw ConfigError("URDF '" + path + "': implement frame '" + f + "' is missing");
  }
  return s;
}

}  // namespace tillage::machine
