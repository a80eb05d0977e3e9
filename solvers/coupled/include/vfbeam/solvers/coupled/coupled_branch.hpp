#pragma once
/// \file coupled_branch.hpp
/// The coupled model as a continuation problem: state x = (q, u) with the posture joint
/// unknowns q (5) and the free beam unknowns u (2N); parameter λ ∈ [0, 1] along a straight
/// path a(λ) = a_start + λ (a_end − a_start) between two activation vectors. And the sweep
/// driver that traces a branch with its events (pattern changes, onset and loss of contact,
/// vocal-process closure).
#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/LU>

#include "vfbeam/continuation/engine.hpp"
#include "vfbeam/solvers/base/progress.hpp"
#include "vfbeam/solvers/coupled/coupled_model.hpp"
#include "vfbeam/solvers/beam/sparse_ldlt.hpp"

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
  /// Gradient of the pattern sample k's half-gap (BeamSolution::pattern_gap_m[k]) with
  /// respect to the state, at state x and λ [m per unit of each unknown]: through θ_G and ε̄
  /// (posture) and the beam unknowns of its element.
  void sample_gap_gradient(const Eigen::VectorXd& x, double lambda, int k, Eigen::VectorXd& grad);
  /// A material point of the fold (element e, ξ ∈ [0, 1]) in the paper's glottal frame, at
  /// state x and λ: its coordinates x1, x2 [m], their derivatives along the fold dx1/dx,
  /// dx2/dx [-], and (when `gradients`) their gradients with respect to the state [m per unit
  /// of each unknown], through θ_G and ε̄ (posture) and the beam unknowns of element e.
  struct FramePoint {
    double x1_m = 0, x2_m = 0, dx1_dx = 0, dx2_dx = 0;
    Eigen::VectorXd grad_x1, grad_x2;
  };
  void frame_point(const Eigen::VectorXd& x, double lambda, int e, double xi, FramePoint& p, bool gradients);
  /// The model's half-gap x2 [m] at the glottal-frame positions x1_m [m] (each ≥ 0) at state x
  /// and λ, by interpolation on the fold's profile: the material point with that x1 is found on
  /// the deformed fold, and x2 taken there. Posterior to the fold's end (the vocal process) the
  /// half-gap continues along the end's tangent (C¹ in x1 and in the state). With `grad` (size m × size()): the gradient of each
  /// half-gap with respect to the state at fixed x1, exact (the material point moves with the
  /// state: ∂x2 − (dx2/dx)/(dx1/dx) ∂x1). `beyond_end` (optional) counts the positions
  /// posterior to the fold's end.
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
  /// What frame_point needs of a state beyond the element: the beam set up for it, the
  /// frame's angle, and the gradients of h, Φ_e and θ_G in the joints.
  struct FrameContext;
  FrameContext frame_context(const Eigen::VectorXd& x, double lambda, bool gradients);
  void frame_point_in(const FrameContext& c, const Eigen::VectorXd& x, int e, double xi, FramePoint& p) const;
  /// The end's tangent slope s = dx2/dx1 = tan(θ_G − atan w'(L)) and (with c.gradients) its
  /// state gradient.
  double end_slope_in(const FrameContext& c, const Eigen::VectorXd& x, Eigen::VectorXd* grad) const;
  /// The cached shape of x at λ, post-processed when the state differs from the cached one.
  const BeamSolution& cached_shape(const Eigen::VectorXd& x, double lambda, SectionProperties* section);
  void set_beam(const BeamLoad& load, const SectionProperties* section = nullptr);
  BeamLoad beam_load_;     // the load beam_ is set up for
  bool beam_set_ = false;
};

/// One point of a traced branch, with what the sweep reports.
struct BranchPoint {
  double lambda = 0;
  Activations activations;
  continuation::PointKind kind = continuation::PointKind::regular;
  std::optional<continuation::Event> event;  ///< the engine's record, for kinds event and fold
  bool requested = false;  ///< λ is one of SweepOptions::at
  /// Empty on the traced branch; for a requested λ inside a jump, which has no point on the
  /// branch: "point solve: " and the status of its point solve.
  std::string note;
  PostureOutputs posture;
  SectionProperties section;
  BeamSolution shape;
  Eigen::VectorXd u;     ///< free beam unknowns
};

