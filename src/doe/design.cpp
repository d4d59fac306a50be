#include "doe/design.h"

#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "dem/types.h"

namespace tillage::doe {

using dem::ConfigError;

namespace {

void default_order(Design& d) {
  d.order.resize(d.coded.rows());
  for (int i = 0; i < d.coded.rows(); ++i) d.order[i] = i;
}

void append_centers(Design& d, int n) {
  if (n < 0) throw ConfigError("center_points = " + std::to_string(n) + " must be >= 0");
  const Eigen::Index r = d.coded.rows();
  d.coded.conservativeResize(r + n, d.coded.cols());
  d.coded.bottomRows(n).setZero();
  d.center_points = n;
}

}  // namespace

Eigen::MatrixXd Design::natural(const std::vector<Factor>& factors) const {
  if (static_cast<Eigen::Index>(factors.size()) != coded.cols())
    throw ConfigError("design has " + std::to_string(coded.cols()) + " factors, " + std::to_string(factors.size()) +
                      " factor ranges given");
  Eigen::MatrixXd out(coded.rows(), coded.cols());
  for (Eigen::Index i = 0; i < coded.rows(); ++i)
    for (Eigen::Index j = 0; j < coded.cols(); ++j) out(i, j) = factors[j].natural(coded(i, j));
  return out;
}

Design full_factorial(int k, int center_points) {
  if (k < 1 || k > 20) throw ConfigError("full factorial: factors = " + std::to_string(k) + "; allowed [1, 20]");
  Design d;
  d.kind = "full_factorial";
  const int n = 1 << k;
  d.coded.resize(n, k);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < k; ++j) d.coded(i, j) = (i >> j) & 1 ? 1.0 : -1.0;
  append_centers(d, center_points);
  default_order(d);
  return d;
}

Design fractional_factorial(int k, const std::vector<std::vector<int>>& generators, int center_points) {
  const int base = k - static_cast<int>(generators.size());
  if (base < 2) throw ConfigError("fractional factorial: needs at least 2 base factors");
  Design d = full_factorial(base, 0);
  d.kind = "fractional_factorial";
  d.coded.conservativeResize(d.coded.rows(), k);
  for (size_t g = 0; g < generators.size(); ++g) {
    for (int f : generators[g])
      if (f < 0 || f >= base)
        throw ConfigError("fractional factorial: generator factor " + std::to_string(f) + " is not a base factor [0, " +
                          std::to_string(base - 1) + "]");
    for (Eigen::Index i = 0; i < d.coded.rows(); ++i) {
      double v = 1.0;
      for (int f : generators[g]) v *= d.coded(i, f);
      d.coded(i, base + static_cast<int>(g)) = v;
    }
  }
  append_centers(d, center_points);
  default_order(d);
  return d;
}

Design plackett_burman(int runs) {
  // First rows of Plackett & Burman (1946); the other rows are cyclic shifts, the last all minus.
  std::string gen;
  if (runs == 12) gen = "++-+++---+-";
  else if (runs == 20) gen = "++--++++-+-+----++-";
  else if (runs == 24) gen = "+++++-+-++--++--+-+----";
  else throw ConfigError("plackett_burman: runs = " + std::to_string(runs) + "; allowed 12, 20, 24");
  Design d;
  d.kind = "plackett_burman";
  const int k = runs - 1;
  d.coded.resize(runs, k);
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j) d.coded(i, j) = gen[(j - i + k) % k] == '+' ? 1.0 : -1.0;
  d.coded.row(k).setConstant(-1.0);
  default_order(d);
  return d;
}

Design box_behnken(int k, int center_points) {
  std::vector<std::vector<int>> blocks;
  if (k >= 3 && k <= 5) {
    for (int a = 0; a < k; ++a)
      for (int b = a + 1; b < k; ++b) blocks.push_back({a, b});
  } else if (k == 6) {
    blocks = {{0, 1, 3}, {1, 2, 4}, {2, 3, 5}, {0, 3, 4}, {1, 4, 5}, {0, 2, 5}};
  } else if (k == 7) {
    blocks = {{3, 4, 5}, {0, 5, 6}, {1, 4, 6}, {0, 1, 3}, {2, 3, 6}, {0, 2, 4}, {1, 2, 5}};
  } else {
    throw ConfigError("box_behnken: factors = " + std::to_string(k) + "; allowed [3, 7]");
  }
  Design d;
  d.kind = "box_behnken";
  std::vector<Eigen::VectorXd> rows;
  for (const auto& blk : blocks) {
    const int m = static_cast<int>(blk.size());
    for (int s = 0; s < (1 << m); ++s) {
      Eigen::VectorXd r = Eigen::VectorXd::Zero(k);
      for (int q = 0; q < m; ++q) r(blk[q]) = (s >> (m - 1 - q)) & 1 ? 1.0 : -1.0;
      rows.push_back(r);
    }
  }
  d.coded.resize(static_cast<Eigen::Index>(rows.size()), k);
  for (size_t i = 0; i < rows.size(); ++i) d.coded.row(static_cast<Eigen::Index>(i)) = rows[i].transpose();
  append_centers(d, center_points);
  default_order(d);
  return d;
}

Design central_composite(int k, CcdType type, int center_points) {
  if (k < 2 || k > 10) throw ConfigError("central_composite: factors = " + std::to_string(k) + "; allowed [2, 10]");
  Design d = full_factorial(k, 0);
  d.kind = type == CcdType::rotatable ? "central_composite_rotatable" : "central_composite_face_centred";
  d.alpha = type == CcdType::rotatable ? std::pow(std::pow(2.0, k), 0.25) : 1.0;
  const Eigen::Index f = d.coded.rows();
  d.coded.conservativeResize(f + 2 * k, k);
  d.coded.bottomRows(2 * k).setZero();
  for (int j = 0; j < k; ++j) {
    d.coded(f + 2 * j, j) = d.alpha;
    d.coded(f + 2 * j + 1, j) = -d.alpha;
  }
  append_centers(d, center_points);
  default_order(d);
  return d;
}

void randomise(Design& d, unsigned seed) {
  // splitmix64 + Fisher-Yates: fully specified here, unlike std::shuffle's distribution.
  uint64_t state = seed + 0x9E3779B97F4A7C15ull;
  auto next = [&] {
    uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  };
  default_order(d);
  for (int i = d.rows() - 1; i > 0; --i) {
    const int j = static_cast<int>(next() % static_cast<uint64_t>(i + 1));
    std::swap(d.order[i], d.order[j]);
  }
}

}  // namespace tillage::doe
