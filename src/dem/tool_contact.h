// Particle-tool contacts: every tool link's mesh against the spheres, with the scene's contact
// model. A sphere touching a shared edge or vertex gets one contact, not one per triangle, and
// the contact history follows the contact point across triangle boundaries.
#pragma once

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "dem/contact_model_spec.h"
#include "dem/neighbor_list.h"
#include "dem/tool.h"
#include "dem/triangle_query.h"

namespace tillage::dem {

// Where on a triangle the closest point lies.
enum class Feature : uint8_t { face, edge, vertex };
struct ClosestPoint {
  Vec3 point;
  Feature feature;
  uint32_t id;  // triangle (face), edge or vertex id of the mesh
};
ClosestPoint closest_point_on_triangle(const TriangleMesh& m, uint32_t triangle, const Vec3& p);

struct ToolContactRecord {  // one contact of the last step, for tests and metrics
  uint32_t link;
  uint32_t particle;
  Vec3 point;   // world
  Vec3 force;   // on the tool, world
};

class ToolSet {
 public:
  // broad_phase: "bullet_bvh" or "grid".
  // Default: Bullet's BVH. On the benches (make bench: the tool pass and
  // bench/plough_broad_phase.sh) the two broad phases tie within their run-to-run scatter
  // (docs/development.md, "Measurements behind code defaults"), and the BVH needs no cell size tuned
  // to the particles.
  explicit ToolSet(std::string broad_phase = "bullet_bvh") : broad_phase_(std::move(broad_phase)) {}
  size_t add(ToolLinkSpec spec, std::shared_ptr<const Trajectory> carrier);
  size_t size() const { return links_.size(); }
  ToolLink& link(size_t i) { return *links_[i]; }
  const ToolLink& link(size_t i) const { return *links_[i]; }
  const TriangleQuery& query(size_t i) const { return *queries_[i]; }
  const std::string& broad_phase() const { return broad_phase_; }
  void set_query_cell(double cell);  // grid cell for the "grid" broad phase (about 2 r_max)
  // Contacts of the last step (filled only while recording is on; costs a serial pass).
  bool record_contacts = false;
  PeriodicTools periodic_tools = PeriodicTools::repeat;
  std::vector<ToolContactRecord> last_contacts;
  double seconds_in_tools = 0.0;  // wall time spent in the tool engine
  // A sphere's triangle look-up is kept from step to step while it stays within a slack of where
  // it was made (the tool engine's Lookup); false: every step walks the tree afresh (the look-ups'
  // reference, in the tests and benches). The counts are the look-ups made and kept since the start.
  bool reuse_lookups = true;
  long lookups_made = 0, lookups_reused = 0;
  // Checkpoints: every link's joint and loads (the links themselves come from the scene).
  void save_state(StateWriter& w) const;
  void load_state(const StateReader& r);

 private:
  std::string broad_phase_;
  double cell_ = 0.01;
  std::vector<std::unique_ptr<ToolLink>> links_;
  std::vector<std::unique_ptr<TriangleQuery>> queries_;
};

// A periodic section sees only the tool's part inside it (PeriodicTools::section), which is exact where
// the tool is the same at both seams: a triangle that crosses a seam must cross the whole section
// and not face along y (a shaft, a roller drum, a frame beam). A tooth cut by a seam would be open
// on its cut side and let grains into it. Throws ConfigError naming the first link and seam that
// break this, at the links' poses at time t (carriers do not move sideways in a pass). Triangles
// of fixed links wholly above z_top (a hitch mast above the soil) are not checked; turning links
// are checked whole.
void check_tools_fold_into_section(const ToolSet& tools, const PeriodicY& periodic, double t,
                                   double z_top = std::numeric_limits<double>::infinity());

std::unique_ptr<ForceEngine> make_tool_force_engine(const ContactModelSpec& spec, const MaterialTable& materials,
                                                    ToolSet& tools, const PeriodicY& periodic = {});

}  // namespace tillage::dem
