// Contact sub-models, one struct per slot alternative. Each sub-model owns what it needs and nothing
// else (see docs/contact_models.md, "Adding a sub-model"):
//   kName          its name in a scene's contact_model section;
//   kParameters    the interaction parameters it reads from a material pair (ParameterSpec);
//   Coefficients   its per-pair constants, and mix(), which derives them once per material pair
//                  from the two Materials, the pair's parameters and the normal slot's coefficients;
//   kHistory       how many history doubles a contact of it keeps, and kSwapSign, how each one
//                  transforms when i and j trade places in the neighbour list (-1: negates);
//   range()        (cohesion) how far beyond touching it acts, and kReachesBeyondContact, whether
//                  it can be > 0 at all (the neighbour list, walls and tools then look further).
// A model is a composition ContactModel<Normal, Cohesion, Damping, Tangential, Rolling>; the
// evaluation order is fixed in evaluate_contact. Unused slots are the *None structs: no
// parameters, empty coefficients, zero history and range, empty bodies the compiler removes, so a
// scene pays only for what it lists. contact_registry.h lists the alternatives of each slot.
#pragma once

#include <array>
#include <cmath>

#include "dem/contact_geometry.h"
#include "dem/material.h"

// The slot functions run once per contact per step; they must inline into the force loop.
#define TILLAGE_ALWAYS_INLINE inline __attribute__((always_inline))

