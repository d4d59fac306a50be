// Triangle meshes for tools: STL (binary and ASCII) in, welded vertices (STL repeats them) so that
// edges and vertices shared by triangles are one feature each - the contact code relies on it to
// count a sphere touching a shared edge once.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "dem/types.h"

namespace tillage::dem {

struct TriangleMesh {
  // A tool lives within a field's reach of the origin; farther vertices are refused (m).
  static constexpr double kMaxCoordinate = 1e6;
  std::vector<Vec3> vertices;
  std::vector<std::array<uint32_t, 3>> triangles;
  // Derived by finalize(): unit normals, and for every triangle the ids of its three edges.
  std::vector<Vec3> normals;
  std::vector<std::array<uint32_t, 3>> triangle_edges;   // edge k joins corners k and (k+1) % 3
  std::vector<std::array<uint32_t, 2>> edges;            // vertex pairs (lower id first)
  std::vector<std::vector<uint32_t>> edge_triangles;     // triangles sharing each edge
  std::vector<std::vector<uint32_t>> vertex_triangles;

  size_t size() const { return triangles.size(); }
  // Welds vertices closer than weld_tolerance (m), drops degenerate triangles and builds the
  // adjacency. Throws ConfigError for an empty mesh or a vertex not finite or beyond kMaxCoordinate.
  void finalize(double weld_tolerance = 1e-9);
  Vec3 lower() const;
  Vec3 upper() const;
  double area() const;
  // Volume, centroid and inertia about the centroid of the closed mesh at unit density (m^3, m, m^5).
  void mass_properties(double& volume, Vec3& centroid, Mat3& inertia) const;
  void transform(const Eigen::Isometry3d& t);
  void append(const TriangleMesh& other);
};

TriangleMesh load_stl(const std::string& path);   // binary or ASCII, detected from the content
void save_stl_binary(const TriangleMesh& m, const std::string& path, const std::string& header = "tillage_sim");
void save_stl_ascii(const TriangleMesh& m, const std::string& path, const std::string& name = "tillage_sim");

// Meshes of the analytic primitives (tests and simple tools).
TriangleMesh make_rectangle(double length_x, double width_y, int nx = 1, int ny = 1);  // in z = 0, normal +z
TriangleMesh make_box(const Vec3& size);
TriangleMesh make_cylinder(double radius, double length, int segments);  // axis y, centred, closed
// Concave disc (spherical cap) of diameter d, concavity depth h, thickness t: axis y, the convex
// side towards -y, rim at y = 0.
TriangleMesh make_spherical_cap_disc(double diameter, double concavity, double thickness, int segments, int rings);

}  // namespace tillage::dem
