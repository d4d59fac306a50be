#include "metrics/tillage_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "dem/neighbor_list.h"

namespace tillage::metrics {

namespace {
bool inside(const dem::Vec3& x, const Box& b) {
  return (x.array() >= b.lo.array()).all() && (x.array() < b.hi.array()).all();
}
}  // namespace

double particle_volume_in_box(const dem::Particles& p, const Box& box) {
  double v = 0.0;
  for (size_t i = 0; i < p.size(); ++i)
    if (inside(p.x[i], box)) v += 4.0 / 3.0 * dem::kPi * p.radius[i] * p.radius[i] * p.radius[i];
  return v;
}

double soil_fall_rate_pct(double before, double after) {
  if (!(before > 0)) throw dem::ConfigError("soil fall rate: the furrow box held no soil before tillage");
  return 100.0 * after / before;
}

double layer_inversion_pct(const dem::Particles& p, int layer, const Box& origin, double surface, double depth) {
  size_t n = 0, below = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    if (p.layer[i] != layer || !inside(p.x0[i], origin)) continue;
    ++n;
    if (p.x[i].z() < surface - depth) ++below;
  }
  if (n == 0) throw dem::ConfigError("inversion: no particle of layer " + std::to_string(layer) + " started in the box");
  return 100.0 * below / n;
}

double crushing_rate_pct(const dem::Particles& p, const std::vector<char>& broken, const Box& zone) {
  if (broken.size() != p.size()) throw dem::ConfigError("crushing rate: one broken flag per particle needed");
  size_t n = 0, b = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    if (!inside(p.x0[i], zone)) continue;
    ++n;
    if (broken[i]) ++b;
  }
  if (n == 0) throw dem::ConfigError("crushing rate: no particle in the work zone");
  return 100.0 * b / n;
}

double bond_breakage_pct(const dem::Particles& p, const std::vector<IndexPair>& intact, const std::vector<IndexPair>& broken,
                         const Box& zone) {
  const auto in_zone = [&](const IndexPair& b) {
    if (b.first >= p.size() || b.second >= p.size()) throw dem::ConfigError("bond breakage: a bond names a particle not in the set");
    return inside(p.x0[b.first], zone) && inside(p.x0[b.second], zone);
  };
  const auto n_broken = static_cast<size_t>(std::count_if(broken.begin(), broken.end(), in_zone));
  const auto n = n_broken + static_cast<size_t>(std::count_if(intact.begin(), intact.end(), in_zone));
  if (n == 0) throw dem::ConfigError("bond breakage: no bond in the work zone");
  return 100.0 * n_broken / n;
}

double slab_standard_error(const Box& zone, int slabs, const std::function<double(const Box&)>& rate) {
  if (slabs < 2) throw dem::ConfigError("slab error: an error bar needs at least 2 slabs");
  std::vector<double> rates;
  for (int k = 0; k < slabs; ++k) {
    Box slab = zone;
    slab.lo.x() = zone.lo.x() + (zone.hi.x() - zone.lo.x()) * k / slabs;
    slab.hi.x() = zone.lo.x() + (zone.hi.x() - zone.lo.x()) * (k + 1) / slabs;
    rates.push_back(rate(slab));
  }
  return standard_error(rates);
}

double bond_breakage_sem_pct(const dem::Particles& p, const std::vector<IndexPair>& intact,
                             const std::vector<IndexPair>& broken, const Box& zone, int slabs) {
  return slab_standard_error(zone, slabs, [&](const Box& slab) { return bond_breakage_pct(p, intact, broken, slab); });
}

double mean(const std::vector<double>& v) {
  if (v.empty()) throw dem::ConfigError("mean of no samples");
  double s = 0.0;
  for (double x : v) s += x;
  return s / v.size();
}

double sample_std(const std::vector<double>& v) {
  if (v.size() < 2) throw dem::ConfigError("a standard deviation needs at least two samples");
  const double m = mean(v);
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / (v.size() - 1));
}

double stability_pct(const std::vector<double>& v) {
  const double m = mean(v);
  if (!(std::fabs(m) > 0)) throw dem::ConfigError("stability of samples with a zero mean");
  return 100.0 * (1.0 - sample_std(v) / std::fabs(m));
}

