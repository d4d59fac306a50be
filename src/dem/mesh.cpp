#include "dem/mesh.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <unordered_map>

#include "dem/binary_io.h"

namespace tillage::dem {

void TriangleMesh::finalize(double tol) {
  if (triangles.empty()) throw ConfigError("mesh has no triangles");
  // Weld: snap to a grid of the tolerance and merge equal keys (neighbouring cells checked too).
  std::vector<uint32_t> remap(vertices.size());
  std::vector<Vec3> welded;
  std::map<std::array<long long, 3>, uint32_t> index;
  const double inv = 1.0 / std::max(tol, 1e-12);  // with kMaxCoordinate, keys stay below 1e18
  for (size_t v = 0; v < vertices.size(); ++v) {
    // The welding grid keys are integers: a coordinate beyond kMaxCoordinate (or NaN) has no key.
    for (int k = 0; k < 3; ++k)
      if (!(std::fabs(vertices[v][k]) <= kMaxCoordinate)) {
        std::ostringstream m;
        m << "mesh vertex " << v << ": coordinate " << vertices[v][k] << " m is not finite or beyond +-" << kMaxCoordinate << " m";
        throw ConfigError(m.str());
      }
    const std::array<long long, 3> key{std::llround(vertices[v].x() * inv), std::llround(vertices[v].y() * inv),
                                       std::llround(vertices[v].z() * inv)};
    uint32_t found = UINT32_MAX;
    for (int dx = -1; dx <= 1 && found == UINT32_MAX; ++dx)
      for (int dy = -1; dy <= 1 && found == UINT32_MAX; ++dy)
        for (int dz = -1; dz <= 1 && found == UINT32_MAX; ++dz) {
          auto it = index.find({key[0] + dx, key[1] + dy, key[2] + dz});
          if (it != index.end() && (welded[it->second] - vertices[v]).norm() <= tol) found = it->second;
        }
    if (found == UINT32_MAX) {
      found = static_cast<uint32_t>(welded.size());
      welded.push_back(vertices[v]);
      index[key] = found;
    }
    remap[v] = found;
  }
  vertices.swap(welded);
  std::vector<std::array<uint32_t, 3>> kept;
  for (auto t : triangles) {
    for (auto& c : t) c = remap[c];
    const Vec3 n = (vertices[t[1]] - vertices[t[0]]).cross(vertices[t[2]] - vertices[t[0]]);
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || n.norm() < 1e-30) continue;
    kept.push_back(t);
  }
  if (kept.empty()) throw ConfigError("mesh has only degenerate triangles");
  triangles.swap(kept);
  normals.clear();
  triangle_edges.assign(triangles.size(), {0, 0, 0});
  edges.clear();
  edge_triangles.clear();
  vertex_triangles.assign(vertices.size(), {});
  std::map<std::pair<uint32_t, uint32_t>, uint32_t> edge_id;
  for (uint32_t t = 0; t < triangles.size(); ++t) {
    const auto& tri = triangles[t];
    normals.push_back((vertices[tri[1]] - vertices[tri[0]]).cross(vertices[tri[2]] - vertices[tri[0]]).normalized());
    for (int k = 0; k < 3; ++k) {
      vertex_triangles[tri[k]].push_back(t);
      const uint32_t a = std::min(tri[k], tri[(k + 1) % 3]), b = std::max(tri[k], tri[(k + 1) % 3]);
      auto it = edge_id.find({a, b});
      if (it == edge_id.end()) {
        it = edge_id.emplace(std::make_pair(a, b), static_cast<uint32_t>(edges.size())).first;
        edges.push_back({a, b});
        edge_triangles.emplace_back();
      }
      triangle_edges[t][k] = it->second;
      edge_triangles[it->second].push_back(t);
    }
  }
}

Vec3 TriangleMesh::lower() const {
  Vec3 lo = Vec3::Constant(1e300);
  for (const auto& v : vertices) lo = lo.cwiseMin(v);
  return lo;
}

Vec3 TriangleMesh::upper() const {
  Vec3 hi = Vec3::Constant(-1e300);
  for (const auto& v : vertices) hi = hi.cwiseMax(v);
  return hi;
}

double TriangleMesh::area() const {
  double a = 0.0;
  for (const auto& t : triangles) a += 0.5 * (vertices[t[1]] - vertices[t[0]]).cross(vertices[t[2]] - vertices[t[0]]).norm();
  return a;
}

