#pragma once
/// \file coupled_branch.hpp
/// The coupled model as a continuation problem: state x = (q, u) with the posture joint
/// unknowns q (5) and the free beam unknowns u (2N); parameter λ ∈ [0, 1] along a straight
/// path a(λ) = a_start + λ (a_end − a_start) between two activation vectors. And the sweep
/// driver that traces a branch with its events (pattern changes, onset and loss of contact,
/// vocal-process closure).
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/LU>

#include "vfbeam/continuation/engine.hpp"
#include "vfbeam/solvers/coupled_model.hpp"
#include "vfbeam/solvers/sparse_ldlt.hpp"

namespace vfbeam {

struct ActivationPath {
  Activations start, end;
  Activations at(double lambda) const;
};

class CoupledProblem : public continuation::Problem {
public:
  CoupledProblem(const CoupledSettings& settings, ActivationPath path);

  int size() const override { return 5 + beam_.unknowns(); }
  void residual(const Eigen::VectorXd& x, double lambda, Eigen::VectorXd& F) override;
  /// max(posture ‖D r‖∞ / 0.01 N, beam scaled ‖R‖ / ‖F_beam‖): dimensionless.
  double residual_norm(const Eigen::VectorXd& F) const override;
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
  /// (A reference to the problem's cache: valid until the next call.)
  const BeamSolution& shape(const Eigen::VectorXd& x, double lambda, SectionProperties* section = nullptr);
  /// The same, moved out of the cache (the next shape() call computes it again).
  BeamSolution take_shape(const Eigen::VectorXd& x, double lambda, SectionProperties* section = nullptr);
  const ActivationPath& path() const { return path_; }

private:
  CoupledSettings settings_;
  ActivationPath path_;
  PostureModel posture_;
  HermiteBeam beam_;
  Eigen::Matrix<double, 5, 1> D_;
  mutable double beam_ref_ = 1.0;
  // Linearisation.
  Eigen::Matrix<double, 5, 5> Jpp_;
  Eigen::PartialPivLU<Eigen::Matrix<double, 5, 5>> lu_;
  Eigen::SparseMatrix<double> Jbb_;
  SparseLdlt ldlt_;
  Eigen::Matrix<double, Eigen::Dynamic, 5> Jbq_;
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
  void set_beam(const BeamLoad& load, const SectionProperties* section = nullptr);
  BeamLoad beam_load_;     // the load beam_ is set up for
  bool beam_set_ = false;
};

/// One point of a traced branch, with what the sweep reports.
struct BranchPoint {
  double lambda = 0;
  Activations activations;
  continuation::PointKind kind = continuation::PointKind::regular;
  std::string label;
  PostureOutputs posture;
  SectionProperties section;
  BeamSolution shape;
  Eigen::VectorXd u;     ///< free beam unknowns
};

struct BranchEvent {
  std::string kind;      ///< pattern_change, contact_onset, contact_loss, vocal_process_closure,
                         ///< vocal_process_opening, fold
  double lambda = 0;
  Activations activations;
  std::string detail;    ///< e.g. "bowed->hourglass"
};

struct SweepOptions {
  ActivationPath path;
  std::vector<double> at;      ///< λ values with an exact point (and a profile file)
  double max_step = 0.05;      ///< largest arclength step
  double event_tol = 1e-6;     ///< events located to this in λ
  void validate() const;       ///< throws InvalidInput
};

struct SweepResult {
  continuation::Status status = continuation::Status::finished;
  std::string message;
  std::vector<BranchPoint> points;
  std::vector<BranchEvent> events;
  int corrector_failures = 0;
  continuation::WorkCounters work;  ///< the continuation engine's
  double seconds = 0;
};

/// Trace the branch from λ = 0 to λ = 1. `progress` sees λ of every accepted point.
SweepResult run_sweep(const CoupledSettings& settings, const SweepOptions& options,
                      const std::function<void(double)>& progress = {});

}  // namespace vfbeam
