// Broad phase for particle-tool contacts: which triangles of a rigid mesh (in its own frame) come
// near a box. The mesh never deforms, so the structure is built once and queries are made with
// particles transformed into the link frame (no refit as the tool moves). Two implementations,
// measured against each other in tillage_bench's tool scene: Bullet's quantized BVH, and a
// uniform grid of our own.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "dem/mesh.h"

namespace tillage::dem {

class TriangleQuery {
 public:
  virtual ~TriangleQuery() = default;
  // Appends to `out` the triangles whose bounding boxes overlap [lo, hi] (no duplicates).
  virtual void query(const Vec3& lo, const Vec3& hi, std::vector<uint32_t>& out) const = 0;
  virtual std::string name() const = 0;
};

// kind: "bullet_bvh" or "grid"; cell is the grid's cell size (about a particle diameter).
std::unique_ptr<TriangleQuery> make_triangle_query(const std::string& kind, const TriangleMesh& mesh, double cell);

}  // namespace tillage::dem