void TriangleMesh::mass_properties(double& volume, Vec3& centroid, Mat3& inertia) const {
  // Signed tetrahedra from the origin (divergence theorem); exact for a closed, outward mesh.
  volume = 0.0;
  Vec3 first = Vec3::Zero();
  Mat3 second = Mat3::Zero();  // integral of x x^T
  for (const auto& t : triangles) {
    const Vec3 a = vertices[t[0]], b = vertices[t[1]], c = vertices[t[2]];
    const double v = a.dot(b.cross(c)) / 6.0;
    volume += v;
    first += v * (a + b + c) / 4.0;
    // Covariance of a tetrahedron with one vertex at the origin: v/20 (sum xx^T + (sum x)(sum x)^T).
    const Vec3 s = a + b + c;
    second += v / 20.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  if (std::fabs(volume) < 1e-30) throw ConfigError("mass_properties: the mesh encloses no volume (not closed?)");
  centroid = first / volume;
  const Mat3 cov = second - volume * centroid * centroid.transpose();
  inertia = cov.trace() * Mat3::Identity() - cov;
}

void TriangleMesh::transform(const Eigen::Isometry3d& t) {
  for (auto& v : vertices) v = t * v;
  for (auto& n : normals) n = t.linear() * n;
}

void TriangleMesh::append(const TriangleMesh& o) {
  const uint32_t base = static_cast<uint32_t>(vertices.size());
  vertices.insert(vertices.end(), o.vertices.begin(), o.vertices.end());
  for (auto t : o.triangles) triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
}

namespace {
void finalize_named(TriangleMesh& m, double tol, const std::string& path) {
  try {
    m.finalize(tol);
  } catch (const ConfigError& e) {
    throw ConfigError(path + ": " + e.what());
  }
}

TriangleMesh read_ascii(const std::string& text, const std::string& path) {
  TriangleMesh m;
  std::istringstream in(text);
  std::string word;
  std::vector<Vec3> corner;
  while (in >> word) {
    if (word != "vertex") continue;
    Vec3 v;
    if (!(in >> v.x() >> v.y() >> v.z())) throw ConfigError(path + ": malformed ASCII STL vertex");
    corner.push_back(v);
    if (corner.size() == 3) {
      const uint32_t b = static_cast<uint32_t>(m.vertices.size());
      m.vertices.insert(m.vertices.end(), corner.begin(), corner.end());
      m.triangles.push_back({b, b + 1, b + 2});
      corner.clear();
    }
  }
  if (!corner.empty()) throw ConfigError(path + ": ASCII STL ends inside a facet");
  return m;
}
}  // namespace

TriangleMesh load_stl(const std::string& path) {
  const std::string data = read_file_bytes(path, "mesh");
  TriangleMesh m;
  // Binary if the size matches the triangle count; some binary files start with "solid" too.
  if (data.size() >= 84) {
    uint32_t n = 0;
    std::memcpy(&n, data.data() + 80, 4);
    if (data.size() == 84 + 50ull * n) {
      for (uint32_t t = 0; t < n; ++t) {
        const char* rec = data.data() + 84 + 50ull * t;
        for (int k = 0; k < 3; ++k) {
          float xyz[3];
          std::memcpy(xyz, rec + 12 + 12 * k, 12);
          m.vertices.emplace_back(xyz[0], xyz[1], xyz[2]);
        }
        const uint32_t b = 3 * t;
        m.triangles.push_back({b, b + 1, b + 2});
      }
      finalize_named(m, 1e-7, path);  // float coordinates: weld at 0.1 um
      return m;
    }
  }
  if (data.compare(0, 5, "solid") != 0) throw ConfigError(path + ": neither binary STL (size mismatch) nor ASCII STL");
  m = read_ascii(data, path);
  finalize_named(m, 1e-9, path);
  return m;
}

void save_stl_binary(const TriangleMesh& m, const std::string& path, const std::string& header) {
  std::string out(80, '\0');
  std::memcpy(out.data(), header.data(), std::min<size_t>(80, header.size()));
  const uint32_t n = static_cast<uint32_t>(m.triangles.size());
  out.append(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : m.triangles) {
    const Vec3 nn = (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]).normalized();
    float rec[12] = {static_cast<float>(nn.x()), static_cast<float>(nn.y()), static_cast<float>(nn.z())};
    for (int k = 0; k < 3; ++k)
      for (int d = 0; d < 3; ++d) rec[3 + 3 * k + d] = static_cast<float>(m.vertices[t[k]](d));
    out.append(reinterpret_cast<const char*>(rec), 48);
    out.append(2, '\0');
  }
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  if (!f) throw ConfigError("cannot write mesh '" + path + "'");
  f << out;
}

void save_stl_ascii(const TriangleMesh& m, const std::string& path, const std::string& name) {
  std::ofstream f(path, std::ios::trunc);
  if (!f) throw ConfigError("cannot write mesh '" + path + "'");
  f.precision(9);
  f << "solid " << name << "\n";
  for (const auto& t : m.triangles) {
    const Vec3 nn = (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]).normalized();
    f << "  facet normal " << nn.x() << " " << nn.y() << " " << nn.z() << "\n    outer loop\n";
    for (int k = 0; k < 3; ++k)
      f << "      vertex " << m.vertices[t[k]].x() << " " << m.vertices[t[k]].y() << " " << m.vertices[t[k]].z() << "\n";
    f << "    endloop\n  endfacet\n";
  }
  f << "endsolid " << name << "\n";
}

