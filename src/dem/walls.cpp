#include "dem/walls.h"

#include <algorithm>

#include "dem/engine_state.h"
#include "dem/contact_registry.h"

namespace tillage::dem {

void WallSet::restore(std::vector<PlaneWall> walls, std::vector<Vec3> reaction) {
  if (reaction.size() != walls.size()) throw ConfigError("walls: " + std::to_string(reaction.size()) + " reactions for " +
                                                         std::to_string(walls.size()) + " walls");
  walls_ = std::move(walls);
  reaction_ = std::move(reaction);
}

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

// Contact history is kept per wall. A static wall only ever touches the spheres within reach
// + skin at the last neighbour rebuild (none moves more than skin / 2 before the next one), so
// it keeps a sorted candidate list with history for those alone; a moving wall (compaction
// plate) scans every sphere and keeps history for all.
template <class Model>
class WallForceEngine final : public ForceEngine {
 public:
  using Coefficients = typename Model::Coefficients;
  WallForceEngine(const MaterialTable& materials, WallSet& walls) : materials_(materials), coefficients_(materials), walls_(walls) {}
  std::string name() const override { return "wall_force"; }

  void on_resize(size_t n) override {
    n_ = n;
    per_wall_.resize(walls_.size());
    for (size_t w = 0; w < walls_.size(); ++w)
      if (moving(w) && !per_wall_[w].full)
        to_full(per_wall_[w], n);
      else if (per_wall_[w].full)
        per_wall_[w].history.resize(n * Model::kHistory, 0.0);
  }

  void on_permute(const std::vector<uint32_t>& order, const std::vector<uint32_t>& new_of_old) override {
    for (size_t w = 0; w < per_wall_.size(); ++w) {
      PerWall& pw = per_wall_[w];
      if (pw.full) {
        std::vector<double> out(pw.history.size());
        for (size_t k = 0; k < order.size(); ++k)
          for (int s = 0; s < Model::kHistory; ++s)
            out[k * Model::kHistory + s] = pw.history[order[k] * Model::kHistory + s];
        pw.history.swap(out);
        continue;
      }
      // Renumber the candidates and restore their sort order, history alongside.
      std::vector<size_t> idx(pw.candidates.size());
      for (size_t k = 0; k < idx.size(); ++k) idx[k] = k;
      for (uint32_t& c : pw.candidates) c = new_of_old[c];
      std::sort(idx.begin(), idx.end(), [&](size_t a, size_t b) { return pw.candidates[a] < pw.candidates[b]; });
      std::vector<uint32_t> cand(idx.size());
      std::vector<double> hist(pw.history.size());
      for (size_t k = 0; k < idx.size(); ++k) {
        cand[k] = pw.candidates[idx[k]];
        for (int s = 0; s < Model::kHistory; ++s)
          hist[k * Model::kHistory + s] = pw.history[idx[k] * Model::kHistory + s];
      }
      pw.candidates.swap(cand);
      pw.history.swap(hist);
    }
  }

  void on_neighbor_rebuild(const Particles& p, double skin) override {
    const int nm = materials_.size();
    const Coefficients* table = coefficients_.refresh();
    per_wall_.resize(walls_.size());
    for (size_t w = 0; w < walls_.size(); ++w) {
      PerWall& pw = per_wall_[w];
      if (moving(w)) {
        if (!pw.full) to_full(pw, p.size());
        continue;
      }
      const PlaneWall& wall = walls_.wall(w);
      std::vector<uint32_t> cand;
      std::vector<double> hist;
      size_t old = 0;
      for (size_t i = 0; i < p.size(); ++i) {
        double reach = p.radius[i] + skin;
        if constexpr (Model::kReachesBeyondContact)
          reach += Model::reach(table[p.material[i] * nm + wall.material], p.radius[i]);
        if ((p.x[i] - wall.point).dot(wall.normal) >= reach) continue;
        cand.push_back(static_cast<uint32_t>(i));
        // Carry the history over, from the full array or from the previous candidate list.
        const double* src = nullptr;
        if (pw.full) {
          src = pw.history.data() + i * Model::kHistory;
        } else {
          while (old < pw.candidates.size() && pw.candidates[old] < i) ++old;
          if (old < pw.candidates.size() && pw.candidates[old] == i) src = pw.history.data() + old * Model::kHistory;
        }
        for (int s = 0; s < Model::kHistory; ++s) hist.push_back(src ? src[s] : 0.0);
      }
      pw.candidates.swap(cand);
      pw.history.swap(hist);
      pw.full = false;
    }
  }

  size_t bytes() const override {
    size_t b = 0;
    for (const auto& pw : per_wall_)
      b += pw.history.capacity() * sizeof(double) + pw.candidates.capacity() * sizeof(uint32_t);
    return b;
  }

  OverlapRecord take_max_overlap() override {
    const OverlapRecord out = worst_;
    worst_ = OverlapRecord{};
    return out;
  }

  void save_state(StateWriter& w, const std::string& prefix) const override {
    w.value(prefix + ".walls", static_cast<uint64_t>(per_wall_.size()));
    w.value(prefix + ".particles", static_cast<uint64_t>(n_));
    for (size_t k = 0; k < per_wall_.size(); ++k) {
      const std::string at = prefix + "." + std::to_string(k);
      w.value(at + ".full", static_cast<uint8_t>(per_wall_[k].full));
      w.array(at + ".candidates", per_wall_[k].candidates);
      w.array(at + ".history", per_wall_[k].history);
    }
    save_overlap(w, prefix + ".worst", worst_);
  }