double standard_error(const std::vector<double>& v) { return sample_std(v) / std::sqrt(static_cast<double>(v.size())); }

namespace {
// Means of the last batches * (n / batches) values in `batches` consecutive batches.
std::vector<double> batch_means(const std::vector<double>& v, int batches) {
  if (batches < 2) throw dem::ConfigError("batch_means_sem: at least two batches, got " + std::to_string(batches));
  const size_t b = v.size() / static_cast<size_t>(batches);
  if (b == 0)
    throw dem::ConfigError("batch_means_sem: " + std::to_string(v.size()) + " samples do not fill " + std::to_string(batches) + " batches");
  const size_t skip = v.size() - b * batches;
  std::vector<double> means(batches, 0.0);
  for (int k = 0; k < batches; ++k) {
    for (size_t j = 0; j < b; ++j) means[k] += v[skip + k * b + j];
    means[k] /= static_cast<double>(b);
  }
  return means;
}
}  // namespace

double batch_means_sem(const std::vector<double>& v, int batches) { return standard_error(batch_means(v, batches)); }

double trend_slope(const std::vector<double>& t, const std::vector<double>& v) {
  if (t.size() != v.size() || t.size() < 2)
    throw dem::ConfigError("trend_slope: " + std::to_string(t.size()) + " times for " + std::to_string(v.size()) + " values");
  const double tm = mean(t), vm = mean(v);
  double stt = 0.0, stv = 0.0;
  for (size_t i = 0; i < t.size(); ++i) {
    stt += (t[i] - tm) * (t[i] - tm);
    stv += (t[i] - tm) * (v[i] - vm);
  }
  if (stt == 0.0) throw dem::ConfigError("trend_slope: all samples at one time");
  return stv / stt;
}

double batch_means_sem_about_trend(const std::vector<double>& t, const std::vector<double>& v, int batches) {
  if (batches < 3) throw dem::ConfigError("batch_means_sem_about_trend: at least three batches, got " + std::to_string(batches));
  if (t.size() != v.size())
    throw dem::ConfigError("batch_means_sem_about_trend: " + std::to_string(t.size()) + " times for " + std::to_string(v.size()) + " values");
  const std::vector<double> tau = batch_means(t, batches), m = batch_means(v, batches);
  const double slope = trend_slope(tau, m), tm = mean(tau), mm = mean(m);
  double ss = 0.0;
  for (int k = 0; k < batches; ++k) {
    const double r = m[k] - (mm + slope * (tau[k] - tm));
    ss += r * r;
  }
  return std::sqrt(ss / ((batches - 2.0) * batches));
}

std::vector<double> samples_within(const std::vector<double>& profile, double y_lo, double spacing, double lo, double hi) {
  std::vector<double> out;
  for (size_t k = 0; k < profile.size(); ++k) {
    const double y = y_lo + spacing * static_cast<double>(k);
    if (std::isfinite(profile[k]) && y >= lo - 1e-9 && y <= hi + 1e-9) out.push_back(profile[k]);
  }
  return out;
}