TriangleMesh make_rectangle(double lx, double wy, int nx, int ny) {
  TriangleMesh m;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) m.vertices.emplace_back(-0.5 * lx + lx * i / nx, -0.5 * wy + wy * j / ny, 0.0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const uint32_t a = static_cast<uint32_t>(j * (nx + 1) + i), b = a + 1, c = a + static_cast<uint32_t>(nx + 1), d = c + 1;
      m.triangles.push_back({a, b, d});
      m.triangles.push_back({a, d, c});
    }
  m.finalize();
  return m;
}

TriangleMesh make_box(const Vec3& s) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back((i & 1 ? 0.5 : -0.5) * s.x(), (i & 2 ? 0.5 : -0.5) * s.y(), (i & 4 ? 0.5 : -0.5) * s.z());
  const uint32_t f[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                             {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& t : f) m.triangles.push_back({t[0], t[1], t[2]});
  m.finalize();
  return m;
}

TriangleMesh make_cylinder(double r, double len, int seg) {
  if (seg < 3) throw ConfigError("make_cylinder: segments must be >= 3");
  TriangleMesh m;
  for (int side = 0; side < 2; ++side)
    for (int k = 0; k < seg; ++k) {
      const double a = 2 * kPi * k / seg;
      m.vertices.emplace_back(r * std::cos(a), (side ? 0.5 : -0.5) * len, r * std::sin(a));
    }
  const uint32_t c0 = static_cast<uint32_t>(m.vertices.size());
  m.vertices.emplace_back(0, -0.5 * len, 0);
  m.vertices.emplace_back(0, 0.5 * len, 0);
  for (int k = 0; k < seg; ++k) {
    const uint32_t a = static_cast<uint32_t>(k), b = static_cast<uint32_t>((k + 1) % seg);
    const uint32_t a2 = a + static_cast<uint32_t>(seg), b2 = b + static_cast<uint32_t>(seg);
    m.triangles.push_back({a, a2, b});  // outward: (x, z) rotates from x to z, axis +y
    m.triangles.push_back({b, a2, b2});
    m.triangles.push_back({c0, a, b});
    m.triangles.push_back({c0 + 1, b2, a2});
  }
  m.finalize();
  return m;
}

TriangleMesh make_spherical_cap_disc(double d, double h, double t, int seg, int rings) {
  if (!(d > 0) || !(h >= 0) || !(t > 0) || seg < 3 || rings < 1) throw ConfigError("make_spherical_cap_disc: bad size");
  const double a = 0.5 * d;
  // Sphere through the rim (radius a at y = 0) and the apex at y = -h: R = (a^2 + h^2) / (2h).
  const double R = h > 0 ? (a * a + h * h) / (2 * h) : 0.0;
  auto surface = [&](double rho, double offset) {  // y of the convex face at radius rho, shifted along y
    if (h <= 0) return offset;
    return -(std::sqrt(R * R - rho * rho) - (R - h)) + offset;
  };
  TriangleMesh m;
  for (int face = 0; face < 2; ++face) {
    const double off = face ? t : 0.0;
    m.vertices.emplace_back(0, surface(0, off), 0);
    for (int r = 1; r <= rings; ++r)
      for (int k = 0; k < seg; ++k) {
        const double rho = a * r / rings, ang = 2 * kPi * k / seg;
        m.vertices.emplace_back(rho * std::cos(ang), surface(rho, off), rho * std::sin(ang));
      }
  }
  const uint32_t per = static_cast<uint32_t>(1 + rings * seg);
  auto idx = [&](int face, int r, int k) -> uint32_t {
    if (r == 0) return face * per;
    return face * per + 1 + static_cast<uint32_t>((r - 1) * seg + ((k % seg) + seg) % seg);
  };
  for (int face = 0; face < 2; ++face)
    for (int r = 0; r < rings; ++r)
      for (int k = 0; k < seg; ++k) {
        const uint32_t p0 = idx(face, r, k), p1 = idx(face, r, k + 1), q0 = idx(face, r + 1, k), q1 = idx(face, r + 1, k + 1);
        // face 0 (convex, -y side) faces -y; face 1 faces +y.
        if (r == 0) {
          if (face == 0) m.triangles.push_back({p0, q0, q1});
          else m.triangles.push_back({p0, q1, q0});
        } else {
          if (face == 0) {
            m.triangles.push_back({p0, q0, q1});
            m.triangles.push_back({p0, q1, p1});
          } else {
            m.triangles.push_back({p0, q1, q0});
            m.triangles.push_back({p0, p1, q1});
          }
        }
      }
  for (int k = 0; k < seg; ++k) {  // rim band
    const uint32_t a0 = idx(0, rings, k), a1 = idx(0, rings, k + 1), b0 = idx(1, rings, k), b1 = idx(1, rings, k + 1);
    m.triangles.push_back({a0, b1, a1});  // outward: radial
    m.triangles.push_back({a0, b0, b1});
  }
  m.finalize();
  return m;
}

}  // namespace tillage::dem
