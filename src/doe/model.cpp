#include "doe/model.h"

#include <Eigen/QR>
#include <algorithm>
#include <boost/math/distributions/fisher_f.hpp>
#include <cmath>
#include <map>

#include "dem/types.h"

namespace tillage::doe {

using dem::ConfigError;

ModelKind parse_model_kind(const std::string& name) {
  if (name == "linear") return ModelKind::linear;
  if (name == "interaction") return ModelKind::interaction;
  if (name == "quadratic") return ModelKind::quadratic;
  throw ConfigError("--model '" + name + "' is not known; allowed: linear, interaction, quadratic");
}

std::vector<Term> model_terms(ModelKind kind, int k) {
  std::vector<Term> t{{{}}};
  for (int i = 0; i < k; ++i) t.push_back({{i}});
  if (kind != ModelKind::linear)
    for (int i = 0; i < k; ++i)
      for (int j = i + 1; j < k; ++j) t.push_back({{i, j}});
  if (kind == ModelKind::quadratic)
    for (int i = 0; i < k; ++i) t.push_back({{i, i}});
  return t;
}

std::string term_name(const Term& t, const std::vector<std::string>& names) {
  if (t.factors.empty()) return "intercept";
  if (t.factors.size() == 2 && t.factors[0] == t.factors[1]) return names.at(t.factors[0]) + "^2";
  std::string s;
  for (int f : t.factors) s += (s.empty() ? "" : "*") + names.at(f);
  return s;
}

double f_distribution_upper_tail(double f, double df1, double df2) {
  if (!(df1 > 0) || !(df2 > 0) || !std::isfinite(f)) return std::nan("");
  if (f <= 0) return 1.0;
  boost::math::fisher_f_distribution<double> dist(df1, df2);
  return boost::math::cdf(boost::math::complement(dist, f));
}

namespace {

Eigen::MatrixXd model_matrix(const Eigen::MatrixXd& coded, const std::vector<Term>& terms) {
  Eigen::MatrixXd x(coded.rows(), static_cast<Eigen::Index>(terms.size()));
  for (Eigen::Index i = 0; i < coded.rows(); ++i)
    for (size_t t = 0; t < terms.size(); ++t) {
      double v = 1.0;
      for (int f : terms[t].factors) v *= coded(i, f);
      x(i, static_cast<Eigen::Index>(t)) = v;
    }
  return x;
}

double residual_ss(const Eigen::MatrixXd& x, const Eigen::VectorXd& y) {
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(x);
  const Eigen::VectorXd b = qr.solve(y);
  return (y - x * b).squaredNorm();
}

AnovaRow row(const std::string& source, double ss, double df, double ms_error, double df_error) {
  AnovaRow r;
  r.source = source;
  r.ss = ss;
  r.df = df;
  r.ms = df > 0 ? ss / df : 0.0;
  if (ms_error > 0 && df > 0 && df_error > 0) {
    r.f = r.ms / ms_error;
    r.p = f_distribution_upper_tail(r.f, df, df_error);
  } else {
    r.f = std::nan("");
    r.p = std::nan("");
  }
  return r;
}

}  // namespace

Fit fit_model(const Eigen::MatrixXd& coded, const Eigen::VectorXd& y, const std::vector<Term>& terms,
              const std::vector<std::string>& factor_names) {
  const Eigen::Index n = coded.rows();
  const Eigen::Index p = static_cast<Eigen::Index>(terms.size());
  if (y.size() != n) throw ConfigError("fit: " + std::to_string(y.size()) + " responses for " + std::to_string(n) + " runs");
  if (static_cast<Eigen::Index>(factor_names.size()) != coded.cols()) throw ConfigError("fit: factor names do not match the design");
  if (n <= p)
    throw ConfigError("fit: " + std::to_string(n) + " runs cannot fit " + std::to_string(p) +
                      " terms; use a smaller model (--model linear or interaction) or more runs");
  if (!y.allFinite()) throw ConfigError("fit: the response has non-finite values");
  const Eigen::MatrixXd x = model_matrix(coded, terms);
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(x);
  if (qr.rank() < p) throw ConfigError("fit: the design cannot estimate every term (rank-deficient model matrix)");
  Fit out;
  out.terms = terms;
  for (const Term& t : terms) out.names.push_back(term_name(t, factor_names));
  out.coefficients = qr.solve(y);
  const Eigen::VectorXd fitted = x * out.coefficients;
  const Eigen::VectorXd resid = y - fitted;
  out.mean = y.mean();
  const double sst = (y.array() - out.mean).square().sum();
  const double sse = resid.squaredNorm();
  const double df_res = static_cast<double>(n - p);
  const double mse = sse / df_res;
  // (X'X)^-1 for standard errors and leverages.
  const Eigen::MatrixXd xtx_inv = (x.transpose() * x).inverse();
  out.standard_errors = (xtx_inv.diagonal() * mse).array().sqrt();
  const bool has_intercept = std::find(terms.begin(), terms.end(), Term{{}}) != terms.end();
  const double model_df = static_cast<double>(p - (has_intercept ? 1 : 0));
  out.model = row("model", sst - sse, model_df, mse, df_res);
  out.residual = row("residual", sse, df_res, 0.0, 0.0);
  out.residual.ms = mse;
  out.total = row("total", sst, static_cast<double>(n - 1), 0.0, 0.0);
  for (size_t t = 0; t < terms.size(); ++t) {
    if (terms[t].factors.empty()) continue;
    std::vector<Term> reduced;
    for (size_t u = 0; u < terms.size(); ++u)
      if (u != t) reduced.push_back(terms[u]);
    const double ss = residual_ss(model_matrix(coded, reduced), y) - sse;
    out.term_anova.push_back(row(out.names[t], std::max(ss, 0.0), 1.0, mse, df_res));
  }
  // Pure error from replicated settings; lack of fit is the rest of the residual.
  std::map<std::vector<long long>, std::vector<Eigen::Index>> groups;
  for (Eigen::Index i = 0; i < n; ++i) {
    std::vector<long long> key;
    for (Eigen::Index j = 0; j < coded.cols(); ++j) key.push_back(std::llround(coded(i, j) * 1e9));
    groups[key].push_back(i);
  }
  double ss_pe = 0.0, df_pe = 0.0;
  for (const auto& g : groups) {
    if (g.second.size() < 2) continue;
    double m = 0.0;
    for (Eigen::Index i : g.second) m += y(i);
    m /= static_cast<double>(g.second.size());
    for (Eigen::Index i : g.second) ss_pe += (y(i) - m) * (y(i) - m);
    df_pe += static_cast<double>(g.second.size() - 1);
  }
  out.pure_error = row("pure_error", ss_pe, df_pe, 0.0, 0.0);
  const double df_lof = df_res - df_pe;
  out.lack_of_fit = row("lack_of_fit", sse - ss_pe, df_lof, df_pe > 0 ? ss_pe / df_pe : 0.0, df_pe);
  out.r2 = 1.0 - sse / sst;
  out.r2_adj = 1.0 - (sse / df_res) / (sst / static_cast<double>(n - 1));
  const Eigen::VectorXd h = (x * xtx_inv * x.transpose()).diagonal();
  out.press = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) out.press += std::pow(resid(i) / (1.0 - h(i)), 2);
  out.r2_pred = 1.0 - out.press / sst;
  out.std_dev = std::sqrt(mse);
  out.cv_pct = 100.0 * out.std_dev / out.mean;
  // Range of the predictions over the average prediction variance p * MSE / n.
  out.adequate_precision = (fitted.maxCoeff() - fitted.minCoeff()) / std::sqrt(static_cast<double>(p) * mse / n);
  return out;
}

