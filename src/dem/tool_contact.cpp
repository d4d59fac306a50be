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
    for (size_t li = 0; li < tools_.size(); ++li) {
      ToolLink& link = tools_.link(li);
      const TriangleMesh& mesh = link.spec().mesh;
      const TriangleQuery& query = tools_.query(li);
      const Pose pose = link.pose(t);
      const Eigen::Isometry3d inv = pose.transform.inverse();
      const Vec3 origin = pose.transform.translation();
      const int nm = materials_.size();
      const int tool_mat = link.spec().material;
      double reach_extra = 0.0;
      if constexpr (Model::kReachesBeyondContact)
        for (int a = 0; a < nm; ++a) reach_extra = std::max(reach_extra, Model::reach(table[a * nm + tool_mat], r_max));
      // Every image of a sphere may touch the tool. A section keeps only the tool's part inside
      // it: a tool wider than the section (a 2 m roller over a 0.5 m strip) then acts once, and a
      // tooth near one seam acts on the grains across it as well.
      const bool section = periodic_.enabled && tools_.periodic_tools == PeriodicTools::section;
      const double section_lo = periodic_.lo, section_hi = periodic_.lo + periodic_.width;
      const int n_images = periodic_.enabled ? 3 : 1;
      const double images[3] = {0.0, periodic_.width, -periodic_.width};
      // No sphere reaches further than margin, so the box tests below only skip spheres that
      // would find no triangle within reach; the exact reach is worked out for the few left.
      const double margin = r_max + reach_extra;
      const Vec3 lo = mesh.lower() - Vec3::Constant(margin);
      const Vec3 hi = mesh.upper() + Vec3::Constant(margin);
      // The mesh's box in the world at this pose, padded by margin (and in y cut to the section
      // and its margin): a sphere image outside it is out of reach of every triangle. Testing it
      // needs no transform, so a tight first pass over all spheres keeps only the few near the
      // link, and the costly per-image work below runs on those alone.
      Vec3 world_lo = Vec3::Constant(std::numeric_limits<double>::infinity()), world_hi = -world_lo;
      for (const Vec3& v : mesh.vertices) {
        const Vec3 w = pose.transform * v;
        world_lo = world_lo.cwiseMin(w);
        world_hi = world_hi.cwiseMax(w);
      }
      const double pad = margin * (1.0 + 1e-9);
      world_lo.array() -= pad;
      world_hi.array() += pad;
      if (section) {
        world_lo.y() = std::max(world_lo.y(), section_lo - pad);
        world_hi.y() = std::min(world_hi.y(), section_hi + pad);
      }
      const auto& old = history_[li];
      std::vector<std::vector<std::pair<uint32_t, Contacts>>> fresh(nt);
      std::vector<Vec3> force(nt, Vec3::Zero()), torque(nt, Vec3::Zero());
      std::vector<int> count(nt, 0);
      std::vector<OverlapRecord> worst(nt);
      std::vector<std::vector<ToolContactRecord>> records(nt);
      near_.resize(nt);
      const long n = static_cast<long>(p.size());
#pragma omp parallel
      {
        const int th = omp_thread_id();
        // Each thread keeps the spheres of its own static share, in order, so sums and history
        // come out in the same order as one pass over all spheres would give them.
        std::vector<NearSphere>& near = near_[th];
        near.clear();
#pragma omp for schedule(static) nowait
        for (long ii = 0; ii < n; ++ii) {
          const Vec3& x = p.x[static_cast<size_t>(ii)];
          if (x.x() < world_lo.x() || x.x() > world_hi.x() || x.z() < world_lo.z() || x.z() > world_hi.z()) continue;
          uint8_t images_near = 0;
          for (int image = 0; image < n_images; ++image) {
            const double y = x.y() + images[image];
            if (y >= world_lo.y() && y <= world_hi.y()) images_near |= uint8_t(1u << image);
          }
          if (images_near) near.push_back({static_cast<uint32_t>(ii), images_near});
        }
        std::vector<uint32_t> cand;
        std::vector<ClosestPoint> hits, acc;
        for (const NearSphere& ns : near) {
          const size_t i = ns.index;
          const double ri = p.radius[i];
          const Coefficients& pc = table[p.material[i] * nm + tool_mat];
          double reach = -1.0;  // worked out once an image passes the box tests
          Contacts now;
          for (int image = 0; image < n_images; ++image) {
            if (!(ns.images >> image & 1u)) continue;
            const double image_y = images[image];
            const Vec3 xi = p.x[i] + Vec3(0, image_y, 0);
            const Vec3 xl = inv * xi;
            if ((xl.array() < lo.array()).any() || (xl.array() > hi.array()).any()) continue;
            if (reach < 0.0) {
              reach = ri;
              if constexpr (Model::kReachesBeyondContact) reach += Model::reach(pc, ri);
            }
            if (section && (xi.y() < section_lo - reach || xi.y() > section_hi + reach)) continue;
            cand.clear();
            query.query(xl - Vec3::Constant(reach), xl + Vec3::Constant(reach), cand);
            // Closest point on every nearby triangle, within reach (and within a section: the
            // tool's part outside it is another section's).
            hits.clear();
            for (uint32_t tri : cand) {
              const ClosestPoint cp = closest_point_on_triangle(mesh, tri, xl);
              if ((cp.point - xl).squaredNorm() >= reach * reach) continue;
              if (section) {
                const double y = (pose.transform * cp.point).y();
                if (y < section_lo || y >= section_hi) continue;
              }
              hits.push_back(cp);
            }
            // One contact per feature: faces first; an edge only if neither of its triangles has a
            // face contact; a vertex only if none of its triangles or edges has.
            std::sort(hits.begin(), hits.end(), [](const ClosestPoint& a, const ClosestPoint& b) {
              return a.feature != b.feature ? a.feature < b.feature : a.id < b.id;
            });
            acc.clear();
            auto has_face = [&](uint32_t tri) {
              for (const auto& a : acc)
                if (a.feature == Feature::face && a.id == tri) return true;
              return false;
            };
            for (const ClosestPoint& h : hits) {
              if (now.n >= kMaxContacts) break;
              bool keep = true;
              if (h.feature == Feature::edge) {
                for (uint32_t tri : mesh.edge_triangles[h.id]) keep = keep && !has_face(tri);
                for (const auto& a : acc) keep = keep && !(a.feature == Feature::edge && a.id == h.id);
              } else if (h.feature == Feature::vertex) {
                for (uint32_t tri : mesh.vertex_triangles[h.id]) keep = keep && !has_face(tri);
                for (const auto& a : acc) {
                  if (a.feature == Feature::vertex && a.id == h.id) keep = false;
                  if (a.feature == Feature::edge && (mesh.edges[a.id][0] == h.id || mesh.edges[a.id][1] == h.id)) keep = false;
                }
              } else {
                for (const auto& a : acc) keep = keep && !(a.feature == Feature::face && a.id == h.id);
              }
              if (!keep) continue;
              acc.push_back(h);
              Contact& c = now.c[now.n++];
              c.point_link = h.point;
              c.image_y = image_y;
              for (int s = 0; s < Model::kHistory; ++s) c.history[s] = 0.0;
            }
          }
          if (now.n == 0) continue;
          // History follows the nearest contact point of the previous step (same particle).
          const auto prev = old.find(p.id[i]);
          if (prev != old.end() && Model::kHistory > 0) {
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
          for (int k = 0; k < now.n; ++k) {
            const Vec3 xi = p.x[i] + Vec3(0, now.c[k].image_y, 0);
            const Vec3 cw = pose.transform * now.c[k].point_link;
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
            const Vec3 v_tool = pose.linear_velocity + pose.angular_velocity.cross(cw - origin);
            g.v_rel = p.v[i] + dist * p.omega[i].cross(g.n) - v_tool;
            g.omega_i = p.omega[i];
            g.omega_j = pose.angular_velocity;
            ContactResult r;
            evaluate_contact<Model>(g, pc, ctx.dt, now.c[k].history, r);
            const Vec3 f = -r.normal_force * g.n + r.tangential_force;
            p.force[i] += f;
            p.torque[i] += dist * g.n.cross(r.tangential_force) + r.rolling_torque_i;
            force[th] -= f;
            torque[th] += (cw - origin).cross(-f) + r.rolling_torque_j;
            ++count[th];
            const double frac = g.overlap / ri;
            if (frac > worst[th].fraction) worst[th] = {frac, i};
            if (tools_.record_contacts) records[th].push_back({static_cast<uint32_t>(li), p.id[i], cw, -f});
          }
          fresh[th].emplace_back(p.id[i], now);
        }
      }
      // Serial, in thread order: deterministic sums and history.
      std::unordered_map<uint32_t, Contacts> next;
      LinkLoads loads;
      for (int th = 0; th < nt; ++th) {
        for (auto& [id, c] : fresh[th]) next.emplace(id, c);
        loads.force += force[th];
        loads.torque += torque[th];
        loads.contacts += count[th];
        if (worst[th].fraction > worst_.fraction) worst_ = worst[th];
        if (tools_.record_contacts)
          tools_.last_contacts.insert(tools_.last_contacts.end(), records[th].begin(), records[th].end());
      }
      history_[li].swap(next);
      const Vec3 axis_world = pose.transform.linear() * link.spec().axis;
      loads.shaft_torque = loads.torque.dot(axis_world);
      loads.shaft_power = -loads.shaft_torque * link.angular_speed();
      link.set_loads(loads, t);
      link.advance_joint(ctx.dt, loads.shaft_torque);
    }
    tools_.seconds_in_tools += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

 private:
  const MaterialTable& materials_;
  CoefficientCache<Model> coefficients_;
  ToolSet& tools_;
  PeriodicY periodic_;
  std::vector<std::unordered_map<uint32_t, Contacts>> history_;  // per link, keyed by particle id
  std::vector<std::vector<NearSphere>> near_;                     // per thread, reused across links and steps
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
