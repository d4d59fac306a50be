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
};

// Mesh file names may be package://<package>/..., file://..., absolute, or relative to the URDF's
// folder; package://<package_name>/ resolves to package_root. Throws dem::ConfigError naming the
// file for a malformed URDF, a missing mesh, or an unsupported geometry.
std::vector<LinkCollision> load_urdf_collisions(const std::string& urdf_path, const std::string& package_name,
                                                const std::string& package_root, int cylinder_segments = 48);

}  // namespace tillage::machine
