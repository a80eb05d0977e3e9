#pragma once
/// \file coupled_problem.hpp
/// The coupled model as a continuation problem: state x = (q, u) with the posture joint
/// unknowns q (5) and the free beam unknowns u (2N); parameter λ ∈ [0, 1] along a straight
/// path a(λ) = a_start + λ (a_end − a_start) between two activation vectors
/// (docs/coupling.md). Its observation operator (the glottal frame, the half-gap at given x1)
/// is GlottalFrame's (glottal_frame.hpp); the sweep driver that traces its branch is
/// coupled_branch.hpp's.
#include <cmath>
#include <vector>

#include <Eigen/LU>

#include "vfbeam/continuation/engine.hpp"
#include "vfbeam/solvers/beam/sparse_ldlt.hpp"
#include "vfbeam/solvers/coupled/coupled_model.hpp"
#include "vfbeam/solvers/coupled/glottal_frame.hpp"

namespace vfbeam {

struct ActivationPath {
  Activations start, end;
  Activations at(double lambda) const;
};

/// Under two-way coupling (CoupledSettings::coupling, docs/coupling.md §5, docs/variants.md §2) the posture rows
/// carry the fold's load on the vocal process, scaled by the coupling strength s ∈ [0, 1]
/// (s = 1 is the model; intermediate s are the homotopy from the one-way solution):
///   F = s R_L (cos θ_G, sin θ_G) and the moment s M(L) = −s K_p φ(L) on θ_a,
/// entered as Q = Jᵀ F (VocalProcessLoad). R_L(u, q) is the beam's posterior reaction
/// (HermiteBeam::support_reactions). The moment's sign is that of the virtual work of the
/// posterior spring ½ K_p (φ(L) − φ_vp)², with φ_vp the vocal process's rotation in the
/// beam's sense (clockwise in the posture frame: +w is the tangent turned clockwise), which
/// is −θ_a: Q_θ = −∂/∂θ_a = −K_p φ(L). The Jacobian includes every new block exactly.
class CoupledProblem : public continuation::Problem {
public:
  CoupledProblem(const CoupledSettings& settings, ActivationPath path);
  /// The coupling strength s ∈ [0, 1] (1 under two-way coupling, 0 under one-way by default).
  void set_coupling_strength(double s) { strength_ = s; }
  double coupling_strength() const { return strength_; }
  /// Follow another straight activation path (the beam's set-up is kept).
  void set_path(const ActivationPath& path) {
    path_ = path;
    shape_lambda_ = NAN;  // the cached shape belongs to the old path
  }
  /// The load the fold puts on the vocal process at state x and λ, at strength 1 [N, N·m]
  /// (zero in the one-way model's sense only if R_L = 0 and φ(L) = 0).
  VocalProcessLoad fold_load(const Eigen::VectorXd& x, double lambda);
  /// ∂F/∂s at the last linearisation: the posture rows of Q at strength 1, zero beam rows.
  void coupling_derivative(Eigen::VectorXd& F_s) const;
  /// ∂F/∂a · direction at the last linearisation: the derivative of the residual along a
  /// change of the activations (F is affine in them: the posture balance, and the beam
  /// through M_c,0(a_ta)).
  void activation_derivative(const Activations& direction, Eigen::VectorXd& F_a) const;
  /// Deprecated: the glottal frame is GlottalFrame's (glottal_frame.hpp), the observation
  /// operator of a CoupledProblem's state; these forward to it.
  using FramePoint = GlottalFramePoint;
  [[deprecated("use GlottalFrame(problem).sample_gap_gradient")]]
  void sample_gap_gradient(const Eigen::VectorXd& x, double lambda, int k, Eigen::VectorXd& grad);
  [[deprecated("use GlottalFrame(problem).point")]]
  void frame_point(const Eigen::VectorXd& x, double lambda, int e, double xi, FramePoint& p, bool gradients);
  [[deprecated("use GlottalFrame(problem).half_gaps_at")]]
  void half_gaps_at(const Eigen::VectorXd& x, double lambda, const std::vector<double>& x1_m,
                    Eigen::VectorXd& gap_m, Eigen::MatrixXd* grad = nullptr, int* beyond_end = nullptr);