namespace tillage::dem {

// A sub-model without per-pair constants, parameters or history.
struct NoCoefficients {};
template <class NormalCoefficients>
NoCoefficients mix_nothing(const Material&, const Material&, const PairParameters&, const NormalCoefficients&) {
  return {};
}

// What the "none" sub-model of every slot shares; each adds its slot's do-nothing apply().
struct NoSubModel {
  static constexpr const char* kName = "none";
  static constexpr std::array<ParameterSpec, 0> kParameters{};
  using Coefficients = NoCoefficients;
  static constexpr int kHistory = 0;
  static constexpr std::array<double, 0> kSwapSign{};
  template <class N>
  static Coefficients mix(const Material& a, const Material& b, const PairParameters& p, const N& n) {
    return mix_nothing(a, b, p, n);
  }
};

// ---------------------------------------------------------------- normal
struct HertzNormal {
  static constexpr const char* kName = "hertz";
  static constexpr std::array<ParameterSpec, 0> kParameters{};
  struct Coefficients {
    double e_star = 0.0;  // effective Young's modulus
  };
  static Coefficients mix(const Material& a, const Material& b, const PairParameters&) {
    Coefficients c;
    c.e_star = 1.0 / ((1.0 - a.poisson * a.poisson) / a.youngs_modulus() + (1.0 - b.poisson * b.poisson) / b.youngs_modulus());
    return c;
  }
  static TILLAGE_ALWAYS_INLINE void apply(const ContactGeometry& g, const Coefficients& c, ContactResult& r) {
    if (g.overlap <= 0.0) return;
    const double a = std::sqrt(g.r_eff * g.overlap);
    r.contact_radius = a;
    r.normal_stiffness = 2.0 * c.e_star * a;
    r.normal_force = (4.0 / 3.0) * c.e_star * a * g.overlap;
    r.friction_load = r.normal_force;
  }
};

// ---------------------------------------------------------------- cohesion
struct NoCohesion : NoSubModel {
  static constexpr bool kReachesBeyondContact = false;
  static TILLAGE_ALWAYS_INLINE double range(const Coefficients&, double) { return 0.0; }
  static TILLAGE_ALWAYS_INLINE void apply(const ContactGeometry&, const Coefficients&, ContactResult&) {}
};

// JKR cohesion as EDEM writes it, with gamma = `surface_energy` in EDEM's meaning:
//   F = 4 E* a^3 / (3 R*) - 4 sqrt(pi gamma E*) a^{3/2},  overlap = a^2 / R* - 2 sqrt(pi gamma a / E*).
// In JKR's own notation the work of adhesion is w = 2 gamma, so the pull-off is 1.5 pi w R* =
// 3 pi gamma R*. The force follows the same curve on approach and separation and vanishes beyond
// the gap -range, where d(overlap)/da = 0 (a_c^3 = pi gamma R*^2 / (4 E*)).
struct JkrCohesion {
  static constexpr const char* kName = "jkr";
  static constexpr bool kReachesBeyondContact = true;
  static constexpr std::array<ParameterSpec, 1> kParameters{
      {{"surface_energy", 0.0, 0.0, 1000.0, false, "JKR surface energy gamma (EDEM's meaning), J/m2; 0: plain Hertz"}}};
  struct Coefficients {
    double surface_energy = 0.0;
    double e_star = 0.0;          // the normal slot's
    double root_factor = 0.0;     // k = sqrt(2 pi w / E*) of contact_radius
    double adhesion_factor = 0.0; // 8 pi w E*: the adhesive force is sqrt(8 pi w E* a^3)
  };
  template <class N>
  static Coefficients mix(const Material&, const Material&, const PairParameters& p, const N& normal) {
    Coefficients c{p.get("surface_energy"), normal.e_star};
    const double w = work_of_adhesion(c);
    c.root_factor = std::sqrt(2.0 * kPi * w / c.e_star);
    c.adhesion_factor = 8.0 * kPi * w * c.e_star;
    return c;
  }
  static TILLAGE_ALWAYS_INLINE double work_of_adhesion(const Coefficients& c) { return 2.0 * c.surface_energy; }
  static TILLAGE_ALWAYS_INLINE double range(const Coefficients& c, double r_eff) {
    if (c.surface_energy <= 0.0) return 0.0;
    const double w = work_of_adhesion(c);
    const double ac = std::cbrt(kPi * w * r_eff * r_eff / (8.0 * c.e_star));
    return -(ac * ac / r_eff - std::sqrt(2.0 * kPi * w * ac / c.e_star));
  }
  // Largest root x = sqrt(a) of the quartic x^4 - p x - q = 0, p = k R*, q = overlap R*,
  // k = sqrt(2 pi w / E*), in closed form (Ferrari): with m the positive root of the resolvent
  // cubic m^3 + q m - p^2 / 8 = 0 and s = sqrt(2 m), x^4 - p x - q = (x^2 - s x + m - p / (2 s))
  // (x^2 + s x + m + p / (2 s)), and x is the larger root of the first factor. Within the reach
  // (q >= -range R*) the cubic's discriminant (p^2/16)^2 + (q/3)^3 is >= 0, zero at the reach
  // itself, so Cardano's one real root serves, written so that no two terms of opposite sign
  // cancel. One Newton step on the quartic then takes the rounding of the roots out.
  static TILLAGE_ALWAYS_INLINE double contact_radius(double overlap, double r_eff, double k) {
    const double p = k * r_eff, q = overlap * r_eff;
    const double cubic_half = p * p / 16.0;  // p^2 / 16, half the cubic's constant
    const double third_q = q / 3.0;
    const double u = std::cbrt(cubic_half + std::sqrt(std::max(cubic_half * cubic_half + third_q * third_q * third_q, 0.0)));
    const double v = third_q / u;  // m = u - v, u^3 - v^3 = p^2 / 8
    const double m = q < 0.0 ? u - v : 2.0 * cubic_half / (u * u + third_q + v * v);
    const double s = std::sqrt(2.0 * m);
    double x = 0.5 * (s + std::sqrt(std::max(2.0 * p / s - s * s, 0.0)));
    const double x3 = x * x * x;
    const double slope = 4.0 * x3 - p;
    if (slope > 0.0) x -= (x3 * x - p * x - q) / slope;
    return x * x;
  }
  static TILLAGE_ALWAYS_INLINE void apply(const ContactGeometry& g, const Coefficients& c, ContactResult& r) {
    if (c.surface_energy <= 0.0) return;  // plain Hertz for this pair
    const double a = contact_radius(g.overlap, g.r_eff, c.root_factor);
    const double a3 = a * a * a;
    const double repulsive = 4.0 * c.e_star * a3 / (3.0 * g.r_eff);
    r.contact_radius = a;
    r.normal_stiffness = 2.0 * c.e_star * a;
    r.normal_force = repulsive - std::sqrt(c.adhesion_factor * a3);
    r.friction_load = repulsive;
  }
};

// ---------------------------------------------------------------- damping
struct NoDamping : NoSubModel {
  static TILLAGE_ALWAYS_INLINE double coefficient(const Coefficients&, double, double) { return 0.0; }
};

// EDEM / LIGGGHTS damping ratio beta = ln e / sqrt(ln^2 e + pi^2); beta <= 0.
inline double damping_ratio_beta(double restitution) {
  if (restitution >= 1.0) return 0.0;
  const double l = std::log(restitution);
  return l / std::sqrt(l * l + kPi * kPi);
}

// EDEM / LIGGGHTS: F_d = -2 sqrt(5/6) beta sqrt(S m*) v, S = Sn or St.
struct HertzMindlinDamping {
  static constexpr const char* kName = "hertz_mindlin";
  static constexpr std::array<ParameterSpec, 1> kParameters{
      {{"restitution", 0.5, 0.01, 1.0, true, "coefficient of restitution, sets the damping ratio"}}};
  struct Coefficients {
    double damping = 0.0;  // 2 sqrt(5/6) |beta|, multiplies sqrt(S m*)
  };
  template <class N>
  static Coefficients mix(const Material&, const Material&, const PairParameters& p, const N&) {
    return {2.0 * std::sqrt(5.0 / 6.0) * std::fabs(damping_ratio_beta(p.get("restitution")))};
  }
  static TILLAGE_ALWAYS_INLINE double coefficient(const Coefficients& c, double stiffness, double m_eff) {
    return c.damping * std::sqrt(stiffness * m_eff);
  }
};

// ---------------------------------------------------------------- tangential
struct NoTangential : NoSubModel {
  template <class Damping>
  static TILLAGE_ALWAYS_INLINE void apply(const ContactGeometry&, const Coefficients&, const typename Damping::Coefficients&,
                                          double, double*, ContactResult&) {}
};

// Mindlin no-slip: St = 8 G* a, incremental tangential displacement kept in the history and
// rotated into the current tangent plane, Coulomb limit mu * load. The displacement is that of i
// relative to j: it negates when i and j trade places.
struct MindlinTangential {
  static constexpr const char* kName = "mindlin";
  static constexpr std::array<ParameterSpec, 1> kParameters{
      {{"friction", 0.5, 0.0, 10.0, true, "sliding (static) friction coefficient mu"}}};
  struct Coefficients {
    double g_star = 0.0;  // effective shear modulus
    double friction = 0.0;
  };
  static constexpr int kHistory = 3;
  static constexpr std::array<double, 3> kSwapSign{-1.0, -1.0, -1.0};
  template <class N>
  static Coefficients mix(const Material& a, const Material& b, const PairParameters& p, const N&) {
    Coefficients c;
    c.g_star = 1.0 / ((2.0 - a.poisson) / a.shear_modulus + (2.0 - b.poisson) / b.shear_modulus);
    c.friction = p.get("friction");
    return c;
  }
  template <class Damping>
  static TILLAGE_ALWAYS_INLINE void apply(const ContactGeometry& g, const Coefficients& c,
                                          const typename Damping::Coefficients& damping, double dt, double* h,
                                          ContactResult& r) {
    Vec3 xi(h[0], h[1], h[2]);
    const double len2 = xi.squaredNorm();
    if (len2 > 0.0) {
      xi -= xi.dot(g.n) * g.n;  // rigid rotation into the new tangent plane keeps the magnitude
      const double proj2 = xi.squaredNorm();
      if (proj2 > 0.0) xi *= std::sqrt(len2 / proj2);
    }
    const Vec3 vt = g.v_rel - g.v_rel.dot(g.n) * g.n;
    xi += vt * dt;
    const double st = 8.0 * c.g_star * r.contact_radius;
    const double limit = c.friction * std::max(r.friction_load, 0.0);
    Vec3 ft = -st * xi;
    const double elastic2 = ft.squaredNorm();
    if (elastic2 > limit * limit) {
      // Gross sliding: the spring is held at the Coulomb limit and the dashpot does not act, so the
      // friction force is exactly mu x load (a dashpot folded into the history would be released
      // again as the contact stiffens, letting the force fall below the limit).
      r.sliding = true;
      const double scale = limit / std::sqrt(elastic2);
      xi *= scale;
      ft *= scale;
    } else {
      ft -= Damping::coefficient(damping, st, g.m_eff) * vt;
      const double len2f = ft.squaredNorm();
      if (len2f > limit * limit) ft *= limit / std::sqrt(len2f);
    }
    r.tangential_force = ft;
    h[0] = xi.x();
    h[1] = xi.y();
    h[2] = xi.z();
  }
};

// ---------------------------------------------------------------- rolling
struct NoRolling : NoSubModel {
  static TILLAGE_ALWAYS_INLINE void apply(const ContactGeometry&, const Coefficients&, double, double*, ContactResult&) {}
};

// EDEM's rolling friction coefficient mu_r, read by both rolling models.
constexpr ParameterSpec kRollingFriction{"rolling_friction", 0.0, 0.0, 1.0, false,
                                         "EDEM rolling friction coefficient mu_r (resistance length / lever)"};
struct RollingCoefficients {
  double rolling_friction = 0.0;
};
template <class N>
RollingCoefficients mix_rolling(const Material&, const Material&, const PairParameters& p, const N&) {
  return {p.get(kRollingFriction.key)};
}

// EDEM's constant directional torque, on each particle by its own spin and lever:
//   tau_i = -mu_r F_n R_i w_i / |w_i|,  R_i the distance from i's centre to the contact point,
//   w_i i's own angular velocity (EDEM's Hertz-Mindlin rolling friction, type A of Ai et al. 2011).
// The two torques are not equal and opposite; a wall or tool (lever 0) takes none.
struct ConstantTorqueRolling {
  static constexpr const char* kName = "constant_torque";
  static constexpr std::array<ParameterSpec, 1> kParameters{{kRollingFriction}};
  using Coefficients = RollingCoefficients;
  static constexpr int kHistory = 0;
  static constexpr std::array<double, 0> kSwapSign{};
  template <class N>
  static Coefficients mix(const Material& a, const Material& b, const PairParameters& p, const N& n) {
    return mix_rolling(a, b, p, n);
  }
  static TILLAGE_ALWAYS_INLINE Vec3 torque_on(const Vec3& omega, double lever, double moment) {
    const double w_len = omega.norm();
    if (w_len < 1e-12 || lever <= 0.0) return Vec3::Zero();
    return -(moment * lever / w_len) * omega;
  }
  static TILLAGE_ALWAYS_INLINE void apply(const ContactGeometry& g, const Coefficients& c, double, double*,
                                          ContactResult& r) {
    const double m = c.rolling_friction * std::max(r.friction_load, 0.0);
    r.rolling_torque_i = torque_on(g.omega_i, g.lever_i, m);
    r.rolling_torque_j = torque_on(g.omega_j, g.lever_j, m);
  }
};

// Elastic-plastic spring-dashpot (Ai et al. 2011, type C without viscous part): an incremental
// spring torque on the relative rolling, k_r = 2.25 Sn (mu_r R_r)^2, capped at mu_r R_r F_n.
// `rolling_friction` is EDEM's mu_r, so the rolling radius R_r is EDEM's lever
// (ContactGeometry::rolling_lever): at its cap the spring gives EDEM's constant-torque magnitude,
// exactly for equal spheres and against a wall. The literature's R_r = R* = R/2 for equal spheres
// would halve it (mu_r(R*) = 2 mu_r(EDEM) there). The spring torque acts on i against the
// rolling of i relative to j: it negates when i and j trade places.
struct EpsdRolling {
  static constexpr const char* kName = "epsd";
  static constexpr std::array<ParameterSpec, 1> kParameters{{kRollingFriction}};
  using Coefficients = RollingCoefficients;
  static constexpr int kHistory = 3;
  static constexpr std::array<double, 3> kSwapSign{-1.0, -1.0, -1.0};
  template <class N>
  static Coefficients mix(const Material& a, const Material& b, const PairParameters& p, const N& n) {
    return mix_rolling(a, b, p, n);
  }
  static TILLAGE_ALWAYS_INLINE void apply(const ContactGeometry& g, const Coefficients& c, double dt, double* h,
                                          ContactResult& r) {
    Vec3 m(h[0], h[1], h[2]);
    const double m_len = m.norm();
    m -= m.dot(g.n) * g.n;
    const double proj = m.norm();
    if (proj > 0.0) m *= m_len / proj;
    const Vec3 w_rel = g.omega_rel();
    const Vec3 w = w_rel - w_rel.dot(g.n) * g.n;
    const double length = c.rolling_friction * g.rolling_lever();  // rolling resistance length
    const double kr = 2.25 * r.normal_stiffness * length * length;
    m -= kr * w * dt;
    const double limit = length * std::max(r.friction_load, 0.0);
    const double len = m.norm();
    if (len > limit) m *= (len > 0.0 ? limit / len : 0.0);
    r.rolling_torque_i = m;
    r.rolling_torque_j = -m;
    h[0] = m.x();
    h[1] = m.y();
    h[2] = m.z();
  }
};

// ---------------------------------------------------------------- composition
template <class NormalT, class CohesionT, class DampingT, class TangentialT, class RollingT>
struct ContactModel {
  using Normal = NormalT;
  using Cohesion = CohesionT;
  using Damping = DampingT;
  using Tangential = TangentialT;
  using Rolling = RollingT;
  static constexpr int kHistory = Tangential::kHistory + Rolling::kHistory;
  static constexpr bool kReachesBeyondContact = Cohesion::kReachesBeyondContact;

