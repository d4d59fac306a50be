#include "dem/tool_contact.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "dem/engine_state.h"
#include "dem/contact_registry.h"

namespace tillage::dem {

ClosestPoint closest_point_on_triangle(const TriangleMesh& m, uint32_t tri, const Vec3& p) {
  // Voronoi regions of the triangle (Ericson, Real-Time Collision Detection, 5.1.5).
  const auto& t = m.triangles[tri];
  const auto& e = m.triangle_edges[tri];
  const Vec3 a = m.vertices[t[0]], b = m.vertices[t[1]], c = m.vertices[t[2]];
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return {a, Feature::vertex, t[0]};
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return {b, Feature::vertex, t[1]};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return {a + d1 / (d1 - d3) * ab, Feature::edge, e[0]};
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return {c, Feature::vertex, t[2]};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return {a + d2 / (d2 - d6) * ac, Feature::edge, e[2]};
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return {b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b), Feature::edge, e[1]};
  const double denom = 1.0 / (va + vb + vc);
  return {a + ab * (vb * denom) + ac * (vc * denom), Feature::face, tri};
}

size_t ToolSet::add(ToolLinkSpec spec, std::shared_ptr<const Trajectory> carrier) {
  links_.push_back(std::make_unique<ToolLink>(std::move(spec), std::move(carrier)));
  queries_.push_back(make_triangle_query(broad_phase_, links_.back()->spec().mesh, cell_));
  return links_.size() - 1;
}

void ToolSet::set_query_cell(double cell) {
  require_positive("tool query cell", cell);
  cell_ = cell;
  for (size_t i = 0; i < links_.size(); ++i) queries_[i] = make_triangle_query(broad_phase_, links_[i]->spec().mesh, cell_);
}

namespace {
// The link's mesh and its place on the carrier: a checkpoint's link must be the scene's.
uint64_t link_fingerprint(const ToolLink& l) {
  const TriangleMesh& m = l.spec().mesh;
  const uint64_t h = fnv1a(m.vertices.data(), m.vertices.size() * sizeof(Vec3));
  return fnv1a(l.spec().offset.matrix().data(), 16 * sizeof(double), h);
}
}  // namespace

void ToolSet::save_state(StateWriter& w) const {
  w.value("tools.count", static_cast<uint64_t>(links_.size()));
  for (size_t i = 0; i < links_.size(); ++i) {
    w.text("tools." + std::to_string(i) + ".name", links_[i]->name());
    w.value("tools." + std::to_string(i) + ".mesh", link_fingerprint(*links_[i]));
    links_[i]->save_state(w, "tools." + std::to_string(i));
  }
  w.value("tools.seconds", seconds_in_tools);
}

void ToolSet::load_state(const StateReader& r) {
  const uint64_t n = r.get<uint64_t>("tools.count");
  if (n != links_.size())
    throw ConfigError(r.what() + " holds " + std::to_string(n) + " tool links; the scene has " + std::to_string(links_.size()));
  for (size_t i = 0; i < links_.size(); ++i) {
    const std::string at = "tools." + std::to_string(i);
    if (r.text(at + ".name") != links_[i]->name() || r.get<uint64_t>(at + ".mesh") != link_fingerprint(*links_[i]))
      throw ConfigError(r.what() + ": tool link " + std::to_string(i) + " was '" + r.text(at + ".name") + "' with another mesh; the scene's is '" +
                        links_[i]->name() + "' (the implement changed since the checkpoint)");
    links_[i]->load_state(r, at);
  }
  seconds_in_tools = r.get<double>("tools.seconds");
}

