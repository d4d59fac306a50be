// Experimental designs in coded units (-1 / 0 / +1, axial points at +-alpha), with the factor
// ranges that map them to natural units, and a seeded randomised run order.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace tillage::doe {

struct Factor {
  std::string name;
  double low = -1.0;   // natural value at coded -1
  double high = 1.0;   // natural value at coded +1
  double coded(double natural) const { return (natural - 0.5 * (low + high)) / (0.5 * (high - low)); }
  double natural(double coded) const { return 0.5 * (low + high) + coded * 0.5 * (high - low); }
};

struct Design {
  std::string kind;              // "full_factorial", "fractional_factorial", "plackett_burman", ...
  Eigen::MatrixXd coded;         // runs x factors
  std::vector<int> order;        // run order (indices into the rows), randomised when seeded
  int center_points = 0;
  double alpha = 1.0;            // axial distance (central composite)
  int rows() const { return static_cast<int>(coded.rows()); }
  // Natural values of every run for the given factors (one per column).
  Eigen::MatrixXd natural(const std::vector<Factor>& factors) const;
};

// 2^k runs in standard (Yates) order: factor 0 alternates fastest.
Design full_factorial(int k, int center_points = 0);
// 2^(k-p): the first k-p factors form a full factorial, each remaining factor is the product of
// the listed base factors (e.g. generators {{0,1,2}} makes factor 3 = ABC: a 2^(4-1), I = ABCD).
Design fractional_factorial(int k, const std::vector<std::vector<int>>& generators, int center_points = 0);
// Plackett-Burman screening design for N = 12, 20 or 24 runs (N - 1 columns; unused columns
// are the dummy factors), from the cyclic generator rows of Plackett & Burman (1946).
Design plackett_burman(int runs);
// Box-Behnken design for 3 to 7 factors (Box & Behnken 1960): +-1 on each factor pair (3-5
// factors) or on the blocks of a balanced incomplete block design (6, 7), the rest at 0.
Design box_behnken(int k, int center_points);
// Central composite design: 2^k factorial, 2k axial points at +-alpha, centre points.
// alpha = (2^k)^(1/4) (rotatable) or 1 (face centred).
enum class CcdType { rotatable, face_centred };
Design central_composite(int k, CcdType type, int center_points);

// Randomises the run order with a seeded generator (same seed, same order, on every platform).
void randomise(Design& d, unsigned seed);

}  // namespace tillage::doe
