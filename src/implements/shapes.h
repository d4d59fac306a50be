// Mesh building blocks for the implement generators and the rigid-body properties the URDFs
// carry. Sheets (share, mouldboard) are open surfaces: the DEM contact is two-sided, and their
// mass is that of a steel plate of the given thickness.
#pragma once

#include <functional>
#include <vector>

#include "dem/mesh.h"

namespace tillage::implements {

using dem::Mat3;
using dem::TriangleMesh;
using dem::Vec3;

// Open sheet through f(u, v), u and v in [0, 1], nu x nv quads.
TriangleMesh grid_surface(const std::function<Vec3(double, double)>& f, int nu, int nv);
// Closed plate: the band between the polylines `a` and `b` (same length, in one surface) and the
// same band moved by `thickness_offset`, with the four side walls.
TriangleMesh thick_band(const std::vector<Vec3>& a, const std::vector<Vec3>& b, const Vec3& thickness_offset);
// Closed prism over a convex quadrilateral section (corners counter-clockwise seen from +axis)
// between `bottom` and `top` corner sets (each four points).
TriangleMesh hexahedron(const std::vector<Vec3>& bottom, const std::vector<Vec3>& top);
TriangleMesh box_at(const Vec3& size, const Eigen::Isometry3d& pose);
TriangleMesh cylinder_at(double radius, double length, int segments, const Eigen::Isometry3d& pose);  // axis: pose's y

struct MassProperties {
  double mass = 0.0;
  Vec3 centre = Vec3::Zero();
  Mat3 inertia = Mat3::Zero();  // about `centre`, link axes
  MassProperties& operator+=(const MassProperties& o);
};
MassProperties solid_mass(const TriangleMesh& closed, double density);
// Plate of `thickness` on every triangle (exact second moments: a uniform triangle equals three
// equal point masses at its edge midpoints).
MassProperties shell_mass(const TriangleMesh& sheet, double thickness, double density);

// Isometry from a translation and roll-pitch-yaw (URDF convention: R = Rz(yaw) Ry(pitch) Rx(roll)).
Eigen::Isometry3d pose_xyz_rpy(const Vec3& xyz, const Vec3& rpy);
Vec3 rpy_of(const Mat3& r);

// Connected pieces of a mesh (triangles sharing a vertex), each as a list of vertex ids.
std::vector<std::vector<uint32_t>> connected_vertex_sets(const TriangleMesh& m);

}  // namespace tillage::implements
