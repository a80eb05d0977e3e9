#pragma once
/// \file engine.hpp
/// Pseudo-arclength continuation of F(x, λ) = 0 (Keller): tangent or secant predictor, Newton
/// corrector on the bordered system solved by block elimination with the problem's own
/// factorisation (one step of iterative refinement; a sparse LU of the bordered matrix as the
/// fallback), step-size control on the Newton count and the tangent angle, fold detection
/// (sign change of the λ component of the tangent) and location, user events located by
/// bisection or the Illinois method (also inside a jump over a discontinuity of F, by
/// corrections at fixed λ between the jump's ends), output exactly at requested λ values, stop
/// rules and a record of every point. One Engine may run several problems at once: run() keeps
/// all of a run's state in the run.
#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "vfbeam/continuation/event.hpp"
#include "vfbeam/continuation/problem.hpp"

namespace vfbeam::continuation {

/// Two parameter values closer than this are the same point of a branch (a requested λ and
/// the point placed there; a branch point looked up by its λ).
inline constexpr double kSameParameter = 1e-12;
/// Whether a and b are the same point of a branch by kSameParameter.
inline bool same_parameter(double a, double b) { return std::abs(a - b) <= kSameParameter; }

/// How the next point is predicted from the current one (x_n, t_n) and the previous one.
enum class Predictor {
  tangent,  ///< x_n + h t_n (error O(h²))
  secant,   ///< x_n + h (x_n − x_{n−1}) / ‖x_n − x_{n−1}‖ (error O(h²))
  cubic,    ///< cubic Hermite through x_{n−1}, t_{n−1}, x_n, t_n, extrapolated (error O(h⁴));
            ///< the corrector's hyperplane stays normal to t_n
};

struct Options {
  double lambda_min = 0.0, lambda_max = 1.0;  ///< the run stops when λ leaves this interval
  double initial_step = 0.05;    ///< arclength step h0
  double min_step = 1e-7;        ///< smallest step before giving up
  double max_step = 0.1;         ///< largest step
  int max_points = 10000;        ///< stop after this many branch points
  double max_arclength = 1e9;    ///< stop after this arclength
  int max_corrector_iterations = 12;
  /// The corrector fails once this many iterations in a row have not lowered the residual
  /// to a new minimum, at least 10 % below its best so far (Newton cycling, e.g. at a
  /// discontinuity of F, whose period-2 cycle can creep down by round-off or by a few per
  /// cent per cycle; a converging Newton or chord iteration gains far more).
  int max_stalled_iterations = 3;
  int target_corrector_iterations = 4;  ///< grow the step below half of this, shrink above
  double corrector_tol = 1e-9;   ///< Problem::residual_norm at convergence
  /// Reuse the corrector's last linearisation (one Newton step away, within the corrector
  /// tolerance) for the tangent at a new point instead of linearising again.
  bool reuse_linearization = true;
  /// Chord Newton in the corrector: keep a linearisation while each iteration cuts the
  /// residual by 4 or more, linearise again otherwise.
  bool chord_newton = false;
  double max_tangent_angle_rad = 0.5;   ///< reject steps that turn the tangent more than this
  double event_tol = 1e-6;       ///< events and folds are located to this in λ
  Predictor predictor = Predictor::tangent;  ///< secant and cubic need two points (tangent before)
  /// λ values at which a point is computed exactly; one that falls inside a jump over a
  /// discontinuity (no solution on the branch there) gets no point.
  std::vector<double> output_at;
  int direction = +1;            ///< initial direction of λ: +1 increasing, −1 decreasing
  /// Piecewise-smooth problems: when the corrector fails at the smallest step, try to jump
  /// over a discontinuity of F by corrections at fixed λ + δ, δ = 10·event_tol … max_jump
  /// (geometric), and record the jump as an event of kind jump; events between the jump's ends
  /// are located by corrections at fixed λ there. 0 disables jumps.
  double max_jump = 0.0;
  void validate() const;         ///< throws std::invalid_argument naming the field
};

enum class PointKind { regular, start, requested, fold, event, end };
const char* to_string(PointKind k);

struct Point {
  double s = 0;           ///< arclength from the start
  double lambda = 0;
  Eigen::VectorXd x;
  double tangent_lambda = 0;  ///< λ component of the unit tangent
  int corrector_iterations = 0;
  double residual_norm = 0;
  PointKind kind = PointKind::regular;
  std::optional<Event> event;  ///< set for the points of kind event and fold
  bool requested = false;      ///< λ is one of Options::output_at (kind requested, start or end)
};

/// A continuous event: located where g changes sign (g < 0 against g ≥ 0).
struct ContinuousEvent {
  std::string name;
  std::function<double(const Eigen::VectorXd& x, double lambda)> g;
};
/// A discrete event: located where the label changes (bisection).
struct LabelEvent {
  std::string name;
  std::function<int(const Eigen::VectorXd& x, double lambda)> label;
};

enum class Status {
  finished,          ///< λ reached the end of its interval
  max_points,        ///< point limit
  max_arclength,     ///< arclength limit
  step_too_small,    ///< the corrector failed at the smallest step
  stopped_by_callback,
  start_failed,      ///< the start point did not converge
};
const char* to_string(Status s);

/// What a run cost, in calls of the problem.
struct WorkCounters {
  int residual_evaluations = 0;    ///< calls of Problem::residual
  int linearizations = 0;          ///< calls of Problem::linearize
  int linear_solves = 0;           ///< right sides solved with the problem's factorisation
  int fallback_solves = 0;         ///< bordered solves that used the sparse-LU fallback
  int tangents = 0;                ///< tangent computations
  int event_corrections = 0;       ///< corrections spent locating events, folds and requested λ
};

struct Result {
  Status status = Status::finished;
  std::string message;
  std::vector<Point> points;      ///< every accepted point, in order (including special ones)
  int corrector_failures = 0;     ///< rejected steps
  WorkCounters work;
  double seconds = 0;
};

/// Called once for every recorded point, in order; return false to stop. A point recorded on
/// the bound of the λ interval before the run knew it would end there (a requested λ, an event,
/// the far end of a jump) becomes the `end` point of Result::points after its call.
using Callback = std::function<bool(const Point&)>;

class Engine {
public:
  explicit Engine(Options options);
  void add_event(ContinuousEvent e) { continuous_.push_back(std::move(e)); }
  void add_event(LabelEvent e) { labels_.push_back(std::move(e)); }
  const Options& options() const { return o_; }