void check_tools_fold_into_section(const ToolSet& tools, const PeriodicY& periodic, double t, double z_top) {
  if (!periodic.enabled) return;
  const double lo = periodic.lo, hi = periodic.lo + periodic.width;
  for (size_t li = 0; li < tools.size(); ++li) {
    const ToolLink& link = tools.link(li);
    const TriangleMesh& mesh = link.spec().mesh;
    const Eigen::Isometry3d pose = link.pose(t).transform;
    for (size_t tri = 0; tri < mesh.size(); ++tri) {
      double y_min = std::numeric_limits<double>::infinity(), y_max = -y_min, z_min = y_min;
      for (uint32_t v : mesh.triangles[tri]) {
        const Vec3 w = pose * mesh.vertices[v];
        y_min = std::min(y_min, w.y());
        y_max = std::max(y_max, w.y());
        z_min = std::min(z_min, w.z());
      }
      if (link.spec().joint == JointKind::fixed && z_min > z_top) continue;
      for (double seam : {lo, hi}) {
        if (!(y_min < seam && y_max > seam)) continue;
        const double facing = std::fabs((pose.linear() * mesh.normals[tri]).y());
        if (y_min <= lo && y_max >= hi && facing < 1e-9) continue;
        throw ConfigError("tool link '" + link.spec().name + "' crosses the periodic seam y = " + std::to_string(seam) +
                          " m with a part that is not the same at the other seam (triangle " + std::to_string(tri) +
                          ", y " + std::to_string(y_min) + " to " + std::to_string(y_max) +
                          " m): the section would see it cut open; place the section so that only parts running "
                          "across it in y (shafts, drums, beams) cross a seam");
      }
    }
  }
}

namespace {

template <class Model>
class ToolForceEngine final : public ForceEngine {
  static constexpr int kMaxContacts = 6;
  struct Contact {
    Vec3 point_link;  // contact point in the link frame, to carry history across features
    double image_y;   // the sphere's periodic image that touches: 0 or +-width
    double history[Model::kHistory > 0 ? Model::kHistory : 1];
  };
  struct Contacts {
    int n = 0;
    Contact c[kMaxContacts];
  };
  struct NearSphere {
    uint32_t index;
    uint8_t images;  // bit k: image k lies in the link's padded world box
  };
  // One sphere image's triangle look-up, made over a box wider than its reach by a slack: the mesh
  // is rigid, so while the sphere stays inside that box less its reach (in the link frame), the
  // triangles it can touch are among the ones found, and the tree need not be walked again.
  struct Lookup {
    uint32_t index;
    int image;
    Vec3 at;            // the sphere's centre in the link frame when looked up
    double reach;       // the sphere's reach it was made for
    double half_width;  // of the box looked up around `at`
    uint32_t first, count;  // its triangles in LookupCache::triangles
  };
  // One thread's look-ups for one link, in sphere order (its static share of the spheres): each
  // step reads the last step's and writes the next.
  struct LookupCache {
    std::vector<Lookup> lookups, next_lookups;
    std::vector<uint32_t> triangles, next_triangles;
    size_t cursor = 0;
    long made = 0, reused = 0;  // this step's
    void start_step(bool reuse) {
      next_lookups.clear();
      next_triangles.clear();
      if (!reuse) lookups.clear();
      cursor = 0;
      made = reused = 0;
    }
    void end_step() {
      lookups.swap(next_lookups);
      triangles.swap(next_triangles);
    }
  };

 public:
  using Coefficients = typename Model::Coefficients;
  ToolForceEngine(const MaterialTable& materials, ToolSet& tools, PeriodicY periodic)
      : materials_(materials), coefficients_(materials), tools_(tools), periodic_(periodic) {}
  std::string name() const override { return "tool_force"; }

  OverlapRecord take_max_overlap() override {
    const OverlapRecord out = worst_;
    worst_ = OverlapRecord{};
    return out;
  }

  // Per link, the contacts of the last step with their history, by particle id (sorted, so the
  // file does not depend on the map's order; lookups are all the engine does with the map).
  void save_state(StateWriter& w, const std::string& prefix) const override {
    w.value(prefix + ".links", static_cast<uint64_t>(history_.size()));
    for (size_t li = 0; li < history_.size(); ++li) {
      std::vector<uint32_t> ids;
      for (const auto& entry : history_[li]) ids.push_back(entry.first);
      std::sort(ids.begin(), ids.end());
      ByteWriter b;
      b.put<uint64_t>(ids.size());
      for (uint32_t id : ids) {
        const Contacts& c = history_[li].at(id);
        b.put(id);
        b.put<int32_t>(c.n);
        for (int k = 0; k < c.n; ++k) {
          b.put(c.c[k].point_link);
          b.put(c.c[k].image_y);
          for (int s = 0; s < Model::kHistory; ++s) b.put(c.c[k].history[s]);
        }
      }
      w.blob(prefix + "." + std::to_string(li) + ".contacts", std::move(b));
    }
    save_overlap(w, prefix + ".worst", worst_);
  }

