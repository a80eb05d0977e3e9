#include "vfbeam/solvers/coupled/coupled_model.hpp"

#include <functional>
#include <limits>

#include "vfbeam/core/invalid_input.hpp"
#include "vfbeam/solvers/coupled/coupled_branch.hpp"
#include "vfbeam/solvers/beam/beam_run.hpp"
#include "vfbeam/solvers/beam/discretisation_error.hpp"

namespace vfbeam {

const char* to_string(Coupling c) { return c == Coupling::two_way ? "two-way" : "one-way"; }

const char* to_string(TwoWayMethod m) {
  switch (m) {
    case TwoWayMethod::condensed_newton: return "condensed_newton";
    case TwoWayMethod::homotopy: return "homotopy";
    case TwoWayMethod::newton: break;
  }
  return "newton";
}

void CoupledSettings::validate() const {
  posture_parameters(set, posture_overrides);
  beam.validate();
  require_in_closed("elements", elements, 1, kMaxBeamElements);
  pattern.validate();
  beam_solver.validate();
  posture_solver.validate();
}

CoupledSolution solve_with_accuracy(CoupledSettings settings, const Activations& a, double accuracy_m, int& elements) {
  return AccurateSolver(std::move(settings), accuracy_m).solve(a, elements);
}

AccurateSolver::AccurateSolver(CoupledSettings settings, double accuracy_m)
    : settings_(std::move(settings)), accuracy_m_(accuracy_m) {
  if (accuracy_m != 0) require_in_closed("accuracy_m", accuracy_m, kMinAccuracy_m, kMaxAccuracy_m);
}
AccurateSolver::~AccurateSolver() = default;
AccurateSolver::AccurateSolver(AccurateSolver&&) noexcept = default;

CoupledSolution AccurateSolver::solve(const Activations& a, int& elements) {
  elements = settings_.elements;
  for (;;) {
    std::unique_ptr<CoupledModel>& model = models_[elements];
    if (!model) {
      CoupledSettings s = settings_;
      s.elements = elements;
      model = std::make_unique<CoupledModel>(std::move(s));
    }
    CoupledSolution s = model->solve(a);
    model->estimate_discretisation_error(s);
    if (accuracy_m_ == 0 || !succeeded(s.status)) return s;
    DiscretisationEstimate e;
    e.error_m = s.shape.discretisation_error_m;
    e.order = discretisation_order(settings_.beam.theory);
    const int next = elements_for_accuracy(accuracy_m_, elements, e);
    if (next == elements) {
      if (!(e.error_m <= accuracy_m_))
        s.shape.warnings.push_back("the discretisation error's estimate " + format_value(e.error_m) +
                                   " m is above the accuracy asked for, " + format_value(accuracy_m_) + " m, on " +
                                   std::to_string(elements) + " elements");
      return s;
    }
    elements = next;
  }
}

double discretisation_error_m(const CoupledSettings& settings, const BeamLoad& load, const Eigen::VectorXd& u) {
  return estimate_discretisation_error(settings.beam, load, settings.anterior, settings.elements, u, settings.beam_solver)
      .error_m;
}

void CoupledModel::estimate_discretisation_error(CoupledSolution& s) const {
  if (!succeeded(s.status) || s.beam.u.size() == 0) return;
  s.shape.discretisation_error_m = discretisation_error_m(settings_, s.load, s.beam.u);
}

std::vector<std::string> CoupledSolution::warnings() const {
  std::vector<std::string> all = posture.warnings;
  all.insert(all.end(), shape.warnings.begin(), shape.warnings.end());
  return all;
}

CoupledModel::CoupledModel(CoupledSettings settings)
    : settings_((settings.validate(), std::move(settings))),
      posture_(posture_parameters(settings_.set, settings_.posture_overrides), settings_.posture),
      beam_(settings_.elements, settings_.anterior),
      beam_solver_(settings_.beam_solver) {}

CoupledModel::~CoupledModel() = default;
CoupledModel::CoupledModel(CoupledModel&&) noexcept = default;

CoupledSolution CoupledModel::solve(const Activations& a, const Eigen::VectorXd* beam_guess,
                                    const JointState<double>* posture_guess) {
  a.validate();
  CoupledSolution s;
  if (posture_guess) {
    s.posture = solve_posture_static(posture_, a, settings_.posture_solver, posture_guess);
    if (!succeeded(s.posture.status)) s.posture = solve_posture_equilibrium(posture_, a, settings_.posture_solver);
  } else {
    s.posture = solve_posture_equilibrium(posture_, a, settings_.posture_solver);
  }
  if (!succeeded(s.posture.status)) {
    s.status = s.posture.status;
    s.message = "posture: " + s.posture.message;
    return s;
  }
  s.beam = solve_beam(s.posture.outputs, a.ta, beam_guess ? *beam_guess : Eigen::VectorXd(), s.load, s.section);
  s.shape = postprocess(beam_, s.section, s.beam.u, settings_.pattern);
  s.status = s.beam.status;
  s.message = "beam: " + s.beam.message;
  if (settings_.coupling == Coupling::two_way && succeeded(s.status)) return solve_two_way(a, std::move(s));
  return s;
}

BeamSolverResult CoupledModel::solve_beam(const PostureOutputs& o, double a_ta, const Eigen::VectorXd& guess,
                                          BeamLoad& load, SectionProperties& section) {
  load = beam_load_from_posture(o, a_ta);
  load.validate();
  section = compute_section(settings_.beam, load);
  beam_.set_problem_with_section(settings_.beam, section, load);
  return beam_solver_.solve(beam_, guess);
}

namespace {

/// Plain Newton on the joint system at fixed λ, at most `max_iterations`; −1 when the residual
/// norm grows beyond 1e3 times its start or stops being finite. From the one-way solution the
/// first step often raises the norm before Newton converges quadratically (at rest: 1.2 → 7.4
/// → 8e-4 → 9e-7 → 2e-13), which a monotone line search would refuse.
int plain_newton(CoupledProblem& p, Eigen::VectorXd& x, double tol, int max_iterations, double& rnorm) {
  Eigen::VectorXd F, dx, step, xt = x;  // step: the last correction (none yet)
  p.residual(xt, 0.0, F);
  rnorm = p.residual_norm(xt, 0.0, F);
  const double start = rnorm;
  for (int it = 0; it < max_iterations; ++it) {
    if (rnorm <= tol && p.accept(xt, 0.0, F, tol, step)) {
      x = xt;
      return it;
    }
    if (!p.linearize(xt, 0.0)) return -1;
    p.solve(F, dx);
    if (!dx.allFinite()) return -1;
    xt -= dx;
    step = -dx;
    p.residual(xt, 0.0, F);
    rnorm = p.residual_norm(xt, 0.0, F);
    if (!std::isfinite(rnorm) || rnorm > 1e3 * start) return -1;
  }
  if (!(rnorm <= tol && p.accept(xt, 0.0, F, tol, step))) return -1;
  x = xt;
  return max_iterations;
}

/// Newton on the posture balance with the beam condensed, for two-way solutions far from the
/// one-way one. From a state whose beam is in equilibrium, the joint Newton step is the Newton
/// step of the 5 posture equations with the beam eliminated (the posture block of the Schur
/// complement, CoupledProblem::linearize); after each step `equilibrate` brings the beam back to
/// equilibrium at the new joints (the beam solver, with its line search and contact). The
/// posture so always sees the load of an actual fold: plain Newton on the joint system instead
/// extrapolates the one-way fold's linearisation, which fails once the posture moves by tenths
/// of a radian (TA = 1: θ_G 0.18 → 0.64 rad). Below a residual norm of 1e-6 the joint Newton of
/// `plain_newton` finishes (quadratic there, without the beam solves). Returns the joint Newton
/// iterations (the outer steps and the final ones), or −1 when the residual norm grows beyond
/// 1e3 times its start, stops being finite, or the beam solve fails.
int condensed_newton(CoupledProblem& p, Eigen::VectorXd& x, double tol, int max_outer, double& rnorm,
                     const std::function<bool(Eigen::VectorXd&)>& equilibrate) {
  Eigen::VectorXd F, dx, xt = x;
  p.residual(xt, 0.0, F);
  rnorm = p.residual_norm(xt, 0.0, F);
  const double start = rnorm;
  for (int it = 0;; ++it) {
    if (rnorm <= 1e-6) {
      const int polish = plain_newton(p, xt, tol, 8, rnorm);
      if (polish < 0) return -1;
      x = xt;
      return it + polish;
    }
    if (it == max_outer) return -1;
    if (!p.linearize(xt, 0.0)) return -1;
    p.solve(F, dx);
    if (!dx.allFinite()) return -1;
    xt -= dx;
    if (!equilibrate(xt)) return -1;
    p.residual(xt, 0.0, F);
    rnorm = p.residual_norm(xt, 0.0, F);
    if (!std::isfinite(rnorm) || rnorm > 1e3 * start) return -1;
  }
}

/// Damped Newton on the joint system at fixed λ: the step is cut to 1 mm / 0.1 rad in the
/// arclength weights and halved (at most 8 times) until the residual norm falls. Returns the
/// iterations, or −1 (then the caller takes the homotopy: from far away Newton crawls).
int joint_newton(CoupledProblem& p, Eigen::VectorXd& x, double tol, int max_iterations, double& rnorm) {
  Eigen::VectorXd F, dx, xt, Ft, step;  // step: the last correction (none yet)
  const Eigen::VectorXd w = p.weights();
  p.residual(x, 0.0, F);
  rnorm = p.residual_norm(x, 0.0, F);
  for (int it = 0; it < max_iterations; ++it) {
    if (rnorm <= tol && p.accept(x, 0.0, F, tol, step)) return it;
    if (!p.linearize(x, 0.0)) return -1;
    p.solve(F, dx);
    if (!dx.allFinite()) return -1;
    double t = std::min(1.0, 1.0 / std::max(1e-300, (w.array() * dx.array()).abs().maxCoeff()));
    bool accepted = false;
    for (int k = 0; k < 8 && !accepted; ++k, t *= 0.5) {
      xt = x - t * dx;
      p.residual(xt, 0.0, Ft);
      const double rt = p.residual_norm(xt, 0.0, Ft);
      if (std::isfinite(rt) && rt < (1.0 - 1e-4 * t) * rnorm) {
        step = xt - x;
        x = xt;
        F = Ft;
        rnorm = rt;
        accepted = true;
      }
    }
    if (!accepted) return -1;
  }
  return rnorm <= tol && p.accept(x, 0.0, F, tol, step) ? max_iterations : -1;
}

/// The joint system with the coupling strength s as the continuation parameter, at the fixed
/// activations of the problem's (constant) path.
class CouplingHomotopy : public continuation::Problem {
public:
  explicit CouplingHomotopy(CoupledProblem& p) : p_(p) {}
  int size() const override { return p_.size(); }
  void residual(const Eigen::VectorXd& x, double s, Eigen::VectorXd& F) override {
    p_.set_coupling_strength(s);
    p_.residual(x, 0.0, F);
  }
  double residual_norm(const Eigen::VectorXd& x, double s, const Eigen::VectorXd& F) override {
    p_.set_coupling_strength(s);
    return p_.residual_norm(x, 0.0, F);
  }
  bool accept(const Eigen::VectorXd& x, double s, const Eigen::VectorXd& F, double tol,
              const Eigen::VectorXd& dx) override {
    p_.set_coupling_strength(s);
    return p_.accept(x, 0.0, F, tol, dx);
  }
  bool linearize(const Eigen::VectorXd& x, double s) override {
    p_.set_coupling_strength(s);
    return p_.linearize(x, 0.0);
  }
  void parameter_derivative(Eigen::VectorXd& F_s) override { p_.coupling_derivative(F_s); }
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& y) override { p_.solve(b, y); }
  void solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& Y) override { p_.solve(B, Y); }
  bool jacobian(Eigen::SparseMatrix<double>& J) override { return p_.jacobian(J); }
  Eigen::VectorXd weights() const override { return p_.weights(); }

private:
  CoupledProblem& p_;
};

}  // namespace

