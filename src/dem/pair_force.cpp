// Particle-particle force loop over the half neighbour list, compiled per contact model.
#include <algorithm>

#include "dem/engine_state.h"
#include "dem/contact_registry.h"

namespace tillage::dem {

namespace {

template <class Model>
class PairForceEngine final : public ForceEngine {
 public:
  using Coefficients = typename Model::Coefficients;
  PairForceEngine(const MaterialTable& materials, NeighborList& list) : materials_(materials), coefficients_(materials), list_(list) {}
  std::string name() const override { return "pair_force"; }

  void compute(StepContext& ctx) override {
    table_ = coefficients_.refresh();
    if constexpr (Model::kReachesBeyondContact) refresh_reach(ctx.particles);
    if (list_.periodic().enabled) run<true>(ctx);
    else run<false>(ctx);
  }

  // A cohesive pair acts out to its touching distance plus the cohesion's reach, which depends only
  // on the pair's radii and materials: worked out once per list entry after each rebuild (or
  // material change) instead of every step.
  void refresh_reach(const Particles& p) {
    if (reach_build_ == list_.builds() && reach_materials_ == materials_.version()) return;
    const std::vector<uint32_t>& offsets = list_.offsets();
    const uint32_t* nbr = list_.neighbors().data();
    const Coefficients* table = table_;
    const int nm = materials_.size();
    reach_.resize(list_.neighbors().size());
    const long n = static_cast<long>(list_.size());
#pragma omp parallel for schedule(static)
    for (long li = 0; li < n; ++li) {
      const uint32_t i = static_cast<uint32_t>(li);
      for (uint32_t k = offsets[i]; k < offsets[i + 1]; ++k) {
        const uint32_t j = nbr[k];
        const double rsum = p.radius[i] + p.radius[j];
        reach_[k] = rsum + Model::reach(table[p.material[i] * nm + p.material[j]], p.radius[i] * p.radius[j] / rsum);
      }
    }
    reach_build_ = list_.builds();
    reach_materials_ = materials_.version();
  }

  template <bool Periodic>
  void run(StepContext& ctx) {
    Particles& p = ctx.particles;
    const double width = list_.periodic().width, inv_width = Periodic ? 1.0 / width : 0.0;
    const std::vector<uint32_t>& offsets = list_.offsets();
    const uint32_t* nbr = list_.neighbors().data();
    double* hist = list_.history().data();
    const Coefficients* table = table_;
    const int nm = materials_.size();
    const long n = static_cast<long>(list_.size());
    const double dt = ctx.dt;
    const Vec3* x = p.x.data();
    const Vec3* v = p.v.data();
    const Vec3* w = p.omega.data();
    const double* rad = p.radius.data();
    const double* mass = p.mass.data();
    const uint16_t* mat = p.material.data();
    const int nt = omp_threads();
    if (static_cast<int>(worst_.size()) != nt) worst_.assign(nt, OverlapRecord{});
#pragma omp parallel
    {
      const int t = omp_thread_id();
      Vec3* F = ctx.buffers.force(t);
      Vec3* T = ctx.buffers.torque(t);
      OverlapRecord worst = worst_[t];
#pragma omp for schedule(static)
      for (long li = 0; li < n; ++li) {
        const uint32_t i = static_cast<uint32_t>(li);
        const Vec3 xi = x[i];
        const double ri = rad[i];
        Vec3 fi = Vec3::Zero(), ti = Vec3::Zero();
        for (uint32_t k = offsets[i]; k < offsets[i + 1]; ++k) {
          const uint32_t j = nbr[k];
          double* h = hist + static_cast<size_t>(k) * Model::kHistory;
          Vec3 d = x[j] - xi;
          if constexpr (Periodic) d.y() -= width * std::nearbyint(d.y() * inv_width);
          const double dist2 = d.squaredNorm();
          const double rsum = ri + rad[j];
          const Coefficients& pc = table[mat[i] * nm + mat[j]];
          double reach = rsum;
          if constexpr (Model::kReachesBeyondContact) reach = reach_[k];
          if (dist2 >= reach * reach) {
            if constexpr (Model::kHistory > 0) {
              bool stale = false;  // written only when a contact has just ended
              for (int s = 0; s < Model::kHistory; ++s) stale |= (h[s] != 0.0);
              if (stale)
                for (int s = 0; s < Model::kHistory; ++s) h[s] = 0.0;
            }
            continue;
          }
          // Few divisions: one reciprocal for the normal's three components, one for the
          // effective radius and mass, and the overlap's share of the radius only when it may be
          // the deepest yet.
          const double dist = std::sqrt(dist2);
          const double rj = rad[j];
          ContactGeometry g;
          g.n = d * (1.0 / dist);
          g.overlap = rsum - dist;
          const double r_min = std::min(ri, rj);
          if (g.overlap > worst.fraction * r_min && g.overlap / r_min > worst.fraction) worst = {g.overlap / r_min, i};
          const double m_sum = mass[i] + mass[j];
          const double inv_products = 1.0 / (rsum * m_sum);
          g.r_eff = ri * rj * m_sum * inv_products;
          g.radius_i = ri;
          g.radius_j = rj;
          g.m_eff = mass[i] * mass[j] * rsum * inv_products;
          g.lever_i = ri - 0.5 * g.overlap;
          g.lever_j = rj - 0.5 * g.overlap;
          g.v_rel = v[i] - v[j] + (g.lever_i * w[i] + g.lever_j * w[j]).cross(g.n);
          g.omega_i = w[i];
          g.omega_j = w[j];
          ContactResult r;
          evaluate_contact<Model>(g, pc, dt, h, r);
          const Vec3 f = -r.normal_force * g.n + r.tangential_force;
          const Vec3 nxft = g.n.cross(r.tangential_force);
          fi += f;
          ti += g.lever_i * nxft + r.rolling_torque_i;
          F[j] -= f;
          T[j] += g.lever_j * nxft + r.rolling_torque_j;
        }
        F[i] += fi;
        T[i] += ti;
      }
      worst_[t] = worst;
    }
  }

  OverlapRecord take_max_overlap() override {
    OverlapRecord out;
    for (OverlapRecord& w : worst_) {
      if (w.fraction > out.fraction) out = w;
      w = OverlapRecord{};
    }
    return out;
  }

  // The contact histories live in the neighbour list (saved with it); the engine keeps only the
  // deepest overlaps since the last guard check.
  void save_state(StateWriter& w, const std::string& prefix) const override { save_overlaps(w, prefix + ".worst", worst_); }
  void load_state(const StateReader& r, const std::string& prefix, size_t) override {
    worst_ = load_overlaps(r, prefix + ".worst");
  }

 private:
  const MaterialTable& materials_;
  CoefficientCache<Model> coefficients_;
  const Coefficients* table_ = nullptr;  // this step's, from coefficients_
  NeighborList& list_;
  std::vector<OverlapRecord> worst_;  // per thread, since the last guard check
  std::vector<double> reach_;         // cohesive models: per list entry, touching distance + reach
  long reach_build_ = -1, reach_materials_ = -1;
};

}  // namespace

std::unique_ptr<ForceEngine> make_pair_force_engine(const ContactModelSpec& spec, const MaterialTable& materials,
                                                    NeighborList& list) {
  return detail::dispatch_model(spec, [&](auto model) -> std::unique_ptr<ForceEngine> {
    return std::make_unique<PairForceEngine<decltype(model)>>(materials, list);
  });
}

}  // namespace tillage::dem
