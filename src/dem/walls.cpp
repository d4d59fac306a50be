#include "dem/walls.h"

#include "dem/model_dispatch.h"

namespace tillage::dem {

int WallSet::add(PlaneWall w) {
  const double len = w.normal.norm();
  if (!(len > 0.0) || !w.point.allFinite() || !w.velocity.allFinite())
    throw ConfigError("walls." + w.name + ": normal must be non-zero and point/velocity finite");
  w.normal /= len;
  walls_.push_back(std::move(w));
  reaction_.assign(walls_.size(), Vec3::Zero());
  return static_cast<int>(walls_.size()) - 1;
}

namespace {

template <class Model>
class WallForceEngine final : public ForceEngine {
 public:
  WallForceEngine(const MaterialTable& materials, WallSet& walls) : materials_(materials), walls_(walls) {}
  std::string name() const override { return "wall_force"; }

  void on_resize(size_t n) override {
    if constexpr (Model::kHistory > 0) history_.resize(walls_.size() * n * Model::kHistory, 0.0);
    n_ = n;
    candidates_valid_ = false;
  }
  void on_permute(const std::vector<uint32_t>& order, const std::vector<uint32_t>&) override {
    if constexpr (Model::kHistory > 0) {
      std::vector<double> out(history_.size());
      const size_t n = order.size();
      for (size_t w = 0; w < walls_.size(); ++w)
        for (size_t k = 0; k < n; ++k)
          for (int s = 0; s < Model::kHistory; ++s)
            out[(w * n + k) * Model::kHistory + s] = history_[(w * n + order[k]) * Model::kHistory + s];
      history_.swap(out);
    }
    candidates_valid_ = false;  // indices changed; the rebuild that follows refreshes them
  }
  size_t bytes() const override {
    size_t b = history_.capacity() * sizeof(double);
    for (const auto& c : candidates_) b += c.capacity() * sizeof(uint32_t);
    return b;
  }

  // A static wall only needs the spheres that can reach it before the next rebuild.
  void on_neighbor_rebuild(const Particles& p, double skin) override {
    const int nm = materials_.size();
    const PairConstants* table = materials_.constants().data();
    candidates_.resize(walls_.size());
    for (size_t wi = 0; wi < walls_.size(); ++wi) {
      const PlaneWall& wall = walls_.wall(wi);
      candidates_[wi].clear();
      for (size_t i = 0; i < p.size(); ++i) {
        double reach = p.radius[i] + skin;
        if constexpr (Model::kCohesive) reach += Model::Cohesion::range(table[p.material[i] * nm + wall.material], p.radius[i]);
        if ((p.x[i] - wall.point).dot(wall.normal) < reach) candidates_[wi].push_back(static_cast<uint32_t>(i));
      }
    }
    candidates_valid_ = true;
  }

  void compute(StepContext& ctx) override {
    Particles& p = ctx.particles;
    if (n_ != p.size()) on_resize(p.size());
    const long n = static_cast<long>(p.size());
    const int nm = materials_.size();
    const PairConstants* table = materials_.constants().data();
    for (size_t wi = 0; wi < walls_.size(); ++wi) {
      PlaneWall& wall = walls_.wall(wi);
      wall.point += wall.velocity * ctx.dt;
      double rx = 0.0, ry = 0.0, rz = 0.0;
      double* hist_w = history_.data() + wi * p.size() * Model::kHistory;
      const bool use_candidates = candidates_valid_ && wall.velocity.squaredNorm() == 0.0 && wi < candidates_.size();
      const uint32_t* cand = use_candidates ? candidates_[wi].data() : nullptr;
      const long count = use_candidates ? static_cast<long>(candidates_[wi].size()) : n;
#pragma omp parallel for schedule(static) reduction(+ : rx, ry, rz)
      for (long li = 0; li < count; ++li) {
        const size_t i = cand ? cand[li] : static_cast<size_t>(li);
        const double dist = (p.x[i] - wall.point).dot(wall.normal);
        const PairConstants& pc = table[p.material[i] * nm + wall.material];
        double* h = hist_w + i * Model::kHistory;
        double reach = p.radius[i];
        if constexpr (Model::kCohesive) reach += Model::Cohesion::range(pc, p.radius[i]);
        if (dist >= reach) {
          for (int s = 0; s < Model::kHistory; ++s) h[s] = 0.0;
          continue;
        }
        ContactGeometry g;
        g.n = -wall.normal;
        g.overlap = p.radius[i] - dist;
        g.r_eff = p.radius[i];
        g.m_eff = p.mass[i];
        g.lever_i = dist;
        g.lever_j = 0.0;
        g.radius_i = p.radius[i];
        g.radius_j = 0.0;
        g.v_rel = p.v[i] - wall.velocity + g.lever_i * p.omega[i].cross(g.n);
        g.omega_rel = p.omega[i];
        ContactResult r;
        evaluate_contact<Model>(g, pc, ctx.dt, h, r);
        const Vec3 f = -r.normal_force * g.n + r.tangential_force;
        p.force[i] += f;
        p.torque[i] += g.lever_i * g.n.cross(r.tangential_force) + r.rolling_torque_i;
        rx -= f.x();
        ry -= f.y();
        rz -= f.z();
      }
      walls_.reaction()[wi] = Vec3(rx, ry, rz);
    }
  }

 private:
  const MaterialTable& materials_;
  WallSet& walls_;
  std::vector<double> history_;
  std::vector<std::vector<uint32_t>> candidates_;
  bool candidates_valid_ = false;
  size_t n_ = 0;
};

}  // namespace

std::unique_ptr<ForceEngine> make_wall_force_engine(const ContactModelSpec& spec, const MaterialTable& materials,
                                                    WallSet& walls) {
  return detail::dispatch_model(spec, [&](auto model) -> std::unique_ptr<ForceEngine> {
    return std::make_unique<WallForceEngine<decltype(model)>>(materials, walls);
  });
}

}  // namespace tillage::dem