  void load_state(const StateReader& r, const std::string& prefix, size_t) override {
    const uint64_t links = r.get<uint64_t>(prefix + ".links");
    if (links > tools_.size())
      throw ConfigError(r.what() + ": " + prefix + " holds contacts of " + std::to_string(links) + " tool links; the scene has " +
                        std::to_string(tools_.size()));
    std::vector<std::unordered_map<uint32_t, Contacts>> history(links);
    for (size_t li = 0; li < links; ++li) {
      ByteReader b = r.blob(prefix + "." + std::to_string(li) + ".contacts");
      const uint64_t n = b.get<uint64_t>();
      if (n > b.remaining() / 8) throw ConfigError(b.what() + " is corrupted: " + std::to_string(n) + " contacts");
      for (uint64_t e = 0; e < n; ++e) {
        const uint32_t id = b.get<uint32_t>();
        Contacts c;
        c.n = b.get<int32_t>();
        if (c.n < 0 || c.n > kMaxContacts) throw ConfigError(b.what() + " is corrupted: " + std::to_string(c.n) + " contacts of one sphere");
        for (int k = 0; k < c.n; ++k) {
          c.c[k].point_link = b.get<Vec3>();
          c.c[k].image_y = b.get<double>();
          for (int s = 0; s < Model::kHistory; ++s) c.c[k].history[s] = b.get<double>();
        }
        history[li].emplace(id, c);
      }
      r.finished(b);
    }
    history_ = std::move(history);
    worst_ = load_overlap(r, prefix + ".worst");
  }

  // Look-ups are by sphere index and thread share: a new order or count starts them afresh.
  void on_permute(const std::vector<uint32_t>&, const std::vector<uint32_t>&) override { lookups_.clear(); }
  void on_resize(size_t) override { lookups_.clear(); }
  size_t bytes() const override {
    size_t b = 0;
    for (const auto& link : lookups_)
      for (const LookupCache& c : link)
        b += (c.lookups.capacity() + c.next_lookups.capacity()) * sizeof(Lookup) +
             (c.triangles.capacity() + c.next_triangles.capacity()) * sizeof(uint32_t);
    return b;
  }