  int size() const override { return 5 + beam_.unknowns(); }
  void residual(const Eigen::VectorXd& x, double lambda, Eigen::VectorXd& F) override;
  /// max(posture ‖D r‖∞ / 0.01 N, beam scaled ‖R‖ above its round-off floor / ‖F_beam‖) of
  /// F = F(x, λ): dimensionless, a function of its arguments (docs/coupling.md §6). The floor
  /// at x is subtracted where the beam residual lies within 100 times a bound of it
  /// (BeamSolver::residual_floor_bound); above, the norm is at most 1 % high.
  double residual_norm(const Eigen::VectorXd& x, double lambda, const Eigen::VectorXd& F) override;
  /// The point solver's promise at the floor (docs/coupling.md §6, docs/beam.md §8): an
  /// iterate whose norm is within tol only because the floor was subtracted is accepted when
  /// the correction dx that led to it moved no deflection by more than
  /// BeamSolverOptions::precision_limited_accuracy of the deflection scale and changed the
  /// elements in contact by at most one; never at a predicted point (dx empty).
  bool accept(const Eigen::VectorXd& x, double lambda, const Eigen::VectorXd& F, double tol,
              const Eigen::VectorXd& dx) override;
  bool linearize(const Eigen::VectorXd& x, double lambda) override;
  void parameter_derivative(Eigen::VectorXd& F_lambda) override;
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& y) override;
  void solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& Y) override;
  bool jacobian(Eigen::SparseMatrix<double>& J) override;
  Eigen::VectorXd weights() const override;

  static JointState<double> joints(const Eigen::VectorXd& x) { return {x[0], x[1], x[2], x[3], x[4]}; }
  Eigen::VectorXd beam_state(const Eigen::VectorXd& x) const { return x.tail(beam_.unknowns()); }
  Eigen::VectorXd pack(const JointState<double>& q, const Eigen::VectorXd& u) const;
  PostureOutputs posture_outputs(const Eigen::VectorXd& x) const { return posture_.outputs(joints(x)); }
  /// The shape (post-processing) of state x at λ; also returns the section if asked.
  BeamSolution shape(const Eigen::VectorXd& x, double lambda, SectionProperties* section = nullptr);
  /// The same, moved out of the problem's cache (cheaper right after pattern() or
  /// contact_length() at the same state; the next call post-processes again).
  BeamSolution take_shape(const Eigen::VectorXd& x, double lambda, SectionProperties* section = nullptr);
  /// The glottal pattern and the contact length [m] of state x at λ (post-processed once per
  /// state and kept for the calls that follow at the same state).
  Pattern pattern(const Eigen::VectorXd& x, double lambda);
  double contact_length_m(const Eigen::VectorXd& x, double lambda);
  const ActivationPath& path() const { return path_; }

private:
  friend class GlottalFrame;  // the observation operator reads the posture and the beam set up here
  CoupledSettings settings_;
  ActivationPath path_;
  PostureModel posture_;
  HermiteBeam beam_;
  Eigen::Matrix<double, 5, 1> D_;
  /// The parts of residual_norm at a state: the posture's, the beam's scaled norm, its load's
  /// and the floor subtracted from it (0 where the residual lies far above the floor) [-, N·m].
  struct NormParts {
    double posture = 0, beam = 0, beam_ref = 1, beam_floor = 0;
    double value() const;
  };
  NormParts norm_parts(const Eigen::VectorXd& x, double lambda, const Eigen::VectorXd& F);
  // The round-off floor last computed, with the load and beam unknowns it is of.
  double floor_ = NAN;
  BeamLoad floor_load_;
  Eigen::VectorXd floor_u_;
  // Linearisation.
  Eigen::Matrix<double, 5, 5> Jpp_;
  Eigen::PartialPivLU<Eigen::Matrix<double, 5, 5>> lu_;
  Eigen::SparseMatrix<double> Jbb_;
  SparseLdlt ldlt_;
  Eigen::Matrix<double, Eigen::Dynamic, 5> Jbq_;
  // Two-way coupling: strength s, and the posture-beam block s P Wᵀ (rank 2): P = [Jᵀ(cos θ_G,
  // sin θ_G), e_θ] (5 × 2), W = [∂R_L/∂u, −K_p e_last] (nb × 2); Z = Jbb⁻¹ W, and the posture
  // block of the Schur complement Jpp − s P Zᵀ Jbq is factorised in lu_.
  double strength_ = 0.0;
  double lin_strength_ = 0.0;  // the strength of the last linearisation (solve and jacobian use it)
  bool lin_ok_ = false;        // the last linearisation assembled every block
  Eigen::Matrix<double, 5, 2> P_;
  Eigen::MatrixXd W_, Z_;
  Eigen::Matrix<double, 5, 1> Qs_;  // the posture rows of Q at strength 1
  JointState<double> lin_q_{};      // the joints of the last linearisation
  double dMc0_da_ta_ = 0.0;         // dM_c,0/da_ta there [N·m]
  /// The load at strength 1 for beam unknowns u (beam_ set up for the state's load).
  VocalProcessLoad load_on_vocal_process(const Eigen::VectorXd& u) const;
  Eigen::VectorXd Fl_;
  ResidualSensitivity sens_;
  Eigen::VectorXd rb_, u_, dRde_, dRdt_;  // workspaces
  Eigen::MatrixXd b1_, y1_, rhs2_, yb2_;

  // Cache: the last post-processed shape.
  Eigen::VectorXd shape_x_;
  double shape_lambda_ = NAN;
  BeamSolution shape_cache_;
  SectionProperties shape_section_;

  BeamLoad load_of(const PostureOutputs& o, double lambda) const;
  /// The cached shape of x at λ, post-processed when the state differs from the cached one.
  const BeamSolution& cached_shape(const Eigen::VectorXd& x, double lambda, SectionProperties* section);
  void set_beam(const BeamLoad& load, const SectionProperties* section = nullptr);
  BeamLoad beam_load_;     // the load beam_ is set up for
  bool beam_set_ = false;
};

}  // namespace vfbeam