std::vector<char> resting_on_bed(const dem::Particles& p, double floor_z, double slack, const dem::PeriodicY& periodic) {
  if (!(slack >= 0.0 && slack <= 1.0)) throw dem::ConfigError("resting_on_bed: slack must lie in [0, 1]");
  if (!std::isfinite(floor_z)) throw dem::ConfigError("resting_on_bed: floor_z must be finite");
  const size_t n = p.size();
  std::vector<char> out(n, 0);
  if (n == 0) return out;
  double r_max = 0.0;
  for (double r : p.radius) r_max = std::max(r_max, r);
  // The engine's own cell grid finds the candidate pairs: its skin covers the slack.
  dem::NeighborList candidates(std::max(2.0 * r_max * slack, 1e-9 * r_max), {}, periodic);
  candidates.build(p, nullptr);
  std::vector<uint32_t> parent(n);
  for (size_t i = 0; i < n; ++i) parent[i] = static_cast<uint32_t>(i);
  auto root = [&](uint32_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  auto link = [&](uint32_t i, uint32_t j) {
    const uint32_t a = root(i), b = root(j);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  };
  const auto& offsets = candidates.offsets();
  const auto& neighbors = candidates.neighbors();
  for (uint32_t i = 0; i < n; ++i)
    for (uint32_t k = offsets[i]; k < offsets[i + 1]; ++k) {
      const uint32_t j = neighbors[k];
      const double reach = (1.0 + slack) * (p.radius[i] + p.radius[j]);
      dem::Vec3 d = p.x[i] - p.x[j];
      d.y() = periodic.wrap(d.y());
      if (d.squaredNorm() < reach * reach) link(i, j);
    }
  // The list leaves out the pairs inside a rigid clump; a clump is one body.
  std::unordered_map<int32_t, uint32_t> first_of_clump;
  for (uint32_t i = 0; i < n; ++i)
    if (p.clump[i] >= 0) link(i, first_of_clump.emplace(p.clump[i], i).first->second);
  std::vector<char> on_floor(n, 0);
  for (size_t i = 0; i < n; ++i)
    if (p.x[i].z() - p.radius[i] <= floor_z + slack * p.radius[i]) on_floor[root(static_cast<uint32_t>(i))] = 1;
  for (size_t i = 0; i < n; ++i) out[i] = on_floor[root(static_cast<uint32_t>(i))];
  return out;
}

std::vector<double> surface_profile(const dem::Particles& p, double x, double half_width, double y_lo, double y_hi, int count,
                                    const std::vector<char>* on_bed) {
  if (count < 2) throw dem::ConfigError("surface_profile: at least two samples");
  if (on_bed && on_bed->size() != p.size()) throw dem::ConfigError("surface_profile: on_bed must flag every particle");
  const double spacing = (y_hi - y_lo) / (count - 1);
  std::vector<double> h(count, -std::numeric_limits<double>::infinity());
  for (size_t i = 0; i < p.size(); ++i) {
    if (on_bed && !(*on_bed)[i]) continue;
    if (std::fabs(p.x[i].x() - x) > half_width) continue;
    const long k = std::lround((p.x[i].y() - y_lo) / spacing);
    if (k < 0 || k >= count || std::fabs(p.x[i].y() - (y_lo + k * spacing)) > 0.5 * spacing) continue;
    h[k] = std::max(h[k], p.x[i].z() + p.radius[i]);
  }
  for (double& v : h)
    if (!std::isfinite(v)) v = std::numeric_limits<double>::quiet_NaN();
  return h;
}

HeightGrid height_grid(const std::vector<dem::Vec3>& c, const std::vector<double>& r, double cell) {
  if (c.size() != r.size()) throw dem::ConfigError("height_grid: one radius per centre");
  if (!(cell > 0)) throw dem::ConfigError("height_grid: cell must be > 0 m");
  HeightGrid g;
  g.cell = cell;
  if (c.empty()) return g;
  dem::Vec3 lo = c[0], hi = c[0];
  for (const auto& x : c) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  g.x0 = std::floor(lo.x() / cell) * cell;
  g.y0 = std::floor(lo.y() / cell) * cell;
  g.nx = static_cast<int>(std::floor((hi.x() - g.x0) / cell)) + 1;
  g.ny = static_cast<int>(std::floor((hi.y() - g.y0) / cell)) + 1;
  g.height.assign(static_cast<size_t>(g.nx) * g.ny, -std::numeric_limits<double>::infinity());
  for (size_t k = 0; k < c.size(); ++k) {
    const int i = std::min(g.nx - 1, static_cast<int>((c[k].x() - g.x0) / cell));
    const int j = std::min(g.ny - 1, static_cast<int>((c[k].y() - g.y0) / cell));
    double& h = g.height[static_cast<size_t>(j) * g.nx + i];
    h = std::max(h, c[k].z() + r[k]);
  }
  for (double& h : g.height)
    if (!std::isfinite(h)) h = std::numeric_limits<double>::quiet_NaN();
  return g;
}

}  // namespace tillage::metrics
