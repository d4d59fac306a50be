#include "implements/shapes.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace tillage::implements {

using dem::ConfigError;

namespace {
// Generators give corners in whatever order is natural; closed solids are turned outward here.
void orient_outward(TriangleMesh& m) {
  double volume = 0.0;
  Vec3 c;
  Mat3 i;
  m.mass_properties(volume, c, i);
  if (volume >= 0) return;
  for (auto& t : m.triangles) std::swap(t[1], t[2]);
  m.finalize();
}
}  // namespace

TriangleMesh grid_surface(const std::function<Vec3(double, double)>& f, int nu, int nv) {
  if (nu < 1 || nv < 1) throw ConfigError("grid_surface: at least one quad in each direction");
  TriangleMesh m;
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i) m.vertices.push_back(f(double(i) / nu, double(j) / nv));
  const auto id = [nu](int i, int j) { return static_cast<uint32_t>(j * (nu + 1) + i); };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  m.finalize();
  return m;
}

TriangleMesh thick_band(const std::vector<Vec3>& a, const std::vector<Vec3>& b, const Vec3& off) {
  if (a.size() != b.size() || a.size() < 2) throw ConfigError("thick_band: two polylines of equal length >= 2");
  const uint32_t n = static_cast<uint32_t>(a.size());
  TriangleMesh m;
  for (const auto* side : {&a, &b})
    for (const Vec3& p : *side) m.vertices.push_back(p);
  for (const auto* side : {&a, &b})
    for (const Vec3& p : *side) m.vertices.push_back(p + off);
  // ids: a 0..n-1, b n..2n-1, a' 2n.., b' 3n..
  const auto quad = [&m](uint32_t p, uint32_t q, uint32_t r, uint32_t s) {
    m.triangles.push_back({p, q, r});
    m.triangles.push_back({p, r, s});
  };
  for (uint32_t k = 0; k + 1 < n; ++k) {
    quad(k, k + 1, n + k + 1, n + k);                       // front face
    quad(2 * n + k, 3 * n + k, 3 * n + k + 1, 2 * n + k + 1);  // back face
    quad(k, 2 * n + k, 2 * n + k + 1, k + 1);               // edge along a
    quad(n + k, n + k + 1, 3 * n + k + 1, 3 * n + k);       // edge along b
  }
  quad(0, n, 3 * n, 2 * n);                                 // end caps
  quad(n - 1, 2 * n + n - 1, 3 * n + n - 1, n + n - 1);
  m.finalize();
  orient_outward(m);
  return m;
}

TriangleMesh hexahedron(const std::vector<Vec3>& bottom, const std::vector<Vec3>& top) {
  if (bottom.size() != 4 || top.size() != 4) throw ConfigError("hexahedron: four corners at each end");
  TriangleMesh m;
  for (const Vec3& p : bottom) m.vertices.push_back(p);
  for (const Vec3& p : top) m.vertices.push_back(p);
  const auto quad = [&m](uint32_t p, uint32_t q, uint32_t r, uint32_t s) {
    m.triangles.push_back({p, q, r});
    m.triangles.push_back({p, r, s});
  };
  quad(0, 3, 2, 1);
  quad(4, 5, 6, 7);
  for (uint32_t k = 0; k < 4; ++k) quad(k, (k + 1) % 4, 4 + (k + 1) % 4, 4 + k);
  m.finalize();
  orient_outward(m);
  return m;
}

TriangleMesh box_at(const Vec3& size, const Eigen::Isometry3d& pose) {
  TriangleMesh m = dem::make_box(size);
  m.transform(pose);
  return m;
}

TriangleMesh cylinder_at(double radius, double length, int segments, const Eigen::Isometry3d& pose) {
  TriangleMesh m = dem::make_cylinder(radius, length, segments);
  m.transform(pose);
  return m;
}

MassProperties& MassProperties::operator+=(const MassProperties& o) {
  const double total = mass + o.mass;
  if (total <= 0) return *this;
  const Vec3 c = (mass * centre + o.mass * o.centre) / total;
  const auto shift = [](double m, const Vec3& d) { return m * (d.squaredNorm() * Mat3::Identity() - d * d.transpose()); };
  inertia = inertia + shift(mass, centre - c) + o.inertia + shift(o.mass, o.centre - c);
  mass = total;
  centre = c;
  return *this;
}

MassProperties solid_mass(const TriangleMesh& closed, double density) {
  MassProperties p;
  double volume = 0.0;
  closed.mass_properties(volume, p.centre, p.inertia);
  if (!(volume > 0)) throw ConfigError("solid_mass: the mesh is not a closed outward-facing solid");
  p.mass = density * volume;
  p.inertia *= density;
  return p;
}

MassProperties shell_mass(const TriangleMesh& sheet, double thickness, double density) {
  MassProperties p;
  Vec3 first = Vec3::Zero();
  Mat3 second = Mat3::Zero();
  for (const auto& t : sheet.triangles) {
    const Vec3 &a = sheet.vertices[t[0]], &b = sheet.vertices[t[1]], &c = sheet.vertices[t[2]];
    const double m = density * thickness * 0.5 * (b - a).cross(c - a).norm();
    for (const Vec3& q : {Vec3(0.5 * (a + b)), Vec3(0.5 * (b + c)), Vec3(0.5 * (c + a))}) {
      first += m / 3 * q;
      second += m / 3 * q * q.transpose();
    }
    p.mass += m;
  }
  if (!(p.mass > 0)) throw ConfigError("shell_mass: empty sheet");
  p.centre = first / p.mass;
  const Mat3 cov = second - p.mass * p.centre * p.centre.transpose();
  p.inertia = cov.trace() * Mat3::Identity() - cov;
  return p;
}

Eigen::Isometry3d pose_xyz_rpy(const Vec3& xyz, const Vec3& rpy) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = xyz;
  t.linear() = (Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
                Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()))
                   .toRotationMatrix();
  return t;
}

Vec3 rpy_of(const Mat3& r) {
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  return Vec3(std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0)));
}

std::vector<std::vector<uint32_t>> connected_vertex_sets(const TriangleMesh& m) {
  std::vector<uint32_t> parent(m.vertices.size());
  std::iota(parent.begin(), parent.end(), 0u);
  const std::function<uint32_t(uint32_t)> root = [&](uint32_t v) { return parent[v] == v ? v : parent[v] = root(parent[v]); };
  for (const auto& t : m.triangles) {
    parent[root(t[1])] = root(t[0]);
    parent[root(t[2])] = root(t[0]);
  }
  std::vector<std::vector<uint32_t>> sets;
  std::vector<int> index(m.vertices.size(), -1);
  for (uint32_t v = 0; v < m.vertices.size(); ++v) {
    const uint32_t r = root(v);
    if (index[r] < 0) {
      index[r] = static_cast<int>(sets.size());
      sets.emplace_back();
    }
    sets[index[r]].push_back(v);
  }
  return sets;
}

}  // namespace tillage::implements