/// What happened at a branch event (the CSV's and JSON's `kind`, as to_string names it).
enum class BranchEventKind {
  pattern_change,         ///< the glottal pattern changes (detail "from->to")
  contact_onset,          ///< the fold touches the midline
  contact_loss,           ///< the fold leaves the midline
  vocal_process_closure,  ///< the vocal processes meet (ξ02 crosses 0 downwards)
  vocal_process_opening,  ///< the vocal processes part (ξ02 crosses 0 upwards)
  discontinuity,          ///< the branch jumps (the posture balance at the collision switch)
  fold,                   ///< the branch turns back in λ
};
/// "pattern_change", "contact_onset", …, the names of the enumerators.
const char* to_string(BranchEventKind k);

struct BranchEvent {
  BranchEventKind kind = BranchEventKind::pattern_change;
  double lambda = 0;     ///< the first point with the new state (discontinuity: the jump's far end)
  /// The nearest λ known with the old state: |lambda − lambda_before| bounds the location
  /// error (event_tol, or inside a jump the width of a gap without a branch point);
  /// discontinuity: the λ where the jump starts.
  double lambda_before = 0;
  bool in_jump = false;  ///< located by point solves between the ends of a jump
  Activations activations;
  std::string detail;    ///< e.g. "bowed->hourglass"
};

/// The continuation options of a sweep unless a library user sets others: a cubic predictor,
/// chord Newton, corrector tolerance 1e-9 in at most 15 iterations (5 targeted), steps from
/// 0.02 (capped at max_step) down to 1e-6, events to 1e-6 in λ, and jumps of up to 0.1 in λ
/// over the collision switch (ξ02 = 0), where the posture balance is discontinuous; the
/// largest step is 0.05.
continuation::Options default_sweep_engine_options();

struct SweepOptions {
  ActivationPath path;
  std::vector<double> at;      ///< λ values with an exact point (and a profile file)
  /// The continuation options; engine.max_step is the largest arclength step (default 0.05, in
  /// [1e-6, 1]). The sweep owns three: λ runs over [0, 1] (engine.lambda_min,
  /// engine.lambda_max) and output_at comes from `at`; those must be left at their defaults,
  /// and engine.direction must be +1.
  continuation::Options engine = default_sweep_engine_options();
  /// 0: the branch on the mesh of CoupledSettings::elements; else in [1e-9, 1e-4] m: traced
  /// again on finer meshes (elements_for_accuracy from the worst point's estimate) until every
  /// point's discretisation error's estimate is at most this (SweepResult::elements, traces).
  double accuracy_m = 0.0;
  void validate() const;       ///< throws InvalidInput naming the field (e.g. "engine.min_step")
};

struct SweepResult {
  continuation::Status status = continuation::Status::finished;
  std::string message;
  std::vector<BranchPoint> points;
  std::vector<BranchEvent> events;
  int corrector_failures = 0;
  continuation::WorkCounters work;  ///< the continuation engine's
  double seconds = 0;
  std::vector<std::string> warnings;  ///< branch_warnings of this result, then a sentence per requested λ inside a jump whose point solve failed
  int elements = 0;  ///< the mesh of the branch
  int traces = 1;    ///< branches traced (more than one under SweepOptions::accuracy_m)
  /// The largest discretisation error's estimate over the points [m] (NaN when one has none).
  double discretisation_error_m = 0.0;
};

/// Sentences on what limits a traced branch's validity: branch points whose slope exceeds
/// kSmallDeflectionSlopeBound, bordered solves that took the slower sparse-LU path.
std::vector<std::string> branch_warnings(const SweepResult& r);

/// Trace the branch from λ = 0 to λ = 1. `progress` sees every accepted point (Progress::lambda,
/// done: the points so far); returning false stops the sweep there (status
/// stopped_by_callback, the points so far kept).
SweepResult run_sweep(const CoupledSettings& settings, const SweepOptions& options,
                      const ProgressCallback& progress = {});
/// Deprecated: the callback of λ alone; use the ProgressCallback overload (Progress::lambda).
[[deprecated("use run_sweep with a ProgressCallback (Progress::lambda)")]]
SweepResult run_sweep(const CoupledSettings& settings, const SweepOptions& options,
                      const std::function<bool(double)>& progress);

}  // namespace vfbeam