  /// Continue from an approximate solution (x0, λ0): x0 is first corrected at fixed λ0.
  /// Reentrant: runs on different problems may proceed at once on one Engine (the event
  /// functions are then called from each run's thread).
  Result run(Problem& problem, const Eigen::VectorXd& x0, double lambda0, const Callback& cb = {}) const;

  /// Unit tangent at a converged point (x, λ), oriented to have a positive product with
  /// `reference` (a previous tangent, or (0, ±1) for the first point). Exposed for tests.
  bool tangent(Problem& problem, const Eigen::VectorXd& x, double lambda, const Eigen::VectorXd& ref_x,
               double ref_lambda, Eigen::VectorXd& t_x, double& t_lambda) const;

private:
  Options o_;
  std::vector<ContinuousEvent> continuous_;
  std::vector<LabelEvent> labels_;

  // The numerical kernels, on the workspace of one run (defined in engine.cpp): its arclength
  // weights, counters, current linearisation and solve workspaces.
  struct Workspace;
  /// p.linearize with the workspace's bookkeeping.
  bool linearize(Workspace& ws, Problem& p, const Eigen::VectorXd& x, double lambda) const;
  /// F_λ and F_x⁻¹ F_λ at the current linearisation (once per linearisation); with a residual,
  /// also −F_x⁻¹ residual into the workspace in the same solve (returns whether it did).
  bool prepare_parameter_solve(Workspace& ws, Problem& p, const Eigen::VectorXd* residual = nullptr) const;
  /// Solve [F_x F_λ; cᵀ d][dx; dλ] = [r; ρ] at the current linearisation (block elimination
  /// when F_x was factorised, else the sparse-LU fallback). a_known = F_x⁻¹ F_λ when known;
  /// b_in_workspace: F_x⁻¹ r is already in the workspace.
  bool bordered_solve(Workspace& ws, Problem& p, bool factored, const Eigen::VectorXd& Fl, const Eigen::VectorXd& c,
                      double d, const Eigen::VectorXd& r, double rho, Eigen::VectorXd& dx, double& dl,
                      const Eigen::VectorXd* a_known = nullptr, bool r_is_zero = false,
                      bool b_in_workspace = false) const;
  /// Newton on F = 0 with the constraint cᵀ(x − x_p) + d(λ − λ_p) = 0 (c = W²t_x, d = t_λ),
  /// or at fixed λ when fix_lambda. Returns iterations, or −1 on failure.
  int correct(Workspace& ws, Problem& p, Eigen::VectorXd& x, double& lambda, const Eigen::VectorXd& tx, double tl,
              const Eigen::VectorXd& xp, double lp, bool fix_lambda, double& rnorm) const;
  /// The unit tangent (see the public tangent), linearising again or reusing the last
  /// linearisation of the workspace.
  bool tangent(Workspace& ws, Problem& p, const Eigen::VectorXd& x, double lambda, const Eigen::VectorXd& ref_x,
               double ref_lambda, Eigen::VectorXd& t_x, double& t_lambda, bool relinearize) const;