  // Every slot's constants for one material pair.
  struct Coefficients {
    typename Normal::Coefficients normal;
    typename Cohesion::Coefficients cohesion;
    typename Damping::Coefficients damping;
    typename Tangential::Coefficients tangential;
    typename Rolling::Coefficients rolling;
  };
  static Coefficients mix(const Material& a, const Material& b, const PairParameters& p) {
    Coefficients c;
    c.normal = Normal::mix(a, b, p);
    c.cohesion = Cohesion::mix(a, b, p, c.normal);
    c.damping = Damping::mix(a, b, p, c.normal);
    c.tangential = Tangential::mix(a, b, p, c.normal);
    c.rolling = Rolling::mix(a, b, p, c.normal);
    return c;
  }
  // Reach beyond touching of a pair with effective radius r_eff (0 without cohesion).
  static TILLAGE_ALWAYS_INLINE double reach(const Coefficients& c, double r_eff) { return Cohesion::range(c.cohesion, r_eff); }
  // The tangential history first, then the rolling one, as evaluate_contact lays them out.
  static std::array<double, kHistory> history_swap_sign() {
    std::array<double, kHistory> s{};
    for (int k = 0; k < Tangential::kHistory; ++k) s[k] = Tangential::kSwapSign[k];
    for (int k = 0; k < Rolling::kHistory; ++k) s[Tangential::kHistory + k] = Rolling::kSwapSign[k];
    return s;
  }
};

// One contact, all slots in the fixed order. `history` points at Model::kHistory doubles.
template <class Model>
TILLAGE_ALWAYS_INLINE void evaluate_contact(const ContactGeometry& g, const typename Model::Coefficients& c, double dt,
                                            double* history, ContactResult& r) {
  Model::Normal::apply(g, c.normal, r);
  Model::Cohesion::apply(g, c.cohesion, r);
  const double vn = g.v_rel.dot(g.n);  // > 0 approaching
  const double damping = Model::Damping::coefficient(c.damping, r.normal_stiffness, g.m_eff) * vn;
  r.normal_force += damping;
  r.friction_load += damping;  // Coulomb acts on the whole (repulsive + viscous) normal force
  // The dashpot may pull briefly just before separation; the EDEM damping ratio is calibrated for
  // exactly this unclamped law, so it is kept (the Coulomb and rolling limits clamp their load).
  Model::Tangential::template apply<typename Model::Damping>(g, c.tangential, c.damping, dt, history, r);
  Model::Rolling::apply(g, c.rolling, dt, history + Model::Tangential::kHistory, r);
}

}  // namespace tillage::dem
