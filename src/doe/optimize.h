// Derringer-Suich desirability over one or more fitted responses inside the coded design box.
#pragma once

#include <string>
#include <vector>

#include "doe/model.h"

namespace tillage::doe {

struct Goal {
  enum class Kind { maximize, minimize, target } kind = Kind::maximize;
  double lower = 0.0, upper = 1.0;  // acceptable range of the response
  double target = 0.0;              // for Kind::target
  double weight = 1.0;              // shape exponent
  double importance = 1.0;          // exponent in the weighted geometric mean
  double desirability(double y) const;
};

struct Optimum {
  Eigen::VectorXd coded;
  std::vector<double> responses;
  double desirability = 0.0;
};

// Maximises the overall desirability over the box [-bound, bound]^k: a grid search followed by a
// Nelder-Mead refinement from the best grid points (deterministic).
Optimum optimise(const std::vector<Fit>& fits, const std::vector<Goal>& goals, int factors, double bound = 1.0);
// Smallest and largest prediction of a fit over the box (the default limits of a goal, so that
// "maximise" means the model's own maximum rather than a plateau at the best observed run).
std::pair<double, double> predicted_range(const Fit& fit, int factors, double bound = 1.0);

}  // namespace tillage::doe
