#include "dem/bonds.h"

#include <algorithm>
#include <cmath>

#include "dem/bed_file.h"
#include "dem/neighbor_list.h"
#include "dem/state_archive.h"

namespace tillage::dem {

void BondParameters::validate() const {
  require_range("bonds.normal_stiffness", normal_stiffness, 0.0, 1e16);
  require_range("bonds.shear_stiffness", shear_stiffness, 0.0, 1e16);
  require_range("bonds.critical_normal_stress", critical_normal_stress, 0.0, 1e12);
  require_range("bonds.critical_shear_stress", critical_shear_stress, 0.0, 1e12);
  require_range("bonds.disc_radius", disc_radius, 0.0, 1.0);
  require_range("bonds.formation_ratio", formation_ratio, 0.5, 3.0);
  if (break_ratio != 0.0) {
    require_range("bonds.break_ratio", break_ratio, 0.5, 3.0);
    if (break_ratio < formation_ratio)
      throw ConfigError("bonds.break_ratio = " + std::to_string(break_ratio) + " is below bonds.formation_ratio = " +
                        std::to_string(formation_ratio) + ": a bond would end where it forms");
  }
}

BondEngine::BondEngine(BondParameters params) : params_(params) { params_.validate(); }

size_t BondEngine::form(const Particles& p, const Vec3& zone_lo, const Vec3& zone_hi) {
  const auto in_zone = [&](uint32_t i) { return (p.x[i].array() >= zone_lo.array()).all() && (p.x[i].array() < zone_hi.array()).all(); };
  double r_max = 0.0;
  for (double r : p.radius) r_max = std::max(r_max, r);
  // A neighbour list with a skin covering the formation gap finds all candidate pairs.
  const double gap = std::max(1e-12, (params_.formation_ratio - 1.0) * 2.0 * r_max);
  NeighborList list(gap + 1e-9, {}, periodic_);
  list.build(p, nullptr);
  size_t made = 0;
  for (uint32_t i = 0; i < list.size(); ++i) {
    for (uint32_t k = list.offsets()[i]; k < list.offsets()[i + 1]; ++k) {
      const uint32_t j = list.neighbors()[k];
      if (!in_zone(i) || !in_zone(j)) continue;
      const double lim = params_.formation_ratio * (p.radius[i] + p.radius[j]);
      Vec3 d = p.x[j] - p.x[i];
      d.y() = periodic_.wrap(d.y());
      if (d.squaredNorm() >= lim * lim) continue;
      Bond b;
      b.i = i;
      b.j = j;
      b.disc_radius = params_.disc_radius > 0.0 ? params_.disc_radius : std::min(p.radius[i], p.radius[j]);
      bonds_.push_back(b);
      ++made;
    }
  }
  formed_ += made;
  return made;
}

namespace {

// Bonds are worked in blocks, each step of a bond's arithmetic done for the whole block before the
// next: a bond's square roots and divisions then wait on no other (a bond alone is one long chain
// of them), and each bond's arithmetic is the same, operation for operation, as one at a time.
constexpr long kBondBlock = 32;

// A tangential vector carried into the current tangent plane (a rigid rotation): projected here,
// its length restored by scale_to_length once the block's square roots are taken.
[[gnu::always_inline]] inline void project(Vec3& a, const Vec3& n, double& len2, double& proj2) {
  len2 = a.squaredNorm();
  a -= a.dot(n) * n;
  proj2 = a.squaredNorm();
}
[[gnu::always_inline]] inline double scale_to_length(double len2, double proj2) { return proj2 > 0.0 ? std::sqrt(len2 / proj2) : 1.0; }

}  // namespace

struct BondEngine::BlockState {
  Vec3 d[kBondBlock], n[kBondBlock], vt[kBondBlock], wt[kBondBlock];
  double dist2[kBondBlock], vn[kBondBlock], wn[kBondBlock];
  // The carried vectors' squared lengths before and after projection, shear and bend interleaved.
  double len2[2 * kBondBlock], proj2[2 * kBondBlock], scale[2 * kBondBlock];
  bool live[kBondBlock];
};

void BondEngine::compute(StepContext& ctx) {
  const long nb = static_cast<long>(bonds_.size());
  const long blocks = (nb + kBondBlock - 1) / kBondBlock;
  ended_.resize(omp_threads());
  for (std::vector<EndedBond>& e : ended_) e.clear();  // also those of threads this team may not have
#pragma omp parallel
  {
    const int t = omp_thread_id();
    BlockState s;
#pragma omp for schedule(static)
    for (long blk = 0; blk < blocks; ++blk)
      compute_block(ctx, blk * kBondBlock, std::min(nb, (blk + 1) * kBondBlock), s, ctx.buffers.force(t), ctx.buffers.torque(t), ended_[t]);
  }
  remove_ended(ctx.particles, ctx.time);
}

void BondEngine::compute_block(StepContext& ctx, long lo, long hi, BlockState& s, Vec3* F, Vec3* T, std::vector<EndedBond>& ended) {
  const Particles& p = ctx.particles;
  const double dt = ctx.dt;
  const long m = hi - lo;
  for (long k = 0; k < m; ++k) {  // separation
    const Bond& b = bonds_[lo + k];
    const Vec3& xi = p.x[b.i];
    const Vec3& xj = p.x[b.j];
    // Component by component: a vector whose y is rewritten after it is formed is stored and
    // read back whole, which waits on the store.
    const Vec3 d(xj.x() - xi.x(), periodic_.wrap(xj.y() - xi.y()), xj.z() - xi.z());
    s.d[k] = d;
    s.dist2[k] = d.squaredNorm();
    s.live[k] = true;
    s.len2[2 * k] = s.len2[2 * k + 1] = 1.0;  // a separated bond's scales: 1
    s.proj2[2 * k] = s.proj2[2 * k + 1] = 0.0;
    if (params_.ends_with_contact) {
      const double apart = params_.separation_ratio() * (p.radius[b.i] + p.radius[b.j]);
      if (s.dist2[k] > apart * apart) {
        ended.push_back({static_cast<size_t>(lo + k), BreakCause::separation});
        s.live[k] = false;
      }
    }
  }
  for (long k = 0; k < m; ++k) s.n[k] = s.d[k] * (1.0 / std::sqrt(s.dist2[k]));
  for (long k = 0; k < m; ++k) {  // relative motion; the carried vectors projected
    if (!s.live[k]) continue;
    Bond& b = bonds_[lo + k];
    const Vec3& n = s.n[k];
    const Vec3 v_rel = p.v[b.i] - p.v[b.j] + (p.radius[b.i] * p.omega[b.i] + p.radius[b.j] * p.omega[b.j]).cross(n);
    const Vec3 w_rel = p.omega[b.i] - p.omega[b.j];
    s.vn[k] = v_rel.dot(n);
    s.vt[k] = v_rel - s.vn[k] * n;
    s.wn[k] = w_rel.dot(n);
    s.wt[k] = w_rel - s.wn[k] * n;
    project(b.shear_force, n, s.len2[2 * k], s.proj2[2 * k]);
    project(b.bend_moment, n, s.len2[2 * k + 1], s.proj2[2 * k + 1]);
  }
  for (long k = 0; k < 2 * m; ++k) s.scale[k] = scale_to_length(s.len2[k], s.proj2[k]);
  for (long k = 0; k < m; ++k)
    if (s.live[k]) load_and_apply(p, lo + k, dt, s.n[k], s.vn[k], s.vt[k], s.wn[k], s.wt[k], s.scale[2 * k], s.scale[2 * k + 1], F, T, ended);
}

// The bond's loads stepped (its carried vectors rescaled first), its break tests, and its force
// and moments on both particles.
void BondEngine::load_and_apply(const Particles& p, long bi, double dt, const Vec3& n, double vn, const Vec3& vt, double wn,
                                const Vec3& wt, double shear_scale, double bend_scale, Vec3* F, Vec3* T,
                                std::vector<EndedBond>& ended) {
  Bond& b = bonds_[bi];
  b.shear_force *= shear_scale;
  b.bend_moment *= bend_scale;
  const double rb = b.disc_radius;
  const double area = kPi * rb * rb;
  const double inertia = 0.25 * area * rb * rb;
  const double polar = 2.0 * inertia;
  const double inv_area = 1.0 / area;
  const double bend_per_moment = 4.0 * kPi * rb * inv_area * inv_area;  // rb / I = 4 / (pi rb^3)
  b.normal_force += params_.normal_stiffness * area * vn * dt;
  b.shear_force -= params_.shear_stiffness * area * vt * dt;
  b.twist_moment -= params_.shear_stiffness * polar * wn * dt;
  b.bend_moment -= params_.normal_stiffness * inertia * wt * dt;
  // sigma = -Fn / A + |Mb| rb / I > critical, tau = |Fs| / A + |Mt| rb / J > critical, each
  // tested on squares: the norms' square roots are not needed.
  const double tension_left = params_.critical_normal_stress + b.normal_force * inv_area;  // for |Mb| rb / I
  if (tension_left < 0.0 || b.bend_moment.squaredNorm() * bend_per_moment * bend_per_moment > tension_left * tension_left) {
    ended.push_back({static_cast<size_t>(bi), BreakCause::tension});
    return;
  }
  const double shear_left = params_.critical_shear_stress - std::fabs(b.twist_moment) * 0.5 * bend_per_moment;  // rb / J = rb / (2 I)
  if (shear_left < 0.0 || b.shear_force.squaredNorm() * inv_area * inv_area > shear_left * shear_left) {
    ended.push_back({static_cast<size_t>(bi), BreakCause::shear});
    return;
  }
  const Vec3 f = -b.normal_force * n + b.shear_force;
  const Vec3 nxf = n.cross(b.shear_force);
  const Vec3 m = b.twist_moment * n + b.bend_moment;
  F[b.i] += f;
  F[b.j] -= f;
  T[b.i] += p.radius[b.i] * nxf + m;
  T[b.j] += p.radius[b.j] * nxf - m;
}

// Removes this step's ended bonds and records their breaks, in bond order (the record is the same
// at any thread count). Most steps end none; the bonds before the first that ended stay in place.
void BondEngine::remove_ended(const Particles& p, double time) {
  ended_all_.clear();
  for (const std::vector<EndedBond>& e : ended_) ended_all_.insert(ended_all_.end(), e.begin(), e.end());
  if (ended_all_.empty()) return;
  std::sort(ended_all_.begin(), ended_all_.end(), [](const EndedBond& a, const EndedBond& b) { return a.index < b.index; });
  size_t keep = ended_all_.front().index, next = 0;
  for (size_t bi = keep; bi < bonds_.size(); ++bi) {
    if (next < ended_all_.size() && ended_all_[next].index == bi) {
      const Bond& b = bonds_[bi];
      Vec3 d = p.x[b.j] - p.x[b.i];
      d.y() = periodic_.wrap(d.y());
      breaks_.push_back({p.id[b.i], p.id[b.j], time, ended_all_[next].cause, p.x[b.i] + 0.5 * d});
      ++next;
    } else {
      bonds_[keep++] = bonds_[bi];
    }
  }
  bonds_.resize(keep);
}

void BondEngine::on_permute(const std::vector<uint32_t>&, const std::vector<uint32_t>& new_of_old) {
  for (Bond& b : bonds_) {
    b.i = new_of_old[b.i];
    b.j = new_of_old[b.j];
  }
}

void BondEngine::save_state(StateWriter& w, const std::string& prefix) const {
  ByteWriter b;
  put_bonds(b, bonds_);
  w.blob(prefix + ".bonds", std::move(b));
  ByteWriter k;
  k.put<uint64_t>(breaks_.size());
  for (const BondBreak& x : breaks_) {
    k.put(x.id_i);
    k.put(x.id_j);
    k.put(x.time);
    k.put(static_cast<uint8_t>(x.cause));
    k.put(x.position);
  }
  w.blob(prefix + ".breaks", std::move(k));
  w.value(prefix + ".formed", static_cast<uint64_t>(formed_));
}

void BondEngine::load_state(const StateReader& r, const std::string& prefix, size_t particles) {
  ByteReader b = r.blob(prefix + ".bonds");
  std::vector<Bond> bonds = get_bonds(b);
  r.finished(b);
  for (const Bond& x : bonds)
    if (x.i >= particles || x.j >= particles || x.i == x.j)
      throw ConfigError(r.what() + " is corrupted: a bond between particles " + std::to_string(x.i) + " and " + std::to_string(x.j));
  ByteReader k = r.blob(prefix + ".breaks");
  const uint64_t n = k.get<uint64_t>();
  if (n > k.remaining() / (8 + 8 + 1 + sizeof(Vec3))) throw ConfigError(k.what() + " is corrupted: " + std::to_string(n) + " breaks");
  std::vector<BondBreak> breaks(n);
  for (BondBreak& x : breaks) {
    x.id_i = k.get<uint32_t>();
    x.id_j = k.get<uint32_t>();
    x.time = k.get<double>();
    const uint8_t cause = k.get<uint8_t>();
    if (cause > static_cast<uint8_t>(BreakCause::separation)) throw ConfigError(k.what() + " is corrupted: break cause " + std::to_string(cause));
    x.cause = static_cast<BreakCause>(cause);
    x.position = k.get<Vec3>();
  }
  r.finished(k);
  bonds_ = std::move(bonds);
  breaks_ = std::move(breaks);
  formed_ = r.get<uint64_t>(prefix + ".formed");
}

size_t BondEngine::bytes() const { return bonds_.capacity() * sizeof(Bond) + breaks_.capacity() * sizeof(BondBreak); }

double BondEngine::max_stiffness(const Particles&) const {
  double k = 0.0;
  for (const Bond& b : bonds_)
    k = std::max(k, std::max(params_.normal_stiffness, params_.shear_stiffness) * kPi * b.disc_radius * b.disc_radius);
  return k;
}

}  // namespace tillage::dem
