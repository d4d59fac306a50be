#include "dem/triangle_query.h"

#include <BulletCollision/CollisionShapes/btBvhTriangleMeshShape.h>
#include <BulletCollision/CollisionShapes/btTriangleIndexVertexArray.h>
#include <BulletCollision/CollisionShapes/btTriangleCallback.h>

#include <algorithm>
#include <cmath>

namespace tillage::dem {

namespace {

class BulletBvhQuery final : public TriangleQuery {
 public:
  explicit BulletBvhQuery(const TriangleMesh& m) {
    for (const auto& v : m.vertices) coords_.insert(coords_.end(), {v.x(), v.y(), v.z()});
    for (const auto& t : m.triangles) indices_.insert(indices_.end(), {static_cast<int>(t[0]), static_cast<int>(t[1]), static_cast<int>(t[2])});
    array_ = std::make_unique<btTriangleIndexVertexArray>(static_cast<int>(m.triangles.size()), indices_.data(),
                                                          3 * static_cast<int>(sizeof(int)), static_cast<int>(m.vertices.size()),
                                                          coords_.data(), 3 * static_cast<int>(sizeof(btScalar)));
    shape_ = std::make_unique<btBvhTriangleMeshShape>(array_.get(), true, true);
  }
  std::string name() const override { return "bullet_bvh"; }
  void query(const Vec3& lo, const Vec3& hi, std::vector<uint32_t>& out) const override {
    struct Collect final : btTriangleCallback {
      std::vector<uint32_t>* out;
      void processTriangle(btVector3*, int, int index) override { out->push_back(static_cast<uint32_t>(index)); }
    } cb;
    cb.out = &out;
    shape_->processAllTriangles(&cb, btVector3(lo.x(), lo.y(), lo.z()), btVector3(hi.x(), hi.y(), hi.z()));
  }

 private:
  std::vector<btScalar> coords_;
  std::vector<int> indices_;
  std::unique_ptr<btTriangleIndexVertexArray> array_;
  std::unique_ptr<btBvhTriangleMeshShape> shape_;
};

class GridQuery final : public TriangleQuery {
 public:
  GridQuery(const TriangleMesh& m, double cell) : cell_(cell) {
    require_positive("triangle grid cell", cell);
    lo_ = m.lower() - Vec3::Constant(1e-9);
    const Vec3 ext = m.upper() - lo_ + Vec3::Constant(1e-9);
    for (int d = 0; d < 3; ++d) n_[d] = std::max(1, static_cast<int>(std::ceil(ext(d) / cell_)));
    cells_.resize(static_cast<size_t>(n_[0]) * n_[1] * n_[2]);
    for (uint32_t t = 0; t < m.size(); ++t) {
      Vec3 a = m.vertices[m.triangles[t][0]], b = a;
      for (int k = 1; k < 3; ++k) {
        a = a.cwiseMin(m.vertices[m.triangles[t][k]]);
        b = b.cwiseMax(m.vertices[m.triangles[t][k]]);
      }
      box_.push_back({a, b});
      int i0[3] = {0, 0, 0}, i1[3] = {0, 0, 0};
      if (!range(a, b, i0, i1)) continue;
      for (int z = i0[2]; z <= i1[2]; ++z)
        for (int y = i0[1]; y <= i1[1]; ++y)
          for (int x = i0[0]; x <= i1[0]; ++x) cells_[(static_cast<size_t>(z) * n_[1] + y) * n_[0] + x].push_back(t);
    }
  }
  std::string name() const override { return "grid"; }
  void query(const Vec3& lo, const Vec3& hi, std::vector<uint32_t>& out) const override {
    int i0[3], i1[3];
    if (!range(lo, hi, i0, i1)) return;
    const size_t start = out.size();
    for (int z = i0[2]; z <= i1[2]; ++z)
      for (int y = i0[1]; y <= i1[1]; ++y)
        for (int x = i0[0]; x <= i1[0]; ++x)
          for (uint32_t t : cells_[(static_cast<size_t>(z) * n_[1] + y) * n_[0] + x]) {
            const auto& b = box_[t];
            if ((b.first.array() > hi.array()).any() || (b.second.array() < lo.array()).any()) continue;
            out.push_back(t);
          }
    std::sort(out.begin() + static_cast<long>(start), out.end());
    out.erase(std::unique(out.begin() + static_cast<long>(start), out.end()), out.end());
  }

 private:
  bool range(const Vec3& a, const Vec3& b, int* i0, int* i1) const {
    for (int d = 0; d < 3; ++d) {
      const double p = (a(d) - lo_(d)) / cell_, q = (b(d) - lo_(d)) / cell_;
      if (q < 0 || p >= n_[d]) return false;
      i0[d] = std::clamp(static_cast<int>(std::floor(p)), 0, n_[d] - 1);
      i1[d] = std::clamp(static_cast<int>(std::floor(q)), 0, n_[d] - 1);
    }
    return true;
  }
  double cell_;
  Vec3 lo_;
  int n_[3];
  std::vector<std::vector<uint32_t>> cells_;
  std::vector<std::pair<Vec3, Vec3>> box_;
};

}  // namespace

std::unique_ptr<TriangleQuery> make_triangle_query(const std::string& kind, const TriangleMesh& mesh, double cell) {
  if (kind == "bullet_bvh") return std::make_unique<BulletBvhQuery>(mesh);
  if (kind == "grid") return std::make_unique<GridQuery>(mesh, cell);
  throw ConfigError("tool broad phase '" + kind + "' unknown; allowed: bullet_bvh, grid");
}

}  // namespace tillage::dem
