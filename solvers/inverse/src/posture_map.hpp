#pragma once
/// \file posture_map.hpp
/// (private to solvers/inverse) The posture's map from the activations to the beam's drive,
/// z(a) = (ε̄, θ_G, a_ta), with its exact derivative (docs/inverse.md §10).
#include <array>
#include <atomic>

#include <Eigen/Core>

#include "vfbeam/core/posture_parameters.hpp"
#include "vfbeam/solvers/coupled/coupled_model.hpp"
#include "vfbeam/solvers/posture/posture_static_solver.hpp"

namespace vfbeam::fit_detail {

/// Relaxations allowed to the posture map of one representative's search (R4), near the vocal
/// processes' collision; the profiles' maps refuse such points instead.
constexpr int kMapRelaxations = 5;

/// Stalled steps after which the map's posture Newton gives up and the point is refused
/// (PostureStaticOptions::max_stalled_steps). On fit_bench's three fits every solve that
/// converges does so within 16 stalls (a budget of 12 already refuses a few), and the result is
/// the same as without a budget at half the posture residual evaluations: the solves that fail
/// at the collision switch stop after about 500 evaluations instead of 800.
constexpr int kMapStalledSteps = 16;

inline std::array<double, 5> as_array(const Activations& a) { return {a.lca, a.ia, a.pca, a.ct, a.ta}; }

/// The posture's map a ↦ z(a) = (ε̄, θ_G, a_ta) and its derivative dz/da (3 × 5): the static
/// posture solve (Newton from the last joints, the safeguarded path from rest when it fails),
/// and dq/da = −(∂R/∂q)⁻¹ ∂R/∂a by the implicit-function theorem on the balance R(q, a) = 0.
class PostureMap {
public:
  /// `seed`: joints to try Newton from (after the last solve's), before the safeguarded path
  /// from rest (whose relaxation fallback near the vocal processes' collision is slow).
  /// `relaxations`: how many times a failed Newton may still fall back on the safeguarded path
  /// (the relaxation: 20 ms, and about 150 ms on the collision switch) rather than refuse the point.
  explicit PostureMap(const CoupledSettings& s, const JointState<double>* seed = nullptr, int relaxations = 0)
      : model_(posture_parameters(s.set, s.posture_overrides), s.posture), options_(s.posture_solver),
        relaxations_(relaxations) {
    options_.max_stalled_steps = kMapStalledSteps;
    if (seed) {
      seed_ = *seed;
      have_seed_ = true;
    }
  }
  const JointState<double>& joints() const { return q_; }
  /// z(p) = (ε̄, θ_G, a_ta) at activations p and, with Z, dz/da (3 × 5); false when the
  /// posture solve fails (or is refused: a failed Newton without relaxations left) or Z is not
  /// finite. A repeated p is not solved again.
  bool map(const std::array<double, 5>& p, Eigen::Vector3d& z, Eigen::Matrix<double, 3, 5>* Z);
  int solves = 0;
  int relaxations = 0;  ///< of the solves, those that ran the odeint relaxation

private:
  PostureModel model_;
  PostureStaticOptions options_;
  int relaxations_ = 0;
  JointState<double> q_{}, seed_{};
  bool have_q_ = false, have_seed_ = false, have_last_ = false, z_dirty_ = true;
  std::array<double, 5> last_p_{};
  Eigen::Vector3d z_;
  Eigen::Matrix<double, 3, 5> Z_;
};

/// The posture solves of a fit's maps, summed over its tasks (FitResult::posture_solves, and
/// their relaxations in FitResult::posture_relaxations).
struct PostureCounts {
  std::atomic<int> solves{0}, relaxations{0};
  PostureCounts& operator+=(const PostureMap& pm) {
    solves += pm.solves;
    relaxations += pm.relaxations;
    return *this;
  }
};

}  // namespace vfbeam::fit_detail
