#include "doe/optimize.h"

#include <algorithm>
#include <cmath>

#include "dem/types.h"

namespace tillage::doe {

double Goal::desirability(double y) const {
  switch (kind) {
    case Kind::maximize:
      if (y <= lower) return 0.0;
      if (y >= upper) return 1.0;
      return std::pow((y - lower) / (upper - lower), weight);
    case Kind::minimize:
      if (y >= upper) return 0.0;
      if (y <= lower) return 1.0;
      return std::pow((upper - y) / (upper - lower), weight);
    case Kind::target:
      if (y < lower || y > upper) return 0.0;
      if (y <= target) return target > lower ? std::pow((y - lower) / (target - lower), weight) : 1.0;
      return upper > target ? std::pow((upper - y) / (upper - target), weight) : 1.0;
  }
  return 0.0;
}

namespace {

double overall(const std::vector<Fit>& fits, const std::vector<Goal>& goals, const Eigen::VectorXd& x, double bound) {
  if ((x.array().abs() > bound + 1e-12).any()) return -1.0;
  double log_sum = 0.0, weights = 0.0;
  for (size_t r = 0; r < fits.size(); ++r) {
    const double d = goals[r].desirability(fits[r].predict(x));
    if (d <= 0.0) return 0.0;
    log_sum += goals[r].importance * std::log(d);
    weights += goals[r].importance;
  }
  return std::exp(log_sum / weights);
}

// Nelder-Mead maximisation; points outside the box score -1.
Eigen::VectorXd nelder_mead(const std::vector<Fit>& fits, const std::vector<Goal>& goals, Eigen::VectorXd start,
                            double bound) {
  const int k = static_cast<int>(start.size());
  std::vector<Eigen::VectorXd> s(k + 1, start);
  for (int i = 0; i < k; ++i) s[i + 1](i) += (start(i) > 0 ? -0.1 : 0.1) * bound;
  std::vector<double> v(k + 1);
  for (int i = 0; i <= k; ++i) v[i] = overall(fits, goals, s[i], bound);
  for (int it = 0; it < 2000; ++it) {
    std::vector<int> idx(k + 1);
    for (int i = 0; i <= k; ++i) idx[i] = i;
    std::sort(idx.begin(), idx.end(), [&](int a, int b) { return v[a] > v[b]; });
    const int best = idx[0], worst = idx[k], second = idx[k - 1];
    if (std::fabs(v[best] - v[worst]) < 1e-12 && (s[best] - s[worst]).norm() < 1e-9) break;
    Eigen::VectorXd c = Eigen::VectorXd::Zero(k);
    for (int i = 0; i <= k; ++i)
      if (i != worst) c += s[i];
    c /= k;
    const Eigen::VectorXd r = c + (c - s[worst]);
    const double vr = overall(fits, goals, r, bound);
    if (vr > v[best]) {
      const Eigen::VectorXd e = c + 2.0 * (c - s[worst]);
      const double ve = overall(fits, goals, e, bound);
      if (ve > vr) { s[worst] = e; v[worst] = ve; }
      else { s[worst] = r; v[worst] = vr; }
    } else if (vr > v[second]) {
      s[worst] = r;
      v[worst] = vr;
    } else {
      const Eigen::VectorXd ct = c + 0.5 * (s[worst] - c);
      const double vc = overall(fits, goals, ct, bound);
      if (vc > v[worst]) {
        s[worst] = ct;
        v[worst] = vc;
      } else {
        for (int i = 0; i <= k; ++i)
          if (i != best) {
            s[i] = s[best] + 0.5 * (s[i] - s[best]);
            v[i] = overall(fits, goals, s[i], bound);
          }
      }
    }
  }
  int best = 0;
  for (int i = 1; i <= k; ++i)
    if (v[i] > v[best]) best = i;
  return s[best];
}

}  // namespace

Optimum optimise(const std::vector<Fit>& fits, const std::vector<Goal>& goals, int k, double bound) {
  if (fits.empty() || fits.size() != goals.size()) throw dem::ConfigError("optimise: one goal per response is needed");
  if (k < 1 || k > 10) throw dem::ConfigError("optimise: factors must be in [1, 10]");
  const int levels = k <= 3 ? 21 : (k <= 5 ? 9 : 5);
  long total = 1;
  for (int i = 0; i < k; ++i) total *= levels;
  std::vector<std::pair<double, Eigen::VectorXd>> grid;
  Eigen::VectorXd x(k);
  for (long g = 0; g < total; ++g) {
    long rem = g;
    for (int i = 0; i < k; ++i) {
      x(i) = -bound + 2.0 * bound * static_cast<double>(rem % levels) / (levels - 1);
      rem /= levels;
    }
    grid.emplace_back(overall(fits, goals, x, bound), x);
  }
  std::stable_sort(grid.begin(), grid.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  Optimum best;
  best.desirability = -1.0;
  for (size_t s = 0; s < std::min<size_t>(5, grid.size()); ++s) {
    const Eigen::VectorXd r = nelder_mead(fits, goals, grid[s].second, bound);
    const double d = overall(fits, goals, r, bound);
    if (d > best.desirability) {
      best.desirability = d;
      best.coded = r;
    }
  }
  for (const Fit& f : fits) best.responses.push_back(f.predict(best.coded));
  return best;
}

}  // namespace tillage::doe

namespace tillage::doe {

std::pair<double, double> predicted_range(const Fit& fit, int factors, double bound) {
  // Maximise and minimise the prediction itself: a desirability that is linear over a range
  // wider than any prediction has its optimum where the prediction is extreme.
  const double span = 10.0 * (fit.coefficients.cwiseAbs().sum() + 1.0);
  Goal up, down;
  up.kind = Goal::Kind::maximize;
  up.lower = -span;
  up.upper = span;
  down.kind = Goal::Kind::minimize;
  down.lower = -span;
  down.upper = span;
  const Optimum a = optimise({fit}, {up}, factors, bound);
  const Optimum b = optimise({fit}, {down}, factors, bound);
  return {b.responses[0], a.responses[0]};
}

}  // namespace tillage::doe