  // The steps of run(), on the state of one run (defined in engine.cpp).
  struct RunState;
  struct JumpEnd;
  enum class JumpOutcome { none, jumped, stopped };
  /// The result with its status, message, counters and time.
  Result finish(RunState& st, Status status, std::string message) const;
  /// Record a point and pass it to the callback; false when the callback stops the run.
  bool emit(RunState& st, Point pt) const;
  /// λ is one of Options::output_at (to 1e-14).
  bool is_requested(double lambda) const;
  /// The values of every detector at (x, λ): labels, then the signs of the continuous events.
  std::vector<int> detector_values(const Eigen::VectorXd& x, double lambda) const;
  /// The event of detector d (labels first, then continuous events) changing from `from` to
  /// `to` between λ_before and λ.
  Event detector_event(std::size_t d, int from, int to, double lambda, double lambda_before) const;
  /// The first guess at fraction τ of the accepted step from (xa, λa) to (xb, λb): the cubic
  /// Hermite through both ends with their tangents (error O(h⁴)), or the chord.
  void guess_on_segment(const RunState& st, const Eigen::VectorXd& xa, double la, const Eigen::VectorXd& xb,
                        double lb, double tau, Eigen::VectorXd& xo, double& lo) const;
  /// The point at fraction τ of the step, corrected on the hyperplane through the guess
  /// orthogonal to the chord (works through folds).
  bool point_on_segment(RunState& st, const Eigen::VectorXd& xa, double la, const Eigen::VectorXd& xb, double lb,
                        double tau, Eigen::VectorXd& xo, double& lo, double& ro) const;
  /// The point of the step at λ = target, corrected at fixed λ.
  bool point_at_lambda(RunState& st, const Eigen::VectorXd& xa, double la, const Eigen::VectorXd& xb, double lb,
                       double target, Eigen::VectorXd& xo, double& ro) const;
  /// Make (xm, λm) the current point with tangent (txm, tλm) and re-arm the event detectors
  /// (known: their values at xm are in labels_new, g_new already).
  void move_to(RunState& st, const Eigen::VectorXd& xm, double lm, const Eigen::VectorXd& txm, double tlm,
               bool known) const;
  /// At the smallest step: jump over a discontinuity of F by corrections at fixed λ + δ.
  JumpOutcome try_jump(RunState& st) const;
  /// The detector changes between the ends of a jump, located by corrections at fixed λ, as
  /// points in order of λ.
  std::vector<Point> locate_in_jump(RunState& st, const JumpEnd& a, const JumpEnd& b) const;
  /// Requested outputs, events and folds on the accepted step to (xn, λn), located, sorted
  /// and recorded; false when the callback stops the run.
  bool locate_specials(RunState& st, const Eigen::VectorXd& xn, double ln, double tln, double rn, double ds,
                       double seg_end_tau) const;
};

}  // namespace vfbeam::continuation
