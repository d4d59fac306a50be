// Polynomial response-surface models in coded units, least squares by QR, and the ANOVA the
// papers report from Design-Expert: partial (type III) sums of squares per term, lack of fit
// against pure error from replicated points, R2, adjusted and predicted R2, CV % and adequate
// precision; backward removal of non-significant terms; two-level main effects.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace tillage::doe {

// A model term: the factor indices multiplied together (empty: intercept; {i, i}: square).
struct Term {
  std::vector<int> factors;
  bool operator==(const Term& o) const { return factors == o.factors; }
};

enum class ModelKind { linear, interaction, quadratic };
ModelKind parse_model_kind(const std::string& name);  // "linear", "interaction", "quadratic"
std::vector<Term> model_terms(ModelKind kind, int factors);
// intercept, f, f*g, f^2 (names in factor order), the keys of the JSON interface.
std::string term_name(const Term& t, const std::vector<std::string>& factor_names);

struct AnovaRow {
  std::string source;
  double ss = 0.0, df = 0.0, ms = 0.0, f = 0.0, p = 1.0;
};

struct Fit {
  std::vector<Term> terms;
  std::vector<std::string> names;
  Eigen::VectorXd coefficients;     // coded units, same order as terms
  Eigen::VectorXd standard_errors;
  std::vector<AnovaRow> term_anova;  // one per non-intercept term
  AnovaRow model, residual, lack_of_fit, pure_error, total;
  double r2 = 0, r2_adj = 0, r2_pred = 0, cv_pct = 0, adequate_precision = 0, mean = 0, std_dev = 0, press = 0;
  double predict(const Eigen::VectorXd& coded) const;
  double coefficient(const std::string& name) const;  // throws if the term is not in the model
};

// y over coded runs (rows); factor_names label the columns.
Fit fit_model(const Eigen::MatrixXd& coded, const Eigen::VectorXd& y, const std::vector<Term>& terms,
              const std::vector<std::string>& factor_names);
// Removing non-significant terms (p > alpha_out):
//  - stepwise: one at a time, the largest p first, refitting each time (Design-Expert's backward);
//  - all_at_once: every such term of the full fit pooled into the residual together, then one
//    refit (what seeds 002 and 003 describe).
// With hierarchical, a main effect stays while a higher term containing it does.
enum class Elimination { stepwise, all_at_once };
Fit remove_non_significant(const Eigen::MatrixXd& coded, const Eigen::VectorXd& y, std::vector<Term> terms,
                           const std::vector<std::string>& factor_names, double alpha_out, Elimination mode,
                           bool hierarchical = false);

struct Effect {
  std::string factor;
  double effect = 0;        // mean at +1 minus mean at -1
  double coefficient = 0;   // effect / 2
  double sum_of_squares = 0;
  double contribution_pct = 0;  // share of the summed effect sums of squares
};
// Main effects of a two-level design (every column must hold only -1 and +1).
std::vector<Effect> main_effects(const Eigen::MatrixXd& coded, const Eigen::VectorXd& y,
                                 const std::vector<std::string>& factor_names);

double f_distribution_upper_tail(double f, double df1, double df2);

}  // namespace tillage::doe