  void compute(StepContext& ctx) override {
    const auto start = std::chrono::steady_clock::now();
    Particles& p = ctx.particles;
    const double t = ctx.time + ctx.dt;  // positions were drifted to the end of the step
    double r_max = 0.0;
    for (double r : p.radius) r_max = std::max(r_max, r);
    history_.resize(tools_.size());
    if (tools_.record_contacts) tools_.last_contacts.clear();
    const Coefficients* table = coefficients_.refresh();
    const int nt = omp_threads();
    if (lookups_.size() != tools_.size() || (!lookups_.empty() && static_cast<int>(lookups_[0].size()) != nt))
      lookups_.assign(tools_.size(), std::vector<LookupCache>(nt));
    for (size_t li = 0; li < tools_.size(); ++li) {
      const LinkFrame f = frame(li, t, r_max, table);
      std::vector<ThreadSums> sums(nt);
      near_.resize(nt);
#pragma omp parallel
      {
        const int th = omp_thread_id();
        // Each thread keeps the spheres of its own static share, in order, so sums and history
        // come out in the same order as one pass over all spheres would give them.
        std::vector<NearSphere>& near = near_[th];
        broad_phase(p, f, near);
        Scratch scratch;
        scratch.lookups = &lookups_[li][th];
        scratch.lookups->start_step(tools_.reuse_lookups);
        for (const NearSphere& ns : near) {
          const size_t i = ns.index;
          const Coefficients& pc = table[p.material[i] * f.materials + f.tool_material];
          Contacts now = narrow_phase(p, ns, f, pc, scratch);
          if (now.n == 0) continue;
          carry_history(history_[li], p.id[i], p.radius[i], now);
          apply_forces(p, i, f, pc, ctx.dt, now, sums[th]);
          sums[th].fresh.emplace_back(p.id[i], now);
        }
        scratch.lookups->end_step();
      }
      for (const LookupCache& c : lookups_[li]) {
        tools_.lookups_made += c.made;
        tools_.lookups_reused += c.reused;
      }
      finish_link(li, f, sums, t, ctx.dt);
    }
    tools_.seconds_in_tools += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

 private:
  // One link at this step's pose, with the boxes that bound what can reach it.
  struct LinkFrame {
    size_t link;
    const TriangleMesh* mesh;
    Pose pose;
    Eigen::Isometry3d inv;
    Vec3 origin;
    int materials, tool_material;
    bool section;  // periodic section: only the tool's part inside it acts
    double section_lo, section_hi;
    int n_images;
    double images[3];
    Vec3 lo, hi;              // the mesh's box in the link frame, padded by the largest reach
    Vec3 world_lo, world_hi;  // the same at this pose in the world (in y cut to the section)
  };
  struct ThreadSums {  // one thread's share of a link's contacts, in sphere order
    std::vector<std::pair<uint32_t, Contacts>> fresh;
    Vec3 force = Vec3::Zero(), torque = Vec3::Zero();
    int count = 0;
    OverlapRecord worst;
    std::vector<ToolContactRecord> records;
  };
  struct Scratch {  // reused across the spheres of one thread
    std::vector<uint32_t> cand;
    std::vector<ClosestPoint> hits, acc;
    LookupCache* lookups = nullptr;
  };

  LinkFrame frame(size_t li, double t, double r_max, const Coefficients* table) const {
    const ToolLink& link = tools_.link(li);
    LinkFrame f;
    f.link = li;
    f.mesh = &link.spec().mesh;
    f.pose = link.pose(t);
    f.inv = f.pose.transform.inverse();
    f.origin = f.pose.transform.translation();
    f.materials = materials_.size();
    f.tool_material = link.spec().material;
    double reach_extra = 0.0;
    if constexpr (Model::kReachesBeyondContact)
      for (int a = 0; a < f.materials; ++a)
        reach_extra = std::max(reach_extra, Model::reach(table[a * f.materials + f.tool_material], r_max));
    // Every image of a sphere may touch the tool. A section keeps only the tool's part inside
    // it: a tool wider than the section (a 2 m roller over a 0.5 m strip) then acts once, and a
    // tooth near one seam acts on the grains across it as well.
    f.section = periodic_.enabled && tools_.periodic_tools == PeriodicTools::section;
    f.section_lo = periodic_.lo;
    f.section_hi = periodic_.lo + periodic_.width;
    f.n_images = periodic_.enabled ? 3 : 1;
    f.images[0] = 0.0;
    f.images[1] = periodic_.width;
    f.images[2] = -periodic_.width;
    // No sphere reaches further than margin, so the box tests only skip spheres that would find
    // no triangle within reach; the exact reach is worked out for the few left.
    const double margin = r_max + reach_extra;
    f.lo = link.mesh_lower() - Vec3::Constant(margin);
    f.hi = link.mesh_upper() + Vec3::Constant(margin);
    // The world box needs no transform to test, so a tight first pass over all spheres keeps only
    // the few near the link, and the costly per-image work runs on those alone.
    f.world_lo = Vec3::Constant(std::numeric_limits<double>::infinity());
    f.world_hi = -f.world_lo;
    for (const Vec3& v : f.mesh->vertices) {
      const Vec3 w = f.pose.transform * v;
      f.world_lo = f.world_lo.cwiseMin(w);
      f.world_hi = f.world_hi.cwiseMax(w);
    }
    const double pad = margin * (1.0 + 1e-9);
    f.world_lo.array() -= pad;
    f.world_hi.array() += pad;
    if (f.section) {
      f.world_lo.y() = std::max(f.world_lo.y(), f.section_lo - pad);
      f.world_hi.y() = std::min(f.world_hi.y(), f.section_hi + pad);
    }
    return f;
  }

  // Broad phase, inside the parallel region: this thread's static share of the spheres whose
  // images lie in the link's padded world box.
  static void broad_phase(const Particles& p, const LinkFrame& f, std::vector<NearSphere>& near) {
    near.clear();
    const long n = static_cast<long>(p.size());
#pragma omp for schedule(static) nowait
    for (long ii = 0; ii < n; ++ii) {
      const Vec3& x = p.x[static_cast<size_t>(ii)];
      if (x.x() < f.world_lo.x() || x.x() > f.world_hi.x() || x.z() < f.world_lo.z() || x.z() > f.world_hi.z()) continue;
      uint8_t images_near = 0;
      for (int image = 0; image < f.n_images; ++image) {
        const double y = x.y() + f.images[image];
        if (y >= f.world_lo.y() && y <= f.world_hi.y()) images_near |= uint8_t(1u << image);
      }
      if (images_near) near.push_back({static_cast<uint32_t>(ii), images_near});
    }
  }

  // Narrow phase: the contacts of one sphere's images with the link's triangles, one per feature,
  // with empty history.
  Contacts narrow_phase(const Particles& p, const NearSphere& ns, const LinkFrame& f, const Coefficients& pc,
                        Scratch& s) const {
    const size_t i = ns.index;
    const double ri = p.radius[i];
    const TriangleQuery& query = tools_.query(f.link);
    double reach = -1.0;  // worked out once an image passes the box tests
    Contacts now;
    for (int image = 0; image < f.n_images; ++image) {
      if (!(ns.images >> image & 1u)) continue;
      const double image_y = f.images[image];
      const Vec3 xi = p.x[i] + Vec3(0, image_y, 0);
      const Vec3 xl = f.inv * xi;
      if ((xl.array() < f.lo.array()).any() || (xl.array() > f.hi.array()).any()) continue;
      if (reach < 0.0) {
        reach = ri;
        if constexpr (Model::kReachesBeyondContact) reach += Model::reach(pc, ri);
      }
      if (f.section && (xi.y() < f.section_lo - reach || xi.y() > f.section_hi + reach)) continue;
      triangles_near(query, *f.mesh, static_cast<uint32_t>(i), image, xl, reach, ri, *s.lookups, s.cand);
      // Closest point on every nearby triangle, within reach (and within a section: the
      // tool's part outside it is another section's).
      s.hits.clear();
      for (uint32_t tri : s.cand) {
        const ClosestPoint cp = closest_point_on_triangle(*f.mesh, tri, xl);
        if ((cp.point - xl).squaredNorm() >= reach * reach) continue;
        if (f.section) {
          const double y = (f.pose.transform * cp.point).y();
          if (y < f.section_lo || y >= f.section_hi) continue;
        }
        s.hits.push_back(cp);
      }
      one_per_feature(*f.mesh, image_y, s, now);
    }
    return now;
  }

  // Into out, every triangle within reach of xl, and maybe some more: the last step's look-up of
  // this sphere image if its box still holds the sphere's reach, else a new look-up over a box
  // wider all round by a slack of half a radius. A look-up keeps the triangles within reach plus
  // twice the slack (more than the root of 3 the box's corners allow); the closest-point test that
  // follows keeps the same triangles in the same order as a look-up of its own would (a wider box
  // walks the same tree in the same order).
  static void triangles_near(const TriangleQuery& query, const TriangleMesh& mesh, uint32_t i, int image, const Vec3& xl,
                             double reach, double radius, LookupCache& c, std::vector<uint32_t>& out) {
    out.clear();
    const std::vector<Lookup>& old = c.lookups;
    while (c.cursor < old.size() && (old[c.cursor].index < i || (old[c.cursor].index == i && old[c.cursor].image < image)))
      ++c.cursor;
    Lookup next;
    if (c.cursor < old.size() && old[c.cursor].index == i && old[c.cursor].image == image && old[c.cursor].reach == reach &&
        (xl - old[c.cursor].at).cwiseAbs().maxCoeff() + reach <= old[c.cursor].half_width) {
      next = old[c.cursor];
      out.assign(c.triangles.begin() + next.first, c.triangles.begin() + next.first + next.count);
      ++c.reused;
    } else {
      ++c.made;
      const double slack = 0.5 * radius, keep = reach + 2.0 * slack;
      next = {i, image, xl, reach, reach + slack, 0, 0};
      query.query(xl - Vec3::Constant(next.half_width), xl + Vec3::Constant(next.half_width), out);
      out.erase(std::remove_if(out.begin(), out.end(),
                               [&](uint32_t tri) {
                                 return (closest_point_on_triangle(mesh, tri, xl).point - xl).squaredNorm() >= keep * keep;
                               }),
                out.end());
    }
    next.first = static_cast<uint32_t>(c.next_triangles.size());
    next.count = static_cast<uint32_t>(out.size());
    c.next_triangles.insert(c.next_triangles.end(), out.begin(), out.end());
    c.next_lookups.push_back(next);
  }

  // One contact per feature: faces first; an edge only if neither of its triangles has a face
  // contact; a vertex only if none of its triangles or edges has.
  static void one_per_feature(const TriangleMesh& mesh, double image_y, Scratch& s, Contacts& now) {
    std::sort(s.hits.begin(), s.hits.end(), [](const ClosestPoint& a, const ClosestPoint& b) {
      return a.feature != b.feature ? a.feature < b.feature : a.id < b.id;
    });
    s.acc.clear();
    auto has_face = [&](uint32_t tri) {
      for (const auto& a : s.acc)
        if (a.feature == Feature::face && a.id == tri) return true;
      return false;
    };
    for (const ClosestPoint& h : s.hits) {
      if (now.n >= kMaxContacts) break;
      bool keep = true;
      if (h.feature == Feature::edge) {
        for (uint32_t tri : mesh.edge_triangles[h.id]) keep = keep && !has_face(tri);
        for (const auto& a : s.acc) keep = keep && !(a.feature == Feature::edge && a.id == h.id);
      } else if (h.feature == Feature::vertex) {
        for (uint32_t tri : mesh.vertex_triangles[h.id]) keep = keep && !has_face(tri);
        for (const auto& a : s.acc) {
          if (a.feature == Feature::vertex && a.id == h.id) keep = false;
          if (a.feature == Feature::edge && (mesh.edges[a.id][0] == h.id || mesh.edges[a.id][1] == h.id)) keep = false;
        }
      } else {
        for (const auto& a : s.acc) keep = keep && !(a.feature == Feature::face && a.id == h.id);
      }
      if (!keep) continue;
      s.acc.push_back(h);
      Contact& c = now.c[now.n++];
      c.point_link = h.point;
      c.image_y = image_y;
      for (int k = 0; k < Model::kHistory; ++k) c.history[k] = 0.0;
    }
  }

  // History follows the nearest contact point of the previous step (same particle).
  static void carry_history(const std::unordered_map<uint32_t, Contacts>& old, uint32_t id, double ri, Contacts& now) {
    if constexpr (Model::kHistory > 0) {
      const auto prev = old.find(id);
      if (prev == old.end()) return;
      bool used[kMaxContacts] = {false};
      for (int k = 0; k < now.n; ++k) {
        int best = -1;
        double best_d = 0.5 * ri * 0.5 * ri;
        for (int q = 0; q < prev->second.n; ++q) {
          const double d2 = (prev->second.c[q].point_link - now.c[k].point_link).squaredNorm();
          if (!used[q] && d2 < best_d) {
            best = q;
            best_d = d2;
          }
        }
        if (best >= 0) {
          used[best] = true;
          for (int s = 0; s < Model::kHistory; ++s) now.c[k].history[s] = prev->second.c[best].history[s];
        }
      }
    }
  }

  // Force: every contact of sphere i through the contact model, on the sphere and on the link.
  void apply_forces(Particles& p, size_t i, const LinkFrame& f, const Coefficients& pc, double dt, Contacts& now,
                    ThreadSums& sums) const {
    const double ri = p.radius[i];
    for (int k = 0; k < now.n; ++k) {
      const Vec3 xi = p.x[i] + Vec3(0, now.c[k].image_y, 0);
      const Vec3 cw = f.pose.transform * now.c[k].point_link;
      const Vec3 d = cw - xi;
      const double dist = d.norm();
      if (!(dist > 0.0)) continue;
      ContactGeometry g;
      g.n = d / dist;
      g.overlap = ri - dist;
      g.r_eff = ri;
      g.radius_i = ri;
      g.radius_j = 0.0;
      g.m_eff = p.mass[i];
      g.lever_i = dist;
      g.lever_j = 0.0;
      const Vec3 v_tool = f.pose.linear_velocity + f.pose.angular_velocity.cross(cw - f.origin);
      g.v_rel = p.v[i] + dist * p.omega[i].cross(g.n) - v_tool;
      g.omega_i = p.omega[i];
      g.omega_j = f.pose.angular_velocity;
      ContactResult r;
      evaluate_contact<Model>(g, pc, dt, now.c[k].history, r);
      const Vec3 force = -r.normal_force * g.n + r.tangential_force;
      p.force[i] += force;
      p.torque[i] += dist * g.n.cross(r.tangential_force) + r.rolling_torque_i;
      sums.force -= force;
      sums.torque += (cw - f.origin).cross(-force) + r.rolling_torque_j;
      ++sums.count;
      const double frac = g.overlap / ri;
      if (frac > sums.worst.fraction) sums.worst = {frac, i};
      if (tools_.record_contacts) sums.records.push_back({static_cast<uint32_t>(f.link), p.id[i], cw, -force});
    }
  }

  // Serial, in thread order: deterministic sums and history; the link's loads drive its joint.
  void finish_link(size_t li, const LinkFrame& f, std::vector<ThreadSums>& sums, double t, double dt) {
    ToolLink& link = tools_.link(li);
    std::unordered_map<uint32_t, Contacts> next;
    LinkLoads loads;
    for (ThreadSums& s : sums) {
      for (auto& [id, c] : s.fresh) next.emplace(id, c);
      loads.force += s.force;
      loads.torque += s.torque;
      loads.contacts += s.count;
      if (s.worst.fraction > worst_.fraction) worst_ = s.worst;
      if (tools_.record_contacts) tools_.last_contacts.insert(tools_.last_contacts.end(), s.records.begin(), s.records.end());
    }
    history_[li].swap(next);
    const Vec3 axis_world = f.pose.transform.linear() * link.spec().axis;
    loads.shaft_torque = loads.torque.dot(axis_world);
    loads.shaft_power = -loads.shaft_torque * link.angular_speed();
    link.set_loads(loads, t);
    link.advance_joint(dt, loads.shaft_torque);
  }

  const MaterialTable& materials_;
  CoefficientCache<Model> coefficients_;
  ToolSet& tools_;
  PeriodicY periodic_;
  std::vector<std::unordered_map<uint32_t, Contacts>> history_;  // per link, keyed by particle id
  std::vector<std::vector<NearSphere>> near_;                     // per thread, reused across links and steps
  std::vector<std::vector<LookupCache>> lookups_;                 // per link and thread
  OverlapRecord worst_;
};

}  // namespace

std::unique_ptr<ForceEngine> make_tool_force_engine(const ContactModelSpec& spec, const MaterialTable& materials,
                                                    ToolSet& tools, const PeriodicY& periodic) {
  return detail::dispatch_model(spec, [&](auto model) -> std::unique_ptr<ForceEngine> {
    return std::make_unique<ToolForceEngine<decltype(model)>>(materials, tools, periodic);
  });
}

}  // namespace tillage::dem
