// Design-of-experiments core against the papers' own tables (../shared/seeds, digested in
// ../shared/reference/seeds-digest.md): fitting their data must give their printed equations
// and ANOVA to the printed precision, and our generated designs must match their run layouts.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "doe/design.h"
#include "doe/model.h"
#include "dem/types.h"
#include "doe/optimize.h"

namespace tillage::doe {
namespace {

Eigen::MatrixXd coded_from_natural(const std::vector<std::vector<double>>& rows, const std::vector<Factor>& f) {
  Eigen::MatrixXd c(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(f.size()));
  for (size_t i = 0; i < rows.size(); ++i)
    for (size_t j = 0; j < f.size(); ++j) c(i, j) = f[j].coded(rows[i][j]);
  return c;
}

Eigen::VectorXd vec(const std::vector<double>& v) { return Eigen::Map<const Eigen::VectorXd>(v.data(), v.size()); }

std::vector<std::string> names_of(const std::vector<Factor>& f) {
  std::vector<std::string> n;
  for (const auto& x : f) n.push_back(x.name);
  return n;
}

// Rounded rows as a sorted multiset, to compare run layouts regardless of order.
std::vector<std::vector<long>> layout(const Eigen::MatrixXd& c, double scale = 1000.0) {
  std::vector<std::vector<long>> rows;
  for (Eigen::Index i = 0; i < c.rows(); ++i) {
    std::vector<long> r;
    for (Eigen::Index j = 0; j < c.cols(); ++j) r.push_back(std::lround(c(i, j) * scale));
    rows.push_back(r);
  }
  std::sort(rows.begin(), rows.end());
  return rows;
}

// Seed 000, table 2: Box-Behnken calibration of the angle of repose (29 runs).
const std::vector<Factor> kReposeFactors{{"X1", 4, 8}, {"X2", 0.15, 0.55}, {"X3", 0.05, 0.1}, {"X4", 0.32, 1.16}};
const std::vector<std::vector<double>> kReposeRuns{
    {8, 0.55, 0.075, 0.74}, {6, 0.35, 0.050, 0.32}, {4, 0.55, 0.075, 0.74}, {8, 0.35, 0.100, 0.74},
    {4, 0.35, 0.100, 0.74}, {4, 0.15, 0.075, 0.74}, {4, 0.35, 0.075, 1.16}, {6, 0.35, 0.075, 0.74},
    {4, 0.35, 0.050, 0.74}, {6, 0.55, 0.075, 1.16}, {6, 0.15, 0.050, 0.74}, {6, 0.15, 0.075, 1.16},
    {4, 0.35, 0.075, 0.32}, {6, 0.35, 0.075, 0.74}, {8, 0.15, 0.075, 0.74}, {6, 0.55, 0.100, 0.74},
    {8, 0.35, 0.075, 0.32}, {6, 0.35, 0.075, 0.74}, {6, 0.15, 0.100, 0.74}, {8, 0.35, 0.075, 1.16},
    {6, 0.35, 0.075, 0.74}, {6, 0.55, 0.050, 0.74}, {6, 0.35, 0.100, 0.32}, {8, 0.35, 0.050, 0.74},
    {6, 0.35, 0.050, 1.16}, {6, 0.55, 0.075, 0.32}, {6, 0.35, 0.075, 0.74}, {6, 0.15, 0.075, 0.32},
    {6, 0.35, 0.100, 1.16}};
const std::vector<double> kReposeAngle{33.70, 42.64, 22.80, 66.17, 42.00, 53.00, 36.65, 48.77, 28.98, 26.04,
                                       48.73, 52.60, 37.98, 53.41, 49.95, 32.07, 60.47, 49.09, 54.17, 63.05,
                                       54.13, 21.45, 59.16, 57.18, 42.43, 28.06, 49.10, 54.92, 52.56};

TEST(DoeSeed000, ReposeFitGivesEquation2AndTable3) {
  const Eigen::MatrixXd c = coded_from_natural(kReposeRuns, kReposeFactors);
  const Fit f = fit_model(c, vec(kReposeAngle), model_terms(ModelKind::quadratic, 4), names_of(kReposeFactors));
  const std::map<std::string, double> eq2{{"intercept", 50.9}, {"X1", 9.09},     {"X2", -12.44},  {"X3", 5.39},
                                          {"X4", -0.82},       {"X1*X2", 3.49},  {"X1*X3", -1.01}, {"X1*X4", 0.98},
                                          {"X2*X3", 1.29},     {"X2*X4", 0.075}, {"X3*X4", -1.60}, {"X1^2", -0.91},
                                          {"X2^2", -10.21},    {"X3^2", -1.46},  {"X4^2", -0.33}};
  for (const auto& [term, printed] : eq2) {
    const double tol = term == "intercept" ? 0.05 : (term == "X2*X4" ? 0.0005 : 0.005);
    EXPECT_NEAR(f.coefficient(term), printed, tol) << term;
  }
  EXPECT_NEAR(f.model.ss, 3977.01, 0.005);
  EXPECT_NEAR(f.residual.ss, 363.26, 0.005);
  EXPECT_NEAR(f.lack_of_fit.ss, 335.47, 0.005);
  EXPECT_NEAR(f.pure_error.ss, 27.79, 0.005);
  EXPECT_DOUBLE_EQ(f.model.df, 14);
  EXPECT_DOUBLE_EQ(f.lack_of_fit.df, 10);
  EXPECT_DOUBLE_EQ(f.pure_error.df, 4);
  EXPECT_NEAR(f.lack_of_fit.p, 0.0713, 0.00005);
  EXPECT_NEAR(f.r2_adj, 0.8326, 0.00005);
  EXPECT_NEAR(f.term_anova[1].ss, 1856.30, 0.005);  // X2
  EXPECT_NEAR(f.term_anova[1].f, 71.54, 0.005);
}

TEST(DoeSeed000, GeneratedBoxBehnkenMatchesTable2Layout) {
  const Design d = box_behnken(4, 5);
  EXPECT_EQ(d.rows(), 29);
  EXPECT_EQ(layout(d.coded), layout(coded_from_natural(kReposeRuns, kReposeFactors)));
  // Table 1: coded -1 / 0 / +1 are 4 / 6 / 8 J/m2 and 0.32 / 0.74 / 1.16.
  EXPECT_DOUBLE_EQ(kReposeFactors[0].natural(0.0), 6.0);
  EXPECT_DOUBLE_EQ(kReposeFactors[3].natural(1.0), 1.16);
}

TEST(DoeSeed000, PlackettBurmanTable5GivesTable6Effects) {
  const std::vector<Factor> f{{"X1", 200, 250},      {"X2", 228, 312},  {"X3", 35, 45},  {"X4", 25, 30},
                              {"X5", 19.52, 29.06},  {"X6", 140, 190},  {"X7", 525.6, 642.4},
                              {"X8", 4.5, 7},        {"X9", -1, 1},     {"X10", -1, 1},  {"X11", -1, 1}};
  const std::vector<std::vector<double>> runs{
      {250, 312, 35, 30, 29.06, 190, 525.6, 4.5, -1, 1, -1}, {200, 312, 45, 25, 29.06, 190, 642.4, 4.5, -1, -1, 1},
      {250, 228, 45, 30, 19.52, 190, 642.4, 7, -1, -1, -1},  {200, 312, 35, 30, 29.06, 140, 642.4, 7, 1, -1, -1},
      {200, 228, 45, 25, 29.06, 190, 525.6, 7, 1, 1, -1},    {200, 228, 35, 30, 19.52, 190, 642.4, 4.5, 1, 1, 1},
      {250, 228, 35, 25, 29.06, 140, 642.4, 7, -1, 1, 1},    {250, 312, 35, 25, 19.52, 190, 525.6, 7, 1, -1, 1},
      {250, 312, 45, 25, 19.52, 140, 642.4, 4.5, 1, 1, -1},  {200, 312, 45, 30, 19.52, 140, 525.6, 7, -1, 1, 1},
      {250, 228, 45, 30, 29.06, 140, 525.6, 4.5, 1, -1, 1},  {200, 228, 35, 25, 19.52, 140, 525.6, 4.5, -1, -1, -1}};
  const std::vector<double> y{80.67, 78.12, 79.48, 78.44, 81.69, 79.89, 81.20, 83.65, 77.53, 73.45, 80.55, 83.48};
  const auto e = main_effects(coded_from_natural(runs, f), vec(y), names_of(f));
  const std::vector<double> effect{1.34, -2.40, -2.75, -2.20, 0.53, 1.48, -1.47, -0.39, 0.89, -1.55, -0.74};
  const std::vector<double> contribution{6.26, 20.31, 26.58, 16.97, 0.99, 7.64, 7.60, 0.53, 2.79, 8.42, 1.91};
  const std::vector<double> ss{5.35, 17.35, 22.72, 14.50, 0.85, 6.53, 6.50, 0.45, 2.39, 7.19, 1.64};
  for (size_t j = 0; j < effect.size(); ++j) {
    // To the printed precision: our value rounds to the printed one (half a unit of the last digit;
    // -2.405 is printed -2.40 and 1.475 is printed 1.48).
    EXPECT_NEAR(e[j].effect, effect[j], 0.005 + 1e-9) << f[j].name;
    EXPECT_NEAR(e[j].contribution_pct, contribution[j], 0.005 + 1e-9) << f[j].name;
    EXPECT_NEAR(e[j].sum_of_squares, ss[j], 0.005 + 1e-9) << f[j].name;
  }
  // Our 12-run generator is a Plackett-Burman design: 11 orthogonal balanced columns.
  const Design pb = plackett_burman(12);
  const Eigen::MatrixXd gram = pb.coded.transpose() * pb.coded;
  EXPECT_TRUE(gram.isApprox(12.0 * Eigen::MatrixXd::Identity(11, 11)));
}

TEST(DoeSeed000, BoxBehnkenTable8GivesEquation5) {
  const std::vector<Factor> f{{"X1", 240, 280}, {"X2", 38, 42}, {"X3", 23, 27}};
  const std::vector<std::vector<double>> runs{{240, 38, 25}, {280, 38, 25}, {240, 42, 25}, {280, 42, 25},
                                              {240, 40, 23}, {280, 40, 23}, {240, 40, 27}, {280, 40, 27},
                                              {260, 38, 23}, {260, 42, 23}, {260, 38, 27}, {260, 42, 27},
                                              {260, 40, 25}, {260, 40, 25}, {260, 40, 25}, {260, 40, 25},
                                              {260, 40, 25}};
  const std::vector<double> y{78.87, 80.21, 80.18, 80.52, 80.63, 80.87, 79.12, 80.21, 80.59,
                              81.75, 79.11, 80.14, 81.25, 81.17, 81.32, 80.91, 81.29};
  const Fit fit = fit_model(coded_from_natural(runs, f), vec(y), model_terms(ModelKind::quadratic, 3), names_of(f));
  // Eq 5 prints -0.38 X1, but every pair of table 8 runs that differs only in X1 rises with X1
  // (78.87 -> 80.21, 80.18 -> 80.52, 80.63 -> 80.87, 79.12 -> 80.21): the fit gives +0.38.
  EXPECT_NEAR(fit.coefficient("X1"), +0.38, 0.005);
  EXPECT_NEAR(fit.coefficient("intercept"), 81.19, 0.005);
  EXPECT_NEAR(fit.coefficient("X2"), 0.48, 0.005);
  EXPECT_NEAR(fit.coefficient("X3"), -0.66, 0.005);
  EXPECT_NEAR(fit.coefficient("X1*X2"), -0.25, 0.005);
  EXPECT_NEAR(fit.coefficient("X1*X3"), 0.21, 0.005);
  EXPECT_NEAR(fit.coefficient("X2*X3"), -0.032, 0.0005);
  EXPECT_NEAR(fit.coefficient("X1^2"), -0.72, 0.005);
  EXPECT_NEAR(fit.coefficient("X2^2"), -0.53, 0.005);
  EXPECT_NEAR(fit.coefficient("X3^2"), -0.26, 0.005);
  EXPECT_NEAR(fit.r2_adj, 0.9441, 0.00005);
  EXPECT_NEAR(fit.lack_of_fit.p, 0.2602, 0.00005);
}

TEST(DoeSeed001, Table5GivesEquation25AndTable6) {
  const std::vector<Factor> f{{"A", 27, 37}, {"B", 20, 30}, {"C", 1.1, 2.1}};
  const std::vector<std::vector<double>> runs{{27, 20, 1.6}, {37, 20, 1.6}, {27, 30, 1.6}, {37, 30, 1.6}, {27, 25, 1.1},
                                              {37, 25, 1.1}, {27, 25, 2.1}, {37, 25, 2.1}, {32, 20, 1.1}, {32, 30, 1.1},
                                              {32, 20, 2.1}, {32, 30, 2.1}, {32, 25, 1.6}, {32, 25, 1.6}, {32, 25, 1.6},
                                              {32, 25, 1.6}, {32, 25, 1.6}};
  const std::vector<double> y{80.12, 90.89, 90.12, 91.20, 81.95, 86.23, 77.65, 88.02, 87.02,
                              93.45, 86.98, 91.35, 96.98, 97.65, 97.62, 98.03, 96.69};
  const Eigen::MatrixXd c = coded_from_natural(runs, f);
  const Fit fit = fit_model(c, vec(y), model_terms(ModelKind::quadratic, 3), names_of(f));
  const std::map<std::string, double> eq25{{"intercept", 97.39}, {"A", 3.31},     {"B", 2.64},     {"C", -0.58},
                                           {"A*B", -2.42},       {"A*C", 1.52},   {"B*C", -0.52},  {"A^2", -7.77},
                                           {"B^2", -1.54},       {"C^2", -6.16}};
  for (const auto& [term, printed] : eq25) EXPECT_NEAR(fit.coefficient(term), printed, 0.005) << term;
  EXPECT_NEAR(fit.r2, 0.9965, 0.00005);
  EXPECT_NEAR(fit.r2_adj, 0.9921, 0.00005);
  EXPECT_NEAR(fit.cv_pct, 0.62, 0.005);
  EXPECT_NEAR(fit.adequate_precision, 44.843, 0.0005);
  EXPECT_NEAR(fit.model.ss, 639.15, 0.005);
  EXPECT_NEAR(fit.residual.ss, 2.22, 0.005);
  EXPECT_NEAR(fit.lack_of_fit.ss, 1.03, 0.005);
  EXPECT_NEAR(fit.pure_error.ss, 1.19, 0.005);
  EXPECT_EQ(layout(box_behnken(3, 5).coded), layout(c));
}

TEST(DoeSeed002, Table4GivesEquations36And37) {
  // Coded A (speed), B (rotor speed), C (blade arrangement).
  const std::vector<std::vector<double>> runs{{-1, 1, 0}, {0, -1, 1}, {0, -1, -1}, {0, 0, 0}, {1, 0, -1}, {-1, 0, -1},
                                              {0, 0, 0},  {0, 1, 1},  {0, 0, 0},   {0, 0, 0}, {1, 1, 0},  {-1, 0, 1},
                                              {0, 1, -1}, {1, 0, 1},  {1, -1, 0},  {0, 0, 0}, {-1, -1, 0}};
  const std::vector<double> crushing{93.69, 89.97, 88.56, 95.93, 88.79, 91.23, 95.47, 89.43, 94.99,
                                     95.33, 90.53, 92.54, 88.69, 90.11, 90.89, 95.49, 93.79};
  const std::vector<double> flatness{18.3, 25.9, 26.7, 17.5, 26.9, 23.5, 17.3, 25.3, 17.4,
                                     17.3, 24.1, 18.1, 26.8, 19.7, 19.3, 17.3, 18.2};
  const std::vector<Factor> f{{"A", -1, 1}, {"B", -1, 1}, {"C", -1, 1}};
  const Eigen::MatrixXd c = coded_from_natural(runs, f);
  // The full quadratic fits reproduce the "original data" columns of tables 5 and 6.
  const Fit y1 = fit_model(c, vec(crushing), model_terms(ModelKind::quadratic, 3), names_of(f));
  EXPECT_NEAR(y1.model.ss, 116.64, 0.005);
  EXPECT_NEAR(y1.total.ss, 117.30, 0.005);
  EXPECT_NEAR(y1.term_anova[0].ss, 14.93, 0.005);  // A
  EXPECT_NEAR(y1.term_anova[2].ss, 2.86, 0.005);   // C
  EXPECT_NEAR(y1.term_anova[7].ss, 23.47, 0.005);  // B^2
  const Fit y2 = fit_model(c, vec(flatness), model_terms(ModelKind::quadratic, 3), names_of(f));
  EXPECT_NEAR(y2.model.ss, 235.91, 0.005);
  EXPECT_NEAR(y2.residual.ss, 17.39, 0.005);
  EXPECT_NEAR(y2.lack_of_fit.ss, 17.36, 0.005);
  EXPECT_NEAR(y2.total.ss, 253.30, 0.005);
  EXPECT_NEAR(y2.term_anova[8].ss, 124.83, 0.005);  // C^2
  // Eqs 36 and 37 print the full-model coefficients with the pooled terms left out (AB for 36;
  // AC and A^2 for 37), not a refit of the reduced model.
  const std::map<std::string, double> eq36{{"intercept", 95.44}, {"A", -1.37},  {"B", -0.11},   {"C", 0.6},
                                           {"A*C", 2.5e-3},      {"A^2", -0.86}, {"B^2", -2.36}, {"C^2", -3.92}};
  for (const auto& [term, printed] : eq36)
    EXPECT_NEAR(y1.coefficient(term), printed, term == "A*C" ? 0.00005 : 0.005) << term;
  // Eq 36 prints BC = -0.18, but the paper's own table 5 gives SS(BC) = 0.11 = 4 BC^2, i.e.
  // |BC| = 0.166; the data give -0.1675.
  EXPECT_NEAR(y1.coefficient("B*C"), -0.1675, 0.00005);
  EXPECT_NEAR(4 * std::pow(y1.coefficient("B*C"), 2), 0.11, 0.005);
  // Eq 37: table 4 rounds flatness to 0.1 mm, which moves the fitted coefficients by up to
  // 0.03 from the printed ones (intercept 17.36 from the five centre runs vs 17.33 printed).
  const std::map<std::string, double> eq37{{"intercept", 17.33}, {"A", 1.49},    {"B", 0.55},   {"C", -1.86},
                                           {"A*B", 1.17},        {"B*C", -0.17}, {"B^2", 3.38}, {"C^2", 5.46}};
  for (const auto& [term, printed] : eq37) EXPECT_NEAR(y2.coefficient(term), printed, 0.035) << term;
  EXPECT_EQ(layout(box_behnken(3, 5).coded), layout(c));
}

// Seed 003, tables 2-3: rotatable CCD, alpha 1.682, 23 runs. The paper pools every term with
// p > 0.1 in the full model at once (table 4); doing the same gives eq 15 (weeding rate) and
// eq 17 (ridging height).
TEST(DoeSeed003, RotatableCcdLayoutAndEquations15And17) {
  const double a = 1.682;
  const std::vector<std::vector<double>> runs{
      {1, 1, 1},   {1, 1, -1},  {1, -1, 1}, {1, -1, -1}, {-1, 1, 1}, {-1, 1, -1}, {-1, -1, 1}, {-1, -1, -1},
      {a, 0, 0},   {-a, 0, 0},  {0, a, 0},  {0, -a, 0},  {0, 0, a},  {0, 0, -a},  {0, 0, 0},   {0, 0, 0},
      {0, 0, 0},   {0, 0, 0},   {0, 0, 0},  {0, 0, 0},   {0, 0, 0},  {0, 0, 0},   {0, 0, 0}};
  const std::vector<double> weeding{96.1, 94.7, 95.2, 93.8, 94.8, 94.4, 93.2, 93.3, 95.6, 92.7, 96.2, 94.9,
                                    96.2, 92.7, 95.6, 95.8, 95.3, 94.8, 94.6, 95.4, 94.7, 95.5, 94.9};
  const std::vector<double> ridge{0.085, 0.100, 0.065, 0.075, 0.060, 0.075, 0.055, 0.070, 0.095, 0.050, 0.070, 0.055,
                                  0.055, 0.075, 0.065, 0.060, 0.065, 0.070, 0.065, 0.075, 0.055, 0.060, 0.065};
  const std::vector<std::string> names{"X1", "X2", "X3"};
  Eigen::MatrixXd c(23, 3);
  for (int i = 0; i < 23; ++i)
    for (int j = 0; j < 3; ++j) c(i, j) = runs[i][j];
  const Design d = central_composite(3, CcdType::rotatable, 9);
  EXPECT_EQ(d.rows(), 23);
  EXPECT_NEAR(d.alpha, 1.682, 0.0005);
  EXPECT_EQ(layout(d.coded, 100.0), layout(c, 100.0));
  // Natural axial levels of table 2: depth 0.060 / 0.150 m around 0.105 with unit 0.027.
  const Factor depth{"depth", 0.078, 0.132};
  EXPECT_NEAR(depth.natural(-d.alpha), 0.060, 0.0005);
  EXPECT_NEAR(depth.natural(d.alpha), 0.150, 0.0005);

  const Fit full = fit_model(c, vec(weeding), model_terms(ModelKind::quadratic, 3), names);
  EXPECT_NEAR(full.model.ss, 20.35, 0.005);
  const Fit c15 = remove_non_significant(c, vec(weeding), model_terms(ModelKind::quadratic, 3), names, 0.1,
                                         Elimination::all_at_once);
  EXPECT_EQ(c15.names, (std::vector<std::string>{"intercept", "X1", "X2", "X3", "X1^2", "X3^2"}));
  const std::map<std::string, double> eq15{{"intercept", 95.23}, {"X1", 0.66},    {"X2", 0.49},
                                           {"X3", 0.66},         {"X1^2", -0.42}, {"X3^2", -0.31}};
  for (const auto& [term, printed] : eq15) EXPECT_NEAR(c15.coefficient(term), printed, 0.005) << term;

  const Fit h = remove_non_significant(c, vec(ridge), model_terms(ModelKind::quadratic, 3), names, 0.1,
                                       Elimination::all_at_once);
  EXPECT_EQ(h.names, (std::vector<std::string>{"intercept", "X1", "X2", "X3", "X1*X2", "X1^2"}));
  const std::map<std::string, double> eq17{{"intercept", 0.066}, {"X1", 0.010},    {"X2", 0.0059},
                                           {"X3", -0.0065},      {"X1*X2", 0.0044}, {"X1^2", 0.0041}};
  for (const auto& [term, printed] : eq17) EXPECT_NEAR(h.coefficient(term), printed, 0.0005) << term;
}

TEST(DoeDesigns, SizesRandomisationAndRefusals) {
  EXPECT_EQ(full_factorial(3, 2).rows(), 10);
  const Design half = fractional_factorial(4, {{0, 1, 2}});
  EXPECT_EQ(half.rows(), 8);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(half.coded(i, 3), half.coded(i, 0) * half.coded(i, 1) * half.coded(i, 2));
  for (int k = 3; k <= 7; ++k) {
    const Design d = box_behnken(k, 3);
    // Each factor is balanced and the design is orthogonal in the main effects.
    const Eigen::MatrixXd m = d.coded.transpose() * d.coded;
    EXPECT_TRUE((m - Eigen::MatrixXd(m.diagonal().asDiagonal())).isZero()) << k;
    EXPECT_NEAR(d.coded.colwise().sum().norm(), 0.0, 1e-12) << k;
  }
  EXPECT_EQ(box_behnken(5, 6).rows(), 46);
  EXPECT_EQ(box_behnken(6, 6).rows(), 54);
  EXPECT_EQ(box_behnken(7, 6).rows(), 62);
  EXPECT_EQ(plackett_burman(20).rows(), 20);
  EXPECT_EQ(plackett_burman(24).rows(), 24);
  for (int n : {20, 24}) {
    const Design pb = plackett_burman(n);
    EXPECT_TRUE((pb.coded.transpose() * pb.coded).isApprox(n * Eigen::MatrixXd::Identity(n - 1, n - 1))) << n;
  }
  EXPECT_DOUBLE_EQ(central_composite(2, CcdType::face_centred, 1).alpha, 1.0);
  Design a = box_behnken(3, 5), b = box_behnken(3, 5);
  randomise(a, 42);
  randomise(b, 42);
  EXPECT_EQ(a.order, b.order);
  std::vector<int> sorted = a.order;
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < a.rows(); ++i) EXPECT_EQ(sorted[i], i);
  EXPECT_THROW(box_behnken(8, 1), dem::ConfigError);
  EXPECT_THROW(plackett_burman(16), dem::ConfigError);
}

TEST(DoeOptimise, DesirabilityFindsTheKnownOptimum) {
  // y = 10 - (x1 - 0.3)^2 - 2 (x2 + 0.5)^2 sampled on a face-centred CCD: the fitted quadratic is
  // exact, and maximising it must land on (0.3, -0.5) with y = 10.
  const Design d = central_composite(2, CcdType::face_centred, 3);
  Eigen::VectorXd y(d.rows());
  for (int i = 0; i < d.rows(); ++i)
    y(i) = 10 - std::pow(d.coded(i, 0) - 0.3, 2) - 2 * std::pow(d.coded(i, 1) + 0.5, 2);
  const Fit f = fit_model(d.coded, y, model_terms(ModelKind::quadratic, 2), {"x1", "x2"});
  Goal g;
  g.kind = Goal::Kind::maximize;
  g.lower = 0;
  g.upper = 10;
  const Optimum o = optimise({f}, {g}, 2);
  EXPECT_NEAR(o.coded(0), 0.3, 1e-4);
  EXPECT_NEAR(o.coded(1), -0.5, 1e-4);
  EXPECT_NEAR(o.responses[0], 10.0, 1e-6);
  // A target goal: y = 9 is met on an ellipse; the optimum's prediction must be on it.
  Goal t;
  t.kind = Goal::Kind::target;
  t.lower = 5;
  t.upper = 10;
  t.target = 9;
  EXPECT_NEAR(optimise({f}, {t}, 2).responses[0], 9.0, 1e-4);
}

}  // namespace
}  // namespace tillage::doe