CoupledSolution CoupledModel::solve_two_way(const Activations& a, CoupledSolution one_way) {
  constexpr double kTol = 1e-9;  // as the sweep's corrector
  const ActivationPath here{a, a};
  if (!problem_) problem_ = std::make_unique<CoupledProblem>(settings_, here);
  CoupledProblem& p = *problem_;
  p.set_path(here);
  TwoWayReport report;
  report.one_way_posture = one_way.posture.outputs;
  report.one_way_shape = one_way.shape;
  const Eigen::VectorXd x_one = p.pack(one_way.posture.q, one_way.beam.u);
  Eigen::VectorXd x = x_one;
  p.set_coupling_strength(1.0);
  double rnorm = 0;
  int condensed_factorizations = 0;  // the beam solver's, in the condensed Newton
  int its = plain_newton(p, x, kTol, 8, rnorm);
  if (its < 0) {
    // The beam in equilibrium at the joints of x (its own solver, warm from x's beam state).
    const int nb = beam_.unknowns();
    auto equilibrate = [&](Eigen::VectorXd& xs) {
      BeamSolverResult r;
      try {
        BeamLoad load;
        SectionProperties section;
        r = solve_beam(p.posture_outputs(xs), a.ta, xs.tail(nb), load, section);
      } catch (const InvalidInput&) {
        return false;  // a posture step beyond the model's range
      }
      ++report.condensed_beam_solves;
      condensed_factorizations += r.factorizations;
      if (!succeeded(r.status)) return false;
      xs.tail(nb) = r.u;
      return true;
    };
    x = x_one;
    its = settings_.two_way_condensed_newton ? condensed_newton(p, x, kTol, 30, rnorm, equilibrate) : -1;
    if (its >= 0) {
      report.method = TwoWayMethod::condensed_newton;
    } else {
      x = x_one;
      its = joint_newton(p, x, kTol, 20, rnorm);
    }
  }
  if (its < 0) {
    report.method = TwoWayMethod::homotopy;
    // Two tries: long steps with up to 10 corrector iterations each (the state moves by
    // millimetres and the arclength counts 1 mm as 1; measured on TA = 1: 16 points, against
    // 186 with the sweep's step control), then the sweep's own careful steps.
    continuation::Result r;
    const continuation::Point* full = nullptr;
    for (int attempt = 0; attempt < 2 && !full; ++attempt) {
      continuation::Options o = default_sweep_engine_options();
      o.output_at = {1.0};
      o.max_points = 5000;
      // Smaller steps than a sweep allows: near full coupling some paths (LCA = 1 with TA = 1)
      // need steps below 1e-6 in arclength to get past the collision switch.
      o.min_step = 1e-9;
      if (attempt == 0) {
        o.max_step = 1.0;
        o.initial_step = 0.2;
        o.target_corrector_iterations = 10;
      } else {
        o.max_step = 0.1;
      }
      continuation::Engine engine(o);
      CouplingHomotopy h(p);
      r = engine.run(h, x_one, 0.0);
      report.homotopy_points += static_cast<int>(r.points.size());
      for (const continuation::Point& pt : r.points)
        if (continuation::same_parameter(pt.lambda, 1.0)) { full = &pt; break; }
    }
    p.set_coupling_strength(1.0);
    if (full) {
      x = full->x;
      its = joint_newton(p, x, kTol, 20, rnorm);
    }
    if (!full || its < 0) {
      CoupledSolution failed = std::move(one_way);
      failed.coupling = Coupling::two_way;
      failed.status = SolverStatus::homotopy_failed;
      // No two-way load to report (null in JSON); the beam and posture fields are the one-way
      // solution's, which the beam's status says.
      const double nan = std::numeric_limits<double>::quiet_NaN();
      report.load = {nan, nan, nan};
      failed.beam.status = SolverStatus::homotopy_failed;
      failed.beam.message = "the one-way solution: two-way coupling did not converge";
      failed.message = std::string("two-way coupling: no solution at full coupling connected to the one-way solution (tried: ") +
                       (settings_.two_way_condensed_newton ? "plain, condensed and damped Newton" : "plain and damped Newton") +
                       ", then the homotopy: " + continuation::to_string(r.status) + ", " + r.message + ")" +
                       (failed.posture.status == SolverStatus::sliding_equilibrium
                            ? "; the one-way posture is not a root of the joint balance but a sliding equilibrium on the "
                              "collision switch (xi02 = 0), so every route starts from a non-solution"
                            : "") +
                       "; the fields are the one-way solution's";
      report.residual_norm = rnorm;
      failed.two_way = std::move(report);
      return failed;
    }
  }
  report.newton_iterations = its;
  report.residual_norm = rnorm;
  report.load = p.fold_load(x, 0.0);

  CoupledSolution s;
  s.coupling = Coupling::two_way;
  s.posture = std::move(one_way.posture);
  s.posture.q = CoupledProblem::joints(x);
  s.posture.outputs = p.posture_outputs(x);
  posture_.set_vocal_process_load(report.load);  // the joint balance with the fold's load
  s.posture.residual_norm_N = posture_residual_norm(posture_, s.posture.q, a);
  posture_.set_vocal_process_load({});
  s.posture.status = SolverStatus::converged;
  s.posture.message = "two-way coupling: joint Newton on posture and beam";
  s.load = beam_load_from_posture(s.posture.outputs, a.ta);
  s.shape = p.take_shape(x, 0.0, &s.section);
  s.beam = std::move(one_way.beam);
  s.beam.u = p.beam_state(x);
  s.beam.status = SolverStatus::converged;
  s.beam.newton_iterations = its;
  // The one-way solve's counters do not describe the joint solve: its joint linearisations, and
  // the beam solver's factorisations in a condensed Newton.
  s.beam.factorizations = its + (report.method == TwoWayMethod::condensed_newton ? condensed_factorizations : 0);
  s.beam.energy_evaluations = 0;
  s.beam.last_correction_m = 0.0;
  s.beam.accuracy_bound_m = 0.0;
  s.beam.residual_floor = 0.0;
  s.beam.history.clear();
  s.beam.assembly_seconds = s.beam.factorization_seconds = s.beam.solve_seconds = s.beam.total_seconds = 0.0;
  s.posture.iterations = its;
  s.posture.warnings.clear();  // those of the one-way posture solve
  {
    const double th1 = report.one_way_posture.theta_g, th2 = s.posture.outputs.theta_g;
    if (std::abs(th2 - th1) > kLargeTwoWayChange_rad)
      s.posture.warnings.push_back(
          "two-way coupling moves the glottal half-angle theta_G from " + format_value(th1) + " rad (one-way) to " +
          format_value(th2) + " rad: the fold's posterior reaction (" +
          format_value(report.one_way_shape.posterior_reaction_N) +
          " N in the one-way solution) acts against the posture model's joint stiffness, which was not fitted "
          "against such loads; treat the two-way shape with care");
  }
  s.beam.message = "converged jointly with the posture (two-way coupling)";
  {
    beam_.set_problem_with_section(settings_.beam, s.section, s.load);
    Eigen::VectorXd r;
    beam_.residual(s.beam.u, r);
    s.beam.residual_norm = BeamSolver::scaled_norm(beam_, r);
    s.beam.residual_reference = BeamSolver::scaled_norm(beam_, beam_.load());
  }
  s.status = SolverStatus::converged;
  s.message = std::string("two-way coupling: converged in ") + std::to_string(its) + " joint Newton iterations" +
              (report.homotopy() ? " after a homotopy of " + std::to_string(report.homotopy_points) + " points" : "");
  s.two_way = std::move(report);
  return s;
}

CoupledSolution run_shape(const CoupledSettings& settings, const Activations& a) {
  CoupledModel model(settings);
  return model.solve(a);
}

}  // namespace vfbeam
