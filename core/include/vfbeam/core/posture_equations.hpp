#pragma once
/// \file posture_equations.hpp
/// The equations of the posture model (docs/posture.md §3–§9), templated on the scalar
/// type so that the solvers can differentiate them exactly (forward-mode automatic
/// differentiation). Everything here is physics; no solver code.
///
/// Joint unknowns q = (ξ_a [m], ψ_a [m], θ_a [rad], ε_t [-], ε_r [-]).
#include <array>
#include <cmath>
#include <type_traits>

#include <Eigen/Core>

#include "vfbeam/core/muscle.hpp"
#include "vfbeam/core/posture_parameters.hpp"

namespace Eigen {
template <typename DerivativeType>
class AutoDiffScalar;
}

namespace vfbeam {

/// The five muscle activations, each in [0, 1].
struct Activations {
  double lca = 0, ia = 0, pca = 0, ct = 0, ta = 0;
  /// Per tissue in model order; the ligament and the mucosa get 0.
  std::array<double, kTissues> per_tissue() const { return {lca, ia, pca, ct, ta, 0.0, 0.0}; }
  /// The activation of muscle m.
  double& operator[](Muscle m) { return muscle(static_cast<int>(index_of(m))); }
  double operator[](Muscle m) const { return muscle(static_cast<int>(index_of(m))); }
  /// Muscle k ∈ [0, 5) in model order (index_of(Muscle): lca, ia, pca, ct, ta; the Tissue
  /// enum's first five), for loops over the muscles by position.
  double& muscle(int k) { return *std::array<double*, 5>{&lca, &ia, &pca, &ct, &ta}[static_cast<std::size_t>(k)]; }
  double muscle(int k) const { return per_tissue()[static_cast<std::size_t>(k)]; }
  /// Throws InvalidInput("a_lca", …) etc. for values outside [0, 1] or NaN.
  void validate() const;
};

/// How the collision angle θ_col of the arytenoid reaction is found (docs/posture.md §7.4).
enum class CollisionSearch {
  original,     ///< the original capped fixed-step gradient descent (101 updates, μ = 100)
  closed_form,  ///< the converged angle: ξ02(θ_col) = 1 µm exactly
};

/// Which side of the collision switch (ξ02 ≤ 0) the reaction is evaluated on. `switched` is
/// the model; the other two are the smooth pieces a solver uses to handle the switch.
enum class CollisionBranch { switched, active, inactive };

struct PostureModelOptions {
  bool collision = true;  ///< LimitCollision switch (docs/posture.md §7.1)
  CollisionSearch search = CollisionSearch::original;
  CollisionBranch branch = CollisionBranch::switched;
};

template <class S>
struct JointState {
  S xi_a, psi_a, theta_a, eps_t, eps_r;
};

namespace posture {

using std::cos;
using std::exp;
using std::sin;
using std::abs;

/// Passive stress σ_p(ε), docs/posture.md §3.1 [Pa].
template <class S>
S passive_stress(const TissueParameters& t, const S& eps) {
  if (eps < t.eps1) return S(0.0);
  S s = -(t.sigma0_Pa / t.eps1) * (eps - t.eps1);
  if (eps > t.eps2) {
    const S d = t.B * (eps - t.eps2);
    s += t.sigma2_Pa * (exp(d) - 1.0 - d);
  }
  return s;
}

/// Active stress at zero strain rate, σ_a = a σ_m max(0, 1 − b (ε − ε_m)²) (docs/posture.md §3.2, g ≡ 1) [Pa].
template <class S>
S active_stress(const TissueParameters& t, double a, const S& eps) {
  const S f = 1.0 - t.b * (eps - t.eps_m) * (eps - t.eps_m);
  if (!(f > 0.0) || a == 0.0 || t.sigma_m_Pa == 0.0) return S(0.0);
  return a * t.sigma_m_Pa * f;
}

/// Adductory strain ε_a (docs/posture.md §4, Titze 2006 eq. 3.74).
template <class S>
S adductory_strain(const PostureParameters& p, const JointState<S>& q) {
  return -(1.0 / p.Lg0_m) *
         (p.y_caj_m * (1.0 - cos(q.theta_a)) - (p.x_caj_m - p.x02_rest_m) * sin(q.theta_a) + q.psi_a);
}

/// Total VF strain ε_VF = ε_r + ε_t + ε_a.
template <class S>
S vf_strain(const PostureParameters& p, const JointState<S>& q) {
  return q.eps_r + q.eps_t + adductory_strain(p, q);
}

/// Strain of each tissue (docs/posture.md §4).
template <class S>
std::array<S, kTissues> tissue_strains(const PostureParameters& p, const JointState<S>& q) {
  std::array<S, kTissues> e;
  for (int m = 0; m < 3; ++m) e[m] = -p.coef * (p.tissue[m].gamma_m / p.tissue[m].L0_m) * q.theta_a;
  const double L0_ct = p.tissue[static_cast<int>(Tissue::ct)].L0_m;
  e[3] = -(p.Lg0_m / L0_ct) * (q.eps_t / p.cos_phi + (p.w_ct_m / p.h_ta_m) * q.eps_r);
  const S evf = vf_strain(p, q);
  e[4] = evf;
  e[5] = evf;
  e[6] = evf;
  return e;
}

/// Vocal-process x coordinate ξ02 (half-width of the glottis at the vocal process) at angle θ [m].
template <class S>
S xi02_at(const PostureParameters& p, const S& xi_a, const S& theta) {
  return p.x_caj_m - (p.x_caj_m - p.x02_rest_m) * cos(theta) + p.y_caj_m * sin(theta) + xi_a;
}

/// Glottal half-angle θ_G = atan(ξ02 / L_g) with the glottal length L_g = Lg0 (1 + ε_VF) [rad]
/// (docs/posture.md §9.3; L_g > 0 for every admissible strain, so atan2 is the same angle).
template <class S>
S glottal_half_angle(const PostureParameters& p, const JointState<S>& q) {
  using std::atan2;
  return atan2(xi02_at(p, q.xi_a, q.theta_a), p.Lg0_m * (1.0 + vf_strain(p, q)));
}

/// Vocal-process y coordinate ψ02 [m] (docs/posture.md §9.2).
template <class S>
S psi02(const PostureParameters& p, const JointState<S>& q) {
  return p.y_caj_m * (1.0 - cos(q.theta_a)) - (p.x_caj_m - p.x02_rest_m) * sin(q.theta_a) + q.psi_a -
         p.Lg0_m * (q.eps_r + q.eps_t);
}

/// Joint stiffness laws (docs/posture.md §5).
template <class S>
S k_x(const S& xi) {
  S k = 1.0 + 2e5 * xi * xi;
  if (abs(xi) > 3e-3) { const S d = abs(xi) - 3e-3; k += 2e13 * d * d * d * d; }
  return 60.0 * k;
}
template <class S>
S k_y(const S& psi) {
  S k = 1.0 + 2e5 * psi * psi;
  if (abs(psi) > 3e-3) { const S d = abs(psi) - 3e-3; k += 2e13 * d * d * d * d; }
  return 200.0 * k;
}
template <class S>
S kappa(const S& theta) {
  S k = 1.0 + 10.0 * theta * theta;
  if (abs(theta) > 0.3) { const S d = abs(theta) - 0.3; k += 1e4 * d * d * d * d; }
  return 0.005 * k;
}
template <class S>
S k_t(const PostureParameters& p, const S& eps_t, const S& eps_r) {
  const S dt = p.Lg0_m * eps_t, dr = p.Lg0_m * eps_r;
  S k2 = 1.0 + 1e6 * dt * dt;
  if (abs(dt) > 1.5e-3) { const S d = abs(dt) - 1.5e-3; k2 += 2e14 * d * d * d * d; }
  return 500.0 * (1.0 + (30.0 / (M_PI * p.h_ta_m)) * abs(dr)) * k2;
}
template <class S>
S k_r(const PostureParameters& p, const S& eps_t, const S& eps_r) {
  const S dt = p.Lg0_m * eps_t, th = p.Lg0_m * eps_r / p.h_ta_m;
  S k2 = 1.0 + 40.0 * th * th;
  if (abs(th) > 0.2) { const S d = abs(th) - 0.2; k2 += 2e5 * d * d * d * d; }
  return 0.05 * (1.0 + 1500.0 * abs(dt)) * k2;
}

namespace detail {

/// The original code's search for θ_col as it is written: capped gradient descent on
/// (ξ02(θ) − 1 µm)² from θ_a, step −100 ∂/∂θ, at most 101 steps, each evaluating sin θ and
/// cos θ (docs/posture.md §7.4). The reference for collision_search.
template <class S>
S original_collision_search(const PostureParameters& p, const S& xi_a, const S& theta_a) {
  constexpr double target = 1e-6;
  S theta = theta_a;
  for (int n = 0;; ++n) {
    const S X = xi02_at(p, xi_a, theta);
    if ((X > 0.0 && X < target) || n > 100) return theta;
    const S G = 2.0 * (X - target) * ((p.x_caj_m - p.x02_rest_m) * sin(theta) + p.y_caj_m * cos(theta));
    theta = theta - 100.0 * G;
  }
}

/// The same search with the iterates' trigonometry carried along (docs/posture.md §7.4):
/// ξ02(θ) = K − P(θ) and ξ02'(θ) = Q(θ) with K = x_CAJ + ξ_a, P = c cos θ − y_CAJ sin θ,
/// Q = c sin θ + y_CAJ cos θ (c = x_CAJ − x̄02), and an update θ → θ + d rotates (P, Q) by d, its
/// sine and cosine from their Taylor series (|d| < 0.02: to 1e-18; larger d directly). The
/// dependency chain of one update is then a handful of multiplications, no division and no
/// trigonometric call; it agrees with original_collision_search to rounding (tested: 1e-12 rad).
template <class S>
S collision_search(const PostureParameters& p, const S& xi_a, const S& theta_a) {
  constexpr double target = 1e-6;
  const double c = p.x_caj_m - p.x02_rest_m, y = p.y_caj_m;
  const S K = p.x_caj_m + xi_a;
  const S st = sin(theta_a), ct = cos(theta_a);
  S P = c * ct - y * st, Q = c * st + y * ct;
  S theta = theta_a;
  for (int n = 0;; ++n) {
    const S X = K - P;  // ξ02(θ)
    if ((X > 0.0 && X < target) || n > 100) return theta;
    const S d = (X - target) * (-200.0 * Q);  // −100 · 2 (ξ02 − 1 µm) ξ02'
    theta = theta + d;
    S sd, cd;
    if (abs(d) < 0.02) {
      const S d2 = d * d, d4 = d2 * d2;
      sd = d * ((1.0 - d2 * (1.0 / 6.0)) + d4 * (1.0 / 120.0 - d2 * (1.0 / 5040.0)));
      cd = (1.0 - 0.5 * d2) + d4 * (1.0 / 24.0 - d2 * (1.0 / 720.0));
    } else {
      sd = sin(d);
      cd = cos(d);
    }
    const S P_next = P * cd - Q * sd;
    Q = Q * cd + P * sd;
    P = P_next;
  }
}

}  // namespace detail

/// Collision angle θ_col (docs/posture.md §7.4), for S = double or an Eigen::AutoDiffScalar.
template <class S>
S collision_angle(const PostureParameters& p, const S& xi_a, const S& theta_a, CollisionSearch search) {
  if (search == CollisionSearch::closed_form) {
    constexpr double target = 1e-6;
    const double R = p.R_caj_m();
    const double phi0 = std::atan2(p.x_caj_m - p.x02_rest_m, -p.y_caj_m);
    S arg = (p.x_caj_m + xi_a - target) / R;
    if (arg > 1.0) arg = S(1.0);
    if (arg < -1.0) arg = S(-1.0);
    using std::asin;
    return asin(arg) - phi0;
  }
  if constexpr (std::is_same_v<S, double>) {
    // The search is a pure function of (x_caj, x02_rest, y_caj, ξ_a, θ_a), 101 steps long near
    // the collision, and a quarter of a fit's calls repeat the last one (the residuals at one
    // state for several activations, its norm, the outputs): each thread keeps its last value.
    struct Last {
      double x_caj = NAN, x02 = NAN, y_caj = NAN, xi = NAN, th = NAN, result = NAN;
    };
    thread_local Last last;
    if (last.xi == xi_a && last.th == theta_a && last.x_caj == p.x_caj_m && last.x02 == p.x02_rest_m &&
        last.y_caj == p.y_caj_m)
      return last.result;
    const double theta = detail::collision_search(p, xi_a, theta_a);
    last = Last{p.x_caj_m, p.x02_rest_m, p.y_caj_m, xi_a, theta_a, theta};
    return theta;
  } else {
    // θ_col depends on the state only through (ξ_a, θ_a): the search carries those two partial
    // derivatives, and the chain rule gives the caller's. Per component these are the
    // operations of the search on S itself, so for the unit seeds of a Jacobian the result is
    // the same to the bit, at 2/N of the cost.
    using Der = std::decay_t<decltype(xi_a.derivatives())>;
    using Two = Eigen::AutoDiffScalar<Eigen::Matrix<typename Der::Scalar, 2, 1>>;
    const Two th = detail::collision_search(p, Two(xi_a.value(), 2, 0), Two(theta_a.value(), 2, 1));
    return S(th.value(), Der(th.derivatives()[0] * xi_a.derivatives() + th.derivatives()[1] * theta_a.derivatives()));
  }
}

/// The arytenoid collision reaction (F_x [N·m as coded], F_y, τ [N·m]), docs/posture.md §7.2. Zero unless
/// the collision switch is on and ξ02 ≤ 0.
template <class S>
std::array<S, 3> collision_reaction(const PostureParameters& p, const JointState<S>& q,
                                    const PostureModelOptions& o) {
  std::array<S, 3> r{S(0.0), S(0.0), S(0.0)};
  if (!o.collision || o.branch == CollisionBranch::inactive) return r;
  if (o.branch == CollisionBranch::switched && xi02_at(p, q.xi_a, q.theta_a) > 0.0) return r;
  const S th_col = collision_angle(p, q.xi_a, q.theta_a, o.search);
  const double R = p.R_caj_m();
  const S k_col = 20.0 * kappa(q.theta_a) / R;
  const S d = q.theta_a - th_col;
  const S T0 = -k_col * (d + 500.0 * d * d * d);
  const S rx = -(p.x_caj_m - p.x02_rest_m) * cos(q.theta_a) + p.y_caj_m * sin(q.theta_a);
  const S ry = -p.y_caj_m * cos(q.theta_a) - (p.x_caj_m - p.x02_rest_m) * sin(q.theta_a);
  r[0] = T0 * rx;  // units as in the original code (docs/posture.md §7.2, reproduce as is)
  r[1] = T0 * ry;
  r[2] = T0 * R;
  return r;
}

/// Static force and moment balance of the joints for tissue forces F [N] (docs/posture.md §6 without the
/// inertia and damping terms): (CAJ x [N], CAJ y [N], CAJ rotation [N·m], CTJ rotation [N·m],
/// CTJ translation [N]).
template <class S>
std::array<S, 5> joint_balance(const PostureParameters& p, const JointState<S>& q,
                               const std::array<S, kTissues>& F, const PostureModelOptions& o) {
  S sa(0.0), sb(0.0), sg(0.0);
  for (int m = 0; m < kTissues; ++m) {
    sa += p.tissue[m].alpha * F[m];
    sb += p.tissue[m].beta * F[m];
    if (m != 3) sg += p.tissue[m].gamma_m * F[m];
  }
  const auto col = collision_reaction(p, q, o);
  const S Fp = F[4] + F[5] + F[6];
  const S Fct = F[3];
  std::array<S, 5> r;
  r[0] = sa - k_x(q.xi_a) * q.xi_a + col[0];
  r[1] = sb - k_y(q.psi_a) * q.psi_a + col[1];
  r[2] = sg - kappa(q.theta_a) * q.theta_a + col[2];
  r[3] = p.w_ct_m * Fct - p.h_ta_m * Fp - k_r(p, q.eps_t, q.eps_r) * (p.Lg0_m / p.h_ta_m) * q.eps_r;
  r[4] = Fct * p.cos_phi - Fp - k_t(p, q.eps_t, q.eps_r) * p.Lg0_m * q.eps_t;
  return r;
}

/// Steady-state tissue forces F_m = A_m (σ_p(ε_m) + σ_a(a_m, ε_m)) (Kelvin stresses at rest).
template <class S>
std::array<S, kTissues> steady_forces(const PostureParameters& p, const JointState<S>& q,
                                      const Activations& a) {
  const auto e = tissue_strains(p, q);
  const auto act = a.per_tissue();
  std::array<S, kTissues> F;
  for (int m = 0; m < kTissues; ++m) {
    const TissueParameters& t = p.tissue[m];
    F[m] = t.area_m2 * (passive_stress(t, e[m]) + active_stress(t, act[m], e[m]));
  }
  return F;
}

/// The static residual: joint_balance with the steady-state forces (no vocal-process load;
/// PostureModel::static_residual adds it, see vocal_process_load.hpp).
template <class S>
std::array<S, 5> static_residual(const PostureParameters& p, const JointState<S>& q,
                                 const Activations& a, const PostureModelOptions& o) {
  return joint_balance(p, q, steady_forces(p, q, a), o);
}

}  // namespace posture
}  // namespace vfbeam
