// The sweep driver (coupled_branch.hpp): the engine options of a sweep, their validation, the
// branch warnings and run_sweep, which traces CoupledProblem's branch with the continuation engine.
#include "vfbeam/solvers/coupled/coupled_branch.hpp"
#include "vfbeam/solvers/base/stopwatch.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "vfbeam/core/invalid_input.hpp"
#include "vfbeam/core/warnings.hpp"
#include "vfbeam/solvers/beam/beam_run.hpp"
#include "vfbeam/solvers/beam/discretisation_error.hpp"

namespace vfbeam {

const char* to_string(BranchEventKind k) {
  switch (k) {
    case BranchEventKind::pattern_change: return "pattern_change";
    case BranchEventKind::contact_onset: return "contact_onset";
    case BranchEventKind::contact_loss: return "contact_loss";
    case BranchEventKind::vocal_process_closure: return "vocal_process_closure";
    case BranchEventKind::vocal_process_opening: return "vocal_process_opening";
    case BranchEventKind::discontinuity: return "discontinuity";
    case BranchEventKind::fold: return "fold";
  }
  return "?";
}

continuation::Options default_sweep_engine_options() {
  continuation::Options o;
  o.lambda_min = 0.0;
  o.lambda_max = 1.0;
  o.max_step = 0.05;
  o.initial_step = 0.02;
  o.min_step = 1e-6;
  o.max_jump = 0.1;
  o.event_tol = 1e-6;
  o.corrector_tol = 1e-9;
  o.max_corrector_iterations = 15;
  o.target_corrector_iterations = 5;
  o.chord_newton = true;
  o.predictor = continuation::Predictor::cubic;
  return o;
}

void SweepOptions::validate() const {
  path.start.validate();
  path.end.validate();
  const Activations& a = path.start;
  const Activations& b = path.end;
  if (a.lca == b.lca && a.ia == b.ia && a.pca == b.pca && a.ct == b.ct && a.ta == b.ta)
    throw InvalidInput("end", "the end activations equal the start activations, so the path has no length");
  for (double l : at) require_in_closed("at", l, 0.0, 1.0);
  if (accuracy_m != 0) require_in_closed("accuracy_m", accuracy_m, kMinAccuracy_m, kMaxAccuracy_m);
  require_in_closed("engine.max_step", engine.max_step, 1e-6, 1.0);
  // The options the sweep owns.
  const continuation::Options d = default_sweep_engine_options();
  if (engine.lambda_min != d.lambda_min) throw InvalidInput("engine.lambda_min", format_value(engine.lambda_min), "{0} (the sweep runs over lambda in [0, 1])");
  if (engine.lambda_max != d.lambda_max) throw InvalidInput("engine.lambda_max", format_value(engine.lambda_max), "{1} (the sweep runs over lambda in [0, 1])");
  if (!engine.output_at.empty()) throw InvalidInput("engine.output_at", "must be empty: the sweep's requested lambda values are `at`");
  if (engine.direction != 1) throw InvalidInput("engine.direction", std::to_string(engine.direction), "{1} (the sweep runs from lambda = 0 to 1)");
  // The rest.
  require_in_closed("engine.min_step", engine.min_step, 1e-12, engine.max_step);
  require_in_closed("engine.initial_step", engine.initial_step, engine.min_step, 1.0);
  require_in_closed("engine.max_points", engine.max_points, 1, 100000000);
  require_greater("engine.max_arclength", engine.max_arclength, 0.0);
  require_in_closed("engine.max_corrector_iterations", engine.max_corrector_iterations, 1, 1000);
  require_in_closed("engine.max_stalled_iterations", engine.max_stalled_iterations, 1, 1000);
  require_in_closed("engine.target_corrector_iterations", engine.target_corrector_iterations, 1,
                    engine.max_corrector_iterations);
  require_in_closed("engine.corrector_tol", engine.corrector_tol, 1e-15, 1e-3);
  require_greater("engine.max_tangent_angle_rad", engine.max_tangent_angle_rad, 0.0);
  require_in_closed("engine.max_tangent_angle_rad", engine.max_tangent_angle_rad, 0.0, M_PI);
  require_in_closed("engine.event_tol", engine.event_tol, 1e-12, 1e-2);
  require_in_closed("engine.max_jump", engine.max_jump, 0.0, 1.0);
}

std::vector<std::string> branch_warnings(const SweepResult& r) {
  std::vector<std::string> w;
  std::size_t beyond = 0;
  double largest = 0.0, at = 0.0, first = 0.0, last = 0.0;
  for (const BranchPoint& p : r.points) {
    if (p.shape.max_abs_slope <= kSmallDeflectionSlopeBound) continue;
    if (beyond++ == 0) first = p.lambda;
    last = p.lambda;
    if (p.shape.max_abs_slope > largest) { largest = p.shape.max_abs_slope; at = p.lambda; }
  }
  if (beyond > 0)
    w.push_back("the largest slope |w'| exceeds " + format_value(kSmallDeflectionSlopeBound) + " at " +
                std::to_string(beyond) + " of " + std::to_string(r.points.size()) + " branch points (lambda " +
                format_value(first) + " to " + format_value(last) + ", up to " + format_value(largest) +
                " at lambda = " + format_value(at) +
                "): there the small-deflection assumption of the model (the paper's assumption 6) does not hold");
  if (r.work.fallback_solves > 0)
    w.push_back(std::to_string(r.work.fallback_solves) +
                " bordered solves took the slower path, a sparse LU of the whole system (block elimination was "
                "ill-conditioned there)");
  return w;
}

namespace {

/// The branch on the mesh of settings.elements, with every point's discretisation error.
SweepResult trace_branch(const CoupledSettings& settings, const SweepOptions& options,
                         const ProgressCallback& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  SweepResult res;
  res.elements = settings.elements;
  CoupledModel model(settings);
  const CoupledSolution start = model.solve(options.path.at(0.0));
  if (!succeeded(start.status)) {
    res.status = continuation::Status::start_failed;
    res.message = "the start point did not converge: " + start.message;
    return res;
  }
  CoupledProblem problem(settings, options.path);
  const Eigen::VectorXd x0 = problem.pack(start.posture.q, start.beam.u);

  continuation::Options co = options.engine;
  co.initial_step = std::min(co.initial_step, co.max_step);
  co.output_at = options.at;

  // The detectors, in the engine's order: the labels (pattern, contact), then the continuous
  // events (ξ02).
  enum Detector : std::size_t { pattern_label, contact_label, vocal_process_sign };
  continuation::Engine engine(co);
  engine.add_event(continuation::LabelEvent{
      "pattern", [&](const Eigen::VectorXd& x, double l) { return static_cast<int>(problem.pattern(x, l)); }});
  engine.add_event(continuation::LabelEvent{"contact", [&](const Eigen::VectorXd& x, double l) {
                                              return problem.contact_length_m(x, l) > 0.0 ? 1 : 0;
                                            }});
  engine.add_event(continuation::ContinuousEvent{
      "vocal_process", [&](const Eigen::VectorXd& x, double) { return problem.posture_outputs(x).xi02; }});

  auto names = [](int pattern) { return std::string(to_string(static_cast<Pattern>(pattern))); };
  auto branch_event = [&](const continuation::Event& e) {
    BranchEvent ev;
    ev.lambda = e.lambda;
    ev.lambda_before = e.lambda_before;
    ev.in_jump = e.in_jump;
    ev.activations = options.path.at(e.lambda);
    switch (e.kind) {
      case continuation::EventKind::fold: ev.kind = BranchEventKind::fold; break;
      case continuation::EventKind::jump: {
        ev.kind = BranchEventKind::discontinuity;
        char buf[160];
        std::snprintf(buf, sizeof buf, "jump from lambda = %.9g (the posture balance jumps at the collision switch xi02 = 0)",
                      e.jump_from_lambda);
        ev.detail = buf;
        break;
      }
      case continuation::EventKind::label_change:
        if (e.detector == pattern_label) {
          ev.kind = BranchEventKind::pattern_change;
          ev.detail = names(e.from) + "->" + names(e.to);
        } else {
          ev.kind = e.to == 1 ? BranchEventKind::contact_onset : BranchEventKind::contact_loss;
        }
        break;
      case continuation::EventKind::sign_change:
        ev.kind = e.to < 0 ? BranchEventKind::vocal_process_closure : BranchEventKind::vocal_process_opening;
        break;
    }
    return ev;
  };
  // Each accepted point is post-processed once, in the callback (the label events have just
  // evaluated the same state, so the shape comes from the problem's cache).
  const continuation::Result cr = engine.run(problem, x0, 0.0, [&](const continuation::Point& p) {
    if (progress) {
      Progress at;
      at.done = res.points.size() + 1;
      at.lambda = p.lambda;
      if (!progress(at)) return false;
    }
    BranchPoint bp;
    bp.lambda = p.lambda;
    bp.activations = options.path.at(p.lambda);
    bp.kind = p.kind;
    bp.event = p.event;
    bp.requested = p.requested;
    bp.posture = problem.posture_outputs(p.x);
    bp.shape = problem.take_shape(p.x, p.lambda, &bp.section);  // the labels were evaluated already
    bp.u = problem.beam_state(p.x);
    if (p.event) res.events.push_back(branch_event(*p.event));
    res.points.push_back(std::move(bp));
    return true;
  });
  // The last point may have become the end after its callback.
  if (!cr.points.empty() && !res.points.empty() && res.points.back().lambda == cr.points.back().lambda)
    res.points.back().kind = cr.points.back().kind;
  res.status = cr.status;
  res.message = cr.message;
  res.corrector_failures = cr.corrector_failures;
  res.work = cr.work;
  // Requested λ values inside a jump (no root of the balance there) get a point solve, whose
  // posture falls back to the relaxed steady state on the collision switch; one that fails is
  // said in the warnings, not dropped silently.
  std::vector<std::string> missing;
  for (double l : options.at) {
    const bool present = std::any_of(res.points.begin(), res.points.end(), [&](const BranchPoint& p) {
      return continuation::same_parameter(p.lambda, l) && (p.requested || p.kind == continuation::PointKind::start ||
                                                 p.kind == continuation::PointKind::end);
    });
    if (present || res.status != continuation::Status::finished) continue;
    const CoupledSolution ps = model.solve(options.path.at(l));
    if (!succeeded(ps.status)) {
      missing.push_back("the requested lambda = " + format_value(l) +
                        " lies inside a jump of the branch and its point solve did not converge (" +
                        to_string(ps.status) + ": " + ps.message + "): no point and no profile there");
      continue;
    }
    BranchPoint bp;
    bp.lambda = l;
    bp.activations = options.path.at(l);
    bp.kind = continuation::PointKind::requested;
    bp.requested = true;
    bp.note = std::string("point solve: ") + to_string(ps.posture.status);
    bp.posture = ps.posture.outputs;
    bp.section = ps.section;
    bp.shape = ps.shape;
    bp.u = ps.beam.u;
    const auto it = std::find_if(res.points.begin(), res.points.end(), [&](const BranchPoint& p) { return p.lambda > l; });
    res.points.insert(it, std::move(bp));
  }
  // The discretisation error of every reported point: one coarse solve each, after the trace.
  for (BranchPoint& p : res.points)
    if (p.u.size() > 0)
      p.shape.discretisation_error_m = discretisation_error_m(settings, beam_load_from_posture(p.posture, p.activations.ta), p.u);
  res.warnings = joined(branch_warnings(res), missing);
  res.seconds = seconds_since(t0);
  return res;
}

}  // namespace

SweepResult run_sweep(const CoupledSettings& settings, const SweepOptions& options,
                      const std::function<bool(double)>& progress) {
  ProgressCallback p;
  if (progress) p = [&progress](const Progress& at) { return progress(at.lambda); };
  return run_sweep(settings, options, p);
}

SweepResult run_sweep(const CoupledSettings& settings, const SweepOptions& options,
                      const ProgressCallback& progress) {
  options.validate();
  settings.validate();
  const auto t0 = std::chrono::steady_clock::now();
  CoupledSettings s = settings;
  for (int traces = 1;; ++traces) {
    SweepResult res = trace_branch(s, options, progress);
    res.traces = traces;
    double worst_m = 0.0;  // NaN when a point has no estimate
    for (const BranchPoint& p : res.points)
      if (p.u.size() > 0) worst_m = std::isnan(p.shape.discretisation_error_m) ? NAN : std::max(worst_m, p.shape.discretisation_error_m);
    res.discretisation_error_m = res.points.empty() ? NAN : worst_m;
    if (options.accuracy_m == 0 || res.status != continuation::Status::finished || !(worst_m > options.accuracy_m)) {
      res.seconds = seconds_since(t0);
      return res;
    }
    const int next = elements_for_accuracy(options.accuracy_m, s.elements, worst_m, s.beam.theory);
    if (next == s.elements) {
      res.warnings.push_back("the discretisation error's estimate " + format_value(worst_m) +
                             " m is above the accuracy asked for, " + format_value(options.accuracy_m) + " m, on " +
                             std::to_string(s.elements) + " elements");
      res.seconds = seconds_since(t0);
      return res;
    }
    s.elements = next;
  }
}

}  // namespace vfbeam