double Fit::predict(const Eigen::VectorXd& coded) const {
  double s = 0.0;
  for (size_t t = 0; t < terms.size(); ++t) {
    double v = 1.0;
    for (int f : terms[t].factors) v *= coded(f);
    s += coefficients(static_cast<Eigen::Index>(t)) * v;
  }
  return s;
}

double Fit::coefficient(const std::string& name) const {
  for (size_t t = 0; t < names.size(); ++t)
    if (names[t] == name) return coefficients(static_cast<Eigen::Index>(t));
  throw ConfigError("term '" + name + "' is not in the model");
}

namespace {
bool needed_by_higher_term(const std::vector<Term>& terms, const Term& t) {
  if (t.factors.size() != 1) return false;
  for (const Term& u : terms)
    if (u.factors.size() > 1 && std::find(u.factors.begin(), u.factors.end(), t.factors[0]) != u.factors.end())
      return true;
  return false;
}
}  // namespace

Fit remove_non_significant(const Eigen::MatrixXd& coded, const Eigen::VectorXd& y, std::vector<Term> terms,
                           const std::vector<std::string>& factor_names, double alpha_out, Elimination mode,
                           bool hierarchical) {
  dem::require_range("alpha_out", alpha_out, 0.0, 1.0);
  while (true) {
    const Fit f = fit_model(coded, y, terms, factor_names);
    std::vector<Term> keep;
    int worst = -1;
    double worst_p = alpha_out;
    size_t row_index = 0;
    for (size_t t = 0; t < terms.size(); ++t) {
      if (terms[t].factors.empty()) {
        keep.push_back(terms[t]);
        continue;
      }
      const double p = f.term_anova[row_index++].p;
      const bool removable = p > alpha_out && !(hierarchical && needed_by_higher_term(terms, terms[t]));
      if (!removable) keep.push_back(terms[t]);
      if (removable && p > worst_p) {
        worst = static_cast<int>(t);
        worst_p = p;
      }
    }
    if (worst < 0) return f;
    if (mode == Elimination::all_at_once) return fit_model(coded, y, keep, factor_names);
    terms.erase(terms.begin() + worst);
  }
}

std::vector<Effect> main_effects(const Eigen::MatrixXd& coded, const Eigen::VectorXd& y,
                                 const std::vector<std::string>& names) {
  std::vector<Effect> out;
  double total = 0.0;
  const double n = static_cast<double>(coded.rows());
  for (Eigen::Index j = 0; j < coded.cols(); ++j) {
    double hi = 0, lo = 0;
    int nh = 0, nl = 0;
    for (Eigen::Index i = 0; i < coded.rows(); ++i) {
      if (coded(i, j) == 1.0) { hi += y(i); ++nh; }
      else if (coded(i, j) == -1.0) { lo += y(i); ++nl; }
      else throw ConfigError("effects: factor " + names.at(j) + " has a level other than -1 and +1");
    }
    if (nh == 0 || nl == 0) throw ConfigError("effects: factor " + names.at(j) + " is not varied");
    Effect e;
    e.factor = names.at(j);
    e.effect = hi / nh - lo / nl;
    e.coefficient = 0.5 * e.effect;
    e.sum_of_squares = n * e.effect * e.effect / 4.0;
    total += e.sum_of_squares;
    out.push_back(e);
  }
  for (Effect& e : out) e.contribution_pct = total > 0 ? 100.0 * e.sum_of_squares / total : 0.0;
  return out;
}

}  // namespace tillage::doe