  void load_state(const StateReader& r, const std::string& prefix, size_t particles) override {
    const uint64_t walls = r.get<uint64_t>(prefix + ".walls");
    n_ = r.get<uint64_t>(prefix + ".particles");
    if (walls != walls_.size() || n_ != particles)
      throw ConfigError(r.what() + ": " + prefix + " holds " + std::to_string(walls) + " walls and " + std::to_string(n_) +
                        " particles; the scene has " + std::to_string(walls_.size()) + " and " + std::to_string(particles));
    per_wall_.assign(walls, PerWall{});
    for (size_t k = 0; k < walls; ++k) {
      const std::string at = prefix + "." + std::to_string(k);
      PerWall& pw = per_wall_[k];
      pw.full = r.get<uint8_t>(at + ".full") != 0;
      r.array(at + ".candidates", pw.candidates);
      r.array(at + ".history", pw.history);
      bool sorted = true;
      for (size_t c = 0; c < pw.candidates.size(); ++c)
        sorted = sorted && pw.candidates[c] < particles && (c == 0 || pw.candidates[c - 1] < pw.candidates[c]);
      const size_t rows = pw.full ? particles : pw.candidates.size();
      if (!sorted || (pw.full && !pw.candidates.empty()) || pw.history.size() != rows * Model::kHistory)
        throw ConfigError(r.what() + " is corrupted: " + at + " does not fit " + std::to_string(particles) + " particles");
    }
    worst_ = load_overlap(r, prefix + ".worst");
  }

  void compute(StepContext& ctx) override {
    Particles& p = ctx.particles;
    if (n_ != p.size() || per_wall_.size() != walls_.size()) on_resize(p.size());
    const int nm = materials_.size();
    const Coefficients* table = coefficients_.refresh();
    for (size_t wi = 0; wi < walls_.size(); ++wi) {
      PlaneWall& wall = walls_.wall(wi);
      wall.point += wall.velocity * ctx.dt;
      PerWall& pw = per_wall_[wi];
      if (moving(wi) && !pw.full) to_full(pw, p.size());  // started moving mid-period
      const bool all = pw.full;
      const uint32_t* cand = pw.candidates.data();
      const long count = all ? static_cast<long>(p.size()) : static_cast<long>(pw.candidates.size());
      double* hist = pw.history.data();
      double rx = 0.0, ry = 0.0, rz = 0.0;
      std::vector<OverlapRecord> worst(static_cast<size_t>(omp_threads()));
#pragma omp parallel
      {
        OverlapRecord& mine = worst[static_cast<size_t>(omp_thread_id())];
#pragma omp for schedule(static) reduction(+ : rx, ry, rz)
        for (long k = 0; k < count; ++k) {
          const size_t i = all ? static_cast<size_t>(k) : cand[k];
          double* h = hist + static_cast<size_t>(k) * Model::kHistory;
          const double dist = (p.x[i] - wall.point).dot(wall.normal);
          const Coefficients& pc = table[p.material[i] * nm + wall.material];
          double reach = p.radius[i];
          if constexpr (Model::kReachesBeyondContact) reach += Model::reach(pc, p.radius[i]);
          if (dist >= reach) {
            for (int s = 0; s < Model::kHistory; ++s) h[s] = 0.0;
            continue;
          }
          ContactGeometry g;
          g.n = -wall.normal;
          g.overlap = p.radius[i] - dist;
          if (g.overlap / p.radius[i] > mine.fraction) mine = {g.overlap / p.radius[i], i};
          g.r_eff = p.radius[i];
          g.radius_i = p.radius[i];
          g.radius_j = 0.0;
          g.m_eff = p.mass[i];
          g.lever_i = dist;
          g.lever_j = 0.0;
          g.v_rel = p.v[i] - wall.velocity + g.lever_i * p.omega[i].cross(g.n);
          g.omega_i = p.omega[i];
          g.omega_j = Vec3::Zero();
          ContactResult r;
          evaluate_contact<Model>(g, pc, ctx.dt, h, r);
          const Vec3 f = -r.normal_force * g.n + r.tangential_force;
          p.force[i] += f;
          p.torque[i] += g.lever_i * g.n.cross(r.tangential_force) + r.rolling_torque_i;
          rx -= f.x();
          ry -= f.y();
          rz -= f.z();
        }
      }
      walls_.reaction()[wi] = Vec3(rx, ry, rz);
      for (const OverlapRecord& w : worst)  // thread order: deterministic
        if (w.fraction > worst_.fraction) worst_ = w;
    }
  }

 private:
  struct PerWall {
    bool full = true;                  // scan every sphere (moving wall, or before the first rebuild)
    std::vector<uint32_t> candidates;  // otherwise: sorted particle indices within reach + skin
    std::vector<double> history;       // aligned with candidates, or with all particles when full
  };
  bool moving(size_t w) const { return walls_.wall(w).velocity.squaredNorm() != 0.0; }
  static void to_full(PerWall& pw, size_t n) {
    std::vector<double> hist(n * Model::kHistory, 0.0);
    if (!pw.full)
      for (size_t k = 0; k < pw.candidates.size(); ++k)
        for (int s = 0; s < Model::kHistory; ++s)
          hist[pw.candidates[k] * Model::kHistory + s] = pw.history[k * Model::kHistory + s];
    pw.history.swap(hist);
    pw.candidates.clear();
    pw.full = true;
  }

  const MaterialTable& materials_;
  CoefficientCache<Model> coefficients_;
  WallSet& walls_;
  std::vector<PerWall> per_wall_;
  OverlapRecord worst_;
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
