// Collision geometry of an implement's URDF as DEM tool meshes: every link's <collision>
// elements (mesh files, boxes, cylinders, spheres), placed by their origins in the link frame.
#pragma once

#include <string>
#include <vector>

#include "dem/mesh.h"

namespace tillage::machine {

struct LinkCollision {
  std::string link;
  dem::TriangleMesh mesh;  // link frame, metres
  // Where the link sits with every joint at 0, in the root link's frame, and how it moves: its
  // parent joint's type ("fixed", "continuous", "revolute"), axis (link frame, through its origin)
  // and the link's moment of inertia about that axis (kg m^2, 0 without an <inertial>).
  Eigen::Isometry3d pose_in_root = Eigen::Isometry3d::Identity();
  std::string joint = "fixed";
  std::string joint_name;
  dem::Vec3 axis = dem::Vec3::UnitY();
  double axis_inertia = 0.0;
};

// Links whose chain to the root holds a moving joint other than their own parent joint are
// refused (a rotor on a rotor is not a tool we model).
// Mesh file names may be package://<package>/..., file://..., absolute, or relative to the URDF's
// folder; package://<package_name>/ resolves to package_root. Throws dem::ConfigError naming the
// file for a malformed URDF, a missing mesh, or an unsupported geometry.
std::vector<LinkCollision> load_urdf_collisions(const std::string& urdf_path, const std::string& package_name,
                                                const std::string& package_root, int cylinder_segments = 48);

}  // namespace tillage::machine
