#include "vfbeam/continuation/engine.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include <Eigen/SparseLU>

namespace vfbeam::continuation {

const char* to_string(PointKind k) {
  switch (k) {
    case PointKind::regular: return "regular";
    case PointKind::start: return "start";
    case PointKind::requested: return "requested";
    case PointKind::fold: return "fold";
    case PointKind::event: return "event";
    case PointKind::end: return "end";
  }
  return "?";
}

const char* to_string(EventKind k) {
  switch (k) {
    case EventKind::sign_change: return "sign_change";
    case EventKind::label_change: return "label_change";
    case EventKind::fold: return "fold";
    case EventKind::jump: return "jump";
  }
  return "?";
}

const char* to_string(Status s) {
  switch (s) {
    case Status::finished: return "finished";
    case Status::max_points: return "max_points";
    case Status::max_arclength: return "max_arclength";
    case Status::step_too_small: return "step_too_small";
    case Status::stopped_by_callback: return "stopped_by_callback";
    case Status::start_failed: return "start_failed";
  }
  return "?";
}

void Options::validate() const {
  auto req = [](bool ok, const char* field) {
    if (!ok) throw std::invalid_argument(std::string("continuation option ") + field + " is out of range");
  };
  req(std::isfinite(lambda_min) && std::isfinite(lambda_max) && lambda_min < lambda_max, "lambda_min/lambda_max");
  req(min_step > 0 && max_step >= min_step && initial_step >= min_step && initial_step <= max_step,
      "initial_step/min_step/max_step");
  req(max_points >= 1, "max_points");
  req(max_arclength > 0, "max_arclength");
  req(max_corrector_iterations >= 1, "max_corrector_iterations");
  req(max_stalled_iterations >= 1, "max_stalled_iterations");
  req(target_corrector_iterations >= 1, "target_corrector_iterations");
  req(corrector_tol > 0, "corrector_tol");
  req(max_tangent_angle_rad > 0 && max_tangent_angle_rad <= M_PI, "max_tangent_angle_rad");
  req(event_tol > 0, "event_tol");
  req(direction == 1 || direction == -1, "direction");
  req(max_jump >= 0 && std::isfinite(max_jump), "max_jump");
  for (double l : output_at) req(std::isfinite(l), "output_at");
}

Engine::Engine(Options options) : o_(std::move(options)) {
  o_.validate();
  std::sort(o_.output_at.begin(), o_.output_at.end());
}

/// The workspace of one run: arclength weights, counters, the current linearisation of the
/// problem and the solve workspaces.
struct Engine::Workspace {
  explicit Workspace(const Problem& p) : w(p.weights()), w2(w.array().square().matrix()) {}
  Eigen::VectorXd w, w2;  // arclength weights and their squares
  WorkCounters work;
  // The current linearisation: factorised?, F_λ and F_x⁻¹ F_λ there (valid when lin_prepared).
  bool last_factored = false, lin_prepared = false;
  Eigen::VectorXd lin_Fl, lin_a;
  Eigen::VectorXd a, b;  // bordered-solve workspaces (b = F_x⁻¹ r)
  Eigen::MatrixXd B, Y;
  Eigen::VectorXd c, F, dx, d, tc;  // corrector and tangent workspaces
  const Eigen::VectorXd no_step;    // the correction of a predicted point: none
  /// The weighted product of (ax, al) and (bx, bl).
  double wdot(const Eigen::VectorXd& ax, double al, const Eigen::VectorXd& bx, double bl) const {
    return (w2.array() * ax.array() * bx.array()).sum() + al * bl;
  }
};

bool Engine::bordered_solve(Workspace& ws, Problem& p, bool factored, const Eigen::VectorXd& Fl,
                            const Eigen::VectorXd& c, double d, const Eigen::VectorXd& r, double rho,
                            Eigen::VectorXd& dx, double& dl, const Eigen::VectorXd* a_known, bool r_is_zero,
                            bool b_in_workspace) const {
  Eigen::VectorXd& b = ws.b;
  const Eigen::VectorXd* ap = a_known;
  double denom = 0.0, scale = 0.0;
  if (factored) {
    if (!ap) {
      p.solve(Fl, ws.a);
      ++ws.work.linear_solves;
      ap = &ws.a;
    }
    if (r_is_zero) {
      b.setZero(r.size());
    } else if (!b_in_workspace) {
      p.solve(r, b);
      ++ws.work.linear_solves;
    }
  }
  const Eigen::VectorXd& a = factored ? *ap : ws.a;
  if (factored) {
    denom = d - c.dot(a);
    scale = std::abs(d) + c.cwiseAbs().dot(a.cwiseAbs());
  }
  const bool ok = factored && a.allFinite() && b.allFinite() && std::abs(denom) > 1e-12 * scale;
  if (ok) {
    dl = (rho - c.dot(b)) / denom;
    dx = b;
    dx.noalias() -= a * dl;
    if (std::abs(denom) > 1e-6 * scale) return dx.allFinite();
    // Moderately ill-conditioned: one step of iterative refinement with the true matrix.
    Eigen::SparseMatrix<double> J;
    if (!p.jacobian(J)) return dx.allFinite();
    const Eigen::VectorXd r1 = r - (J * dx + Fl * dl);
    const double rho1 = rho - (c.dot(dx) + d * dl);
    Eigen::VectorXd b1;
    p.solve(r1, b1);
    ++ws.work.linear_solves;
    const double dl1 = (rho1 - c.dot(b1)) / denom;
    dx += b1 - a * dl1;
    dl += dl1;
    return dx.allFinite();
  }
  // Fallback: sparse LU of the whole bordered matrix.
  Eigen::SparseMatrix<double> J;
  if (!p.jacobian(J)) return false;
  const int n = static_cast<int>(J.rows());
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(J.nonZeros() + 2 * n + 1);
  for (int k = 0; k < J.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(J, k); it; ++it) t.emplace_back(it.row(), it.col(), it.value());
  for (int i = 0; i < n; ++i) {
    if (Fl[i] != 0.0) t.emplace_back(i, n, Fl[i]);
    if (c[i] != 0.0) t.emplace_back(n, i, c[i]);
  }
  t.emplace_back(n, n, d);
  Eigen::SparseMatrix<double> B(n + 1, n + 1);
  B.setFromTriplets(t.begin(), t.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  lu.compute(B);
  ++ws.work.fallback_solves;
  if (lu.info() != Eigen::Success) return false;
  Eigen::VectorXd rhs(n + 1);
  rhs << r, rho;
  const Eigen::VectorXd z = lu.solve(rhs);
  if (!z.allFinite()) return false;
  dx = z.head(n);
  dl = z[n];
  return true;
}

bool Engine::linearize(Workspace& ws, Problem& p, const Eigen::VectorXd& x, double lambda) const {
  ws.last_factored = p.linearize(x, lambda);
  ++ws.work.linearizations;
  ws.lin_prepared = false;
  return ws.last_factored;
}

bool Engine::prepare_parameter_solve(Workspace& ws, Problem& p, const Eigen::VectorXd* residual) const {
  if (ws.lin_prepared) return false;
  p.parameter_derivative(ws.lin_Fl);
  ws.lin_prepared = true;
  if (!ws.last_factored) return false;
  // F_x⁻¹ F_λ: every bordered solve on this linearisation reuses it. With a Newton residual F,
  // −F_x⁻¹ F shares the solve (two right sides for little more than one).
  if (!residual) {
    p.solve(ws.lin_Fl, ws.lin_a);
    ++ws.work.linear_solves;
    return false;
  }
  ws.B.resize(ws.lin_Fl.size(), 2);
  ws.B.col(0) = ws.lin_Fl;
  ws.B.col(1) = -*residual;
  p.solve(ws.B, ws.Y);
  ws.work.linear_solves += 2;
  ws.lin_a = ws.Y.col(0);
  ws.b = ws.Y.col(1);
  return true;
}

int Engine::correct(Workspace& ws, Problem& p, Eigen::VectorXd& x, double& lambda, const Eigen::VectorXd& tx,
                    double tl, const Eigen::VectorXd& xp, double lp, bool fix_lambda, double& rnorm) const {
  Eigen::VectorXd& c = ws.c;
  Eigen::VectorXd& F = ws.F;
  Eigen::VectorXd& dx = ws.dx;
  c = (ws.w2.array() * tx.array()).matrix();
  bool factored = false, have_linearization = false, b_known = false;
  double previous = INFINITY, best = INFINITY;
  int stalled = 0;  // iterations since the residual last reached a new minimum
  for (int k = 0; k <= o_.max_corrector_iterations; ++k) {
    p.residual(x, lambda, F);
    ++ws.work.residual_evaluations;
    rnorm = p.residual_norm(x, lambda, F);
    if (!std::isfinite(rnorm)) return -1;
    if (rnorm <= o_.corrector_tol && p.accept(x, lambda, F, o_.corrector_tol, k == 0 ? ws.no_step : dx)) return k;
    if (k == o_.max_corrector_iterations) break;
    // Newton cycling (typically across a discontinuity of F): give up early.
    if (rnorm < 0.9 * best) { best = rnorm; stalled = 0; }
    else if (++stalled >= o_.max_stalled_iterations) break;
    // Chord Newton: keep the linearisation while it contracts the residual well.
    if (!o_.chord_newton || !have_linearization || rnorm > 0.25 * previous) {
      factored = linearize(ws, p, x, lambda);
      have_linearization = true;
      if (!factored && fix_lambda) return -1;
      if (!fix_lambda) b_known = prepare_parameter_solve(ws, p, &F);
    }
    previous = rnorm;
    if (fix_lambda) {
      p.solve(-F, dx);
      ++ws.work.linear_solves;
      if (!dx.allFinite()) return -1;
      x += dx;
    } else {
      ws.d = x - xp;
      const double N = c.dot(ws.d) + tl * (lambda - lp);
      double dl = 0.0;
      if (!bordered_solve(ws, p, factored, ws.lin_Fl, c, tl, -F, -N, dx, dl, factored ? &ws.lin_a : nullptr, false,
                          b_known))
        return -1;
      b_known = false;
      x += dx;
      lambda += dl;
    }
    if (!x.allFinite() || !std::isfinite(lambda)) return -1;
  }
  return -1;
}

bool Engine::tangent(Problem& p, const Eigen::VectorXd& x, double lambda, const Eigen::VectorXd& ref_x,
                     double ref_lambda, Eigen::VectorXd& t_x, double& t_lambda) const {
  Workspace ws(p);
  return tangent(ws, p, x, lambda, ref_x, ref_lambda, t_x, t_lambda, true);
}

bool Engine::tangent(Workspace& ws, Problem& p, const Eigen::VectorXd& x, double lambda, const Eigen::VectorXd& ref_x,
                     double ref_lambda, Eigen::VectorXd& t_x, double& t_lambda, bool relinearize) const {
  ++ws.work.tangents;
  const bool factored = relinearize ? linearize(ws, p, x, lambda) : ws.last_factored;
  prepare_parameter_solve(ws, p);  // nothing to do when the corrector already did it
  Eigen::VectorXd& c = ws.tc;
  c = (ws.w2.array() * ref_x.array()).matrix();
  if (!bordered_solve(ws, p, factored, ws.lin_Fl, c, ref_lambda, Eigen::VectorXd::Zero(p.size()), 1.0, t_x, t_lambda,
                      factored ? &ws.lin_a : nullptr, true))
    return false;
  const double nrm = std::sqrt(ws.wdot(t_x, t_lambda, t_x, t_lambda));
  if (!(nrm > 0) || !std::isfinite(nrm)) return false;
  t_x /= nrm;
  t_lambda /= nrm;
  return true;
}

namespace {

/// The cubic Hermite through (xa, λa) and (xb, λb) with unit tangents (ta, tλa), (tb, tλb),
/// parametrised by σ (0 at a, 1 at b; σ > 1 extrapolates) on a segment of arclength len.
void hermite_on_segment(const Eigen::VectorXd& xa, double la, const Eigen::VectorXd& ta, double tla,
                        const Eigen::VectorXd& xb, double lb, const Eigen::VectorXd& tb, double tlb, double len,
                        double sigma, Eigen::VectorXd& xo, double& lo) {
  const double s2 = sigma * sigma, s3 = s2 * sigma;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = (s3 - 2 * s2 + sigma) * len, h01 = -2 * s3 + 3 * s2,
               h11 = (s3 - s2) * len;
  xo = h00 * xa + h10 * ta + h01 * xb + h11 * tb;
  lo = h00 * la + h10 * tla + h01 * lb + h11 * tlb;
}

/// A located special point with its position τ ∈ (0, 1] on the accepted segment.
struct Special {
  double tau;
  Point point;
};

Point make_point(const Eigen::VectorXd& x, double lambda, double s, double t_lambda, int its, double r, PointKind k) {
  Point pt;
  pt.s = s;
  pt.lambda = lambda;
  pt.x = x;
  pt.tangent_lambda = t_lambda;
  pt.corrector_iterations = its;
  pt.residual_norm = r;
  pt.kind = k;
  return pt;
}

Point with_event(Point pt, const Event& e) {
  pt.event = e;
  return pt;
}

/// A converged point at fixed λ between the ends of a jump, with its detector values.
struct Probe {
  double lambda = 0.0;
  Eigen::VectorXd x;
  int iterations = 0;
  double residual = 0.0;
  std::vector<int> values;
};

}  // namespace

/// The state of one run: the current point and tangent, the previous point, the event
/// detectors armed at the current point, and the accepted step that guesses on it use.
struct Engine::RunState {
  RunState(Problem& problem, const Callback& callback) : p(problem), cb(callback), ws(problem) {}
  Problem& p;
  const Callback& cb;
  Workspace ws;
  std::chrono::steady_clock::time_point t_start = std::chrono::steady_clock::now();
  Result res;
  Eigen::VectorXd zero;
  Eigen::VectorXd x, tx;           // the current point and its unit tangent
  double lambda = 0.0, tl = 0.0, rn = 0.0;
  double s = 0.0, h = 0.0;         // arclength so far, next step
  Eigen::VectorXd x_prev_pt, tx_prev;  // the previous point and its tangent
  double l_prev_pt = 0.0, tl_prev = 0.0, ds_prev = 0.0;  // …, and the last step's length
  bool have_prev = false;
  std::vector<int> labels_prev, labels_new;  // label events at the current / the new point
  std::vector<double> g_prev, g_new;         // continuous events at the current / the new point
  // The accepted step from (x, λ) with tangent seg_ta to the new point with tangent seg_tb,
  // of arclength seg_len (unset: guesses on it are linear).
  const Eigen::VectorXd *seg_ta = nullptr, *seg_tb = nullptr;
  double seg_tla = 0.0, seg_tlb = 0.0, seg_len = 0.0;
  std::vector<Special> specials;   // located on the accepted step
};

/// One end of a jump: a converged point, its unit tangent (first-order guesses at fixed λ on
/// its side) and its arclength.
struct Engine::JumpEnd {
  const Eigen::VectorXd& x;
  double lambda;
  const Eigen::VectorXd& tx;
  double tl;
  double s;
};

Result Engine::finish(RunState& st, Status status, std::string message) const {
  st.res.status = status;
  st.res.message = std::move(message);
  st.res.work = st.ws.work;
  st.res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - st.t_start).count();
  return std::move(st.res);
}

bool Engine::is_requested(double lambda) const {
  return std::any_of(o_.output_at.begin(), o_.output_at.end(), [&](double l) { return same_parameter(l, lambda); });
}

bool Engine::emit(RunState& st, Point pt) const {
  st.res.points.push_back(std::move(pt));
  return !st.cb || st.cb(st.res.points.back());
}

std::vector<int> Engine::detector_values(const Eigen::VectorXd& x, double lambda) const {
  std::vector<int> v;
  v.reserve(labels_.size() + continuous_.size());
  for (const LabelEvent& e : labels_) v.push_back(e.label(x, lambda));
  for (const ContinuousEvent& e : continuous_) v.push_back(e.g(x, lambda) < 0 ? -1 : 1);
  return v;
}

Event Engine::detector_event(std::size_t d, int from, int to, double lambda, double lambda_before) const {
  Event e;
  const bool label = d < labels_.size();
  e.kind = label ? EventKind::label_change : EventKind::sign_change;
  e.detector = label ? d : d - labels_.size();
  e.from = from;
  e.to = to;
  e.lambda = lambda;
  e.lambda_before = lambda_before;
  return e;
}

void Engine::guess_on_segment(const RunState& st, const Eigen::VectorXd& xa, double la, const Eigen::VectorXd& xb,
                              double lb, double tau, Eigen::VectorXd& xo, double& lo) const {
  if (st.seg_ta && st.seg_tb && st.seg_len > 0.0) {
    hermite_on_segment(xa, la, *st.seg_ta, st.seg_tla, xb, lb, *st.seg_tb, st.seg_tlb, st.seg_len, tau, xo, lo);
  } else {
    xo = xa + tau * (xb - xa);
    lo = la + tau * (lb - la);
  }
}

bool Engine::point_on_segment(RunState& st, const Eigen::VectorXd& xa, double la, const Eigen::VectorXd& xb, double lb,
                              double tau, Eigen::VectorXd& xo, double& lo, double& ro) const {
  const Eigen::VectorXd cx = xb - xa;
  const double cl = lb - la;
  const double cn = std::sqrt(st.ws.wdot(cx, cl, cx, cl));
  ++st.ws.work.event_corrections;
  guess_on_segment(st, xa, la, xb, lb, tau, xo, lo);
  const Eigen::VectorXd xp = xo;
  const double lp = lo;
  return correct(st.ws, st.p, xo, lo, cx / cn, cl / cn, xp, lp, false, ro) >= 0;
}

bool Engine::point_at_lambda(RunState& st, const Eigen::VectorXd& xa, double la, const Eigen::VectorXd& xb, double lb,
                             double target, Eigen::VectorXd& xo, double& ro) const {
  ++st.ws.work.event_corrections;
  const double tau = (target - la) / (lb - la);
  double lo = target;
  guess_on_segment(st, xa, la, xb, lb, tau, xo, lo);
  lo = target;
  return correct(st.ws, st.p, xo, lo, st.zero, 1.0, xo, target, true, ro) >= 0;
}

void Engine::move_to(RunState& st, const Eigen::VectorXd& xm, double lm, const Eigen::VectorXd& txm, double tlm,
                     bool known) const {
  if (known) {
    st.labels_prev = st.labels_new;
    st.g_prev = st.g_new;
  } else {
    for (std::size_t k = 0; k < labels_.size(); ++k) st.labels_prev[k] = labels_[k].label(xm, lm);
    for (std::size_t k = 0; k < continuous_.size(); ++k) st.g_prev[k] = continuous_[k].g(xm, lm);
  }
  st.x = xm;
  st.lambda = lm;
  st.tx = txm;
  st.tl = tlm;
}

std::vector<Point> Engine::locate_in_jump(RunState& st, const JumpEnd& a, const JumpEnd& b) const {
  const double tol = o_.event_tol;
  // A correction at fixed λ from a probe on the side of jump end `e`: first from the probe
  // moved along e's tangent, then (both_guesses) from the probe itself.
  auto solve_from = [&](const Probe& near, const JumpEnd& e, double lambda, Probe& out, bool both_guesses) {
    for (int guess = 0; guess < (both_guesses ? 2 : 1); ++guess) {
      if (guess == 0 && !(std::abs(e.tl) > 1e-12)) continue;
      out.x = guess == 0 ? Eigen::VectorXd(near.x + ((lambda - near.lambda) / e.tl) * e.tx) : near.x;
      double l = lambda;
      ++st.ws.work.event_corrections;
      out.iterations = correct(st.ws, st.p, out.x, l, st.zero, 1.0, out.x, lambda, true, out.residual);
      if (out.iterations >= 0) {
        out.lambda = lambda;
        out.values = detector_values(out.x, lambda);
        return true;
      }
    }
    return false;
  };
  // The points reached from `start` towards `limit` by corrections at fixed λ (a continuation
  // in λ with steps of at most an eighth of the way, halved on failure down to event_tol; a
  // step from the tangent's guess alone, as a failure only halves it).
  auto march = [&](const Probe& start, const JumpEnd& e, double limit) {
    std::vector<Probe> path{start};
    const double max_step = std::abs(limit - start.lambda) / 8;
    double step = max_step;
    Probe q;
    for (int iter = 0; iter < 400 && step >= tol; ++iter) {
      const double left = std::abs(limit - path.back().lambda);
      if (left <= tol) break;
      const double l = left <= step ? limit : path.back().lambda + std::copysign(step, limit - start.lambda);
      if (solve_from(path.back(), e, l, q, false)) {
        path.push_back(q);
        step = std::min(2 * step, max_step);
      } else {
        step *= 0.5;
      }
    }
    return path;
  };
  Probe pa{a.lambda, a.x, 0, 0.0, detector_values(a.x, a.lambda)};
  Probe pb{b.lambda, b.x, 0, 0.0, detector_values(b.x, b.lambda)};
  // The branch inside the jump: a's side as far as it reaches, then b's side back to there.
  std::vector<Probe> path = march(pa, a, b.lambda);
  const std::size_t n_a = path.size();
  if (path.back().lambda != b.lambda) {
    std::vector<Probe> from_b = march(pb, b, path.back().lambda);
    path.insert(path.end(), from_b.rbegin(), from_b.rend());
  }
  auto make = [&](const Probe& q, const JumpEnd& side, std::size_t d, int from, double lambda_before) {
    const double frac = (q.lambda - a.lambda) / (b.lambda - a.lambda);
    Event e = detector_event(d, from, q.values[d], q.lambda, lambda_before);
    e.in_jump = true;
    e.jump_from_lambda = a.lambda;
    return with_event(make_point(q.x, q.lambda, a.s + frac * (b.s - a.s), side.tl, q.iterations, q.residual,
                                 PointKind::event), e);
  };
  std::vector<Point> found;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const bool same_side = i + 1 != n_a;  // else the pair spans the gap between the sides
    const JumpEnd& side = i + 1 < n_a ? a : b;
    for (std::size_t d = 0; d < pa.values.size(); ++d) {
      Probe lo = path[i];
      const Probe& end = path[i + 1];
      if (!same_side) {
        // No solution between the sides (or the sides meet within event_tol): the change is
        // at the discontinuity, reported at the first point of b's side.
        if (lo.values[d] != end.values[d]) found.push_back(make(end, b, d, lo.values[d], lo.lambda));
        continue;
      }
      for (int changes = 0; changes < 32 && lo.values[d] != end.values[d]; ++changes) {
        // Bisection in λ for the first change after lo.
        Probe hi = end, q;
        for (int halvings = 0; halvings < 200 && std::abs(hi.lambda - lo.lambda) > tol; ++halvings) {
          const double m = 0.5 * (lo.lambda + hi.lambda);
          if (m == lo.lambda || m == hi.lambda) break;  // below the spacing of doubles at λ
          if (!solve_from(lo, side, m, q, true) && !solve_from(hi, side, m, q, true)) break;
          if (q.values[d] == lo.values[d]) lo = q;
          else hi = q;
        }
        found.push_back(make(hi, side, d, lo.values[d], lo.lambda));
        lo = hi;
      }
    }
  }
  std::stable_sort(found.begin(), found.end(), [&](const Point& p, const Point& q) {
    return (p.lambda - q.lambda) * (b.lambda - a.lambda) < 0;
  });
  return found;
}

Engine::JumpOutcome Engine::try_jump(RunState& st) const {
  const double sgn = st.tl >= 0 ? 1.0 : -1.0;
  if (!(o_.max_jump > 0 && std::abs(st.tl) > 1e-8)) return JumpOutcome::none;
  for (double dl = 10 * o_.event_tol; dl <= o_.max_jump * (1 + 1e-12); dl *= 2.0) {
    double lt = st.lambda + sgn * dl;
    if (lt > o_.lambda_max || lt < o_.lambda_min) lt = sgn > 0 ? o_.lambda_max : o_.lambda_min;
    Eigen::VectorXd xj = st.x + ((lt - st.lambda) / st.tl) * st.tx;
    double lj = lt, rj = 0.0;
    const int kj = correct(st.ws, st.p, xj, lj, st.zero, 1.0, xj, lt, true, rj);
    Eigen::VectorXd txj;
    double tlj = 0.0;
    if (kj < 0 || !tangent(st.ws, st.p, xj, lj, st.tx, st.tl, txj, tlj, true)) {
      if (lt == o_.lambda_max || lt == o_.lambda_min) break;
      continue;
    }
    const Eigen::VectorXd dxj = xj - st.x;
    const double sj = st.s + std::sqrt(st.ws.wdot(dxj, lj - st.lambda, dxj, lj - st.lambda));
    // The detectors that change between the jump's ends, located by corrections at fixed λ,
    // in order of λ, then the jump itself at its far end.
    for (Point& pt : locate_in_jump(st, JumpEnd{st.x, st.lambda, st.tx, st.tl, st.s}, JumpEnd{xj, lj, txj, tlj, sj}))
      if (!emit(st, std::move(pt))) return JumpOutcome::stopped;
    Event jump;
    jump.kind = EventKind::jump;
    jump.lambda = lj;
    jump.lambda_before = jump.jump_from_lambda = st.lambda;
    if (!emit(st, with_event(make_point(xj, lj, sj, tlj, kj, rj, PointKind::event), jump))) return JumpOutcome::stopped;
    st.s = sj;
    move_to(st, xj, lj, txj, tlj, false);
    st.have_prev = false;
    st.h = o_.initial_step;
    return JumpOutcome::jumped;
  }
  return JumpOutcome::none;
}

bool Engine::locate_specials(RunState& st, const Eigen::VectorXd& xn, double ln, double tln, double rn, double ds,
                             double seg_end_tau) const {
  const Eigen::VectorXd& x = st.x;
  const double lambda = st.lambda, tl = st.tl, s = st.s;
  std::vector<Special>& specials = st.specials;
  specials.clear();
  // Requested outputs inside (λ, λ_end].
  const double l_end = lambda + seg_end_tau * (ln - lambda);
  for (double target : o_.output_at) {
    const bool inside = (ln > lambda) ? (target > lambda && target <= l_end) : (target < lambda && target >= l_end);
    if (!inside) continue;
    Eigen::VectorXd xo;
    double ro = 0.0;
    if (!point_at_lambda(st, x, lambda, xn, ln, target, xo, ro)) continue;
    const double tau = (target - lambda) / (ln - lambda);
    Point pt = make_point(xo, target, s + tau * ds, tl + tau * (tln - tl), 0, ro, PointKind::requested);
    pt.requested = true;
    specials.push_back({tau, std::move(pt)});
  }
  auto event_point = [&](double tau, const Eigen::VectorXd& xe, double le, double re, const Event& e) {
    return with_event(make_point(xe, le, s + tau * ds, tl + tau * (tln - tl), 0, re, PointKind::event), e);
  };
  // Continuous events.
  for (std::size_t k = 0; k < continuous_.size(); ++k) {
    const double g1 = continuous_[k].g(xn, ln);
    st.g_new[k] = g1;
    const double g0 = st.g_prev[k];
    if ((g0 < 0) == (g1 < 0) || g0 == 0.0) continue;
    double ta = 0, tb = 1, ga = g0, gb = g1;
    Eigen::VectorXd xo = xn;
    double lo = ln, ro = 0.0, la = lambda, lb = ln;
    int side = 0;
    for (int iter = 0; iter < 200 && std::abs(lb - la) > o_.event_tol; ++iter) {
      double tau = ta - ga * (tb - ta) / (gb - ga);
      if (!(tau > ta && tau < tb)) tau = 0.5 * (ta + tb);
      if (!point_on_segment(st, x, lambda, xn, ln, tau, xo, lo, ro)) break;
      const double gm = continuous_[k].g(xo, lo);
      if ((gm < 0) == (ga < 0)) { ta = tau; ga = gm; la = lo; if (side == -1) gb *= 0.5; side = -1; }
      else { tb = tau; gb = gm; lb = lo; if (side == 1) ga *= 0.5; side = 1; }
    }
    // Report the point on the far side of the sign change.
    if (!point_on_segment(st, x, lambda, xn, ln, tb, xo, lo, ro)) { xo = xn; lo = ln; ro = rn; }
    if (tb <= seg_end_tau)
      specials.push_back({tb, event_point(tb, xo, lo, ro,
                                          detector_event(labels_.size() + k, g0 < 0 ? -1 : 1, g1 < 0 ? -1 : 1, lo, la))});
  }
  // Label events (bisection), each change on the step in turn: the label may change more than
  // once between two points.
  for (std::size_t k = 0; k < labels_.size(); ++k) {
    const int l1 = labels_[k].label(xn, ln);
    st.labels_new[k] = l1;
    int from = st.labels_prev[k];
    double t0 = 0, l0 = lambda;
    for (int changes = 0; changes < 32 && from != l1; ++changes) {
      double ta = t0, tb = 1, la = l0, lb = ln;
      int lab_b = l1;
      Eigen::VectorXd xb = xn, xo;
      double lo = ln, ro = 0.0, rb = rn;
      for (int iter = 0; iter < 200 && std::abs(lb - la) > o_.event_tol; ++iter) {
        const double tau = 0.5 * (ta + tb);
        if (!point_on_segment(st, x, lambda, xn, ln, tau, xo, lo, ro)) break;
        const int lm = labels_[k].label(xo, lo);
        if (lm == from) { ta = tau; la = lo; }
        else { tb = tau; lb = lo; xb = xo; lab_b = lm; rb = ro; }
      }
      if (tb <= seg_end_tau) specials.push_back({tb, event_point(tb, xb, lb, rb, detector_event(k, from, lab_b, lb, la))});
      if (tb >= 1.0) break;
      from = lab_b;
      t0 = tb;
      l0 = lb;
    }
  }
  // Folds: the λ component of the tangent changes sign. Illinois on t_λ(τ) along the
  // segment; λ varies quadratically there, so the test is on t_λ and on τ.
  if ((tl > 0) != (tln > 0) && tl != 0.0) {
    double ta = 0, tb = 1, fa = tl, fb = tln;
    Eigen::VectorXd xo, txo, xbest = xn;
    double lo = ln, ro = 0.0, tlo = tln, lbest = ln, rbest = rn, tbest = tln, taubest = 1.0;
    int side = 0;
    for (int iter = 0; iter < 100; ++iter) {
      double tau = ta - fa * (tb - ta) / (fb - fa);
      if (!(tau > ta && tau < tb)) tau = 0.5 * (ta + tb);
      if (!point_on_segment(st, x, lambda, xn, ln, tau, xo, lo, ro)) break;
      if (!tangent(st.ws, st.p, xo, lo, st.tx, tl, txo, tlo, true)) break;
      xbest = xo; lbest = lo; rbest = ro; tbest = tlo; taubest = tau;
      if (std::abs(tlo) <= 1e-10 || tb - ta <= 1e-12) break;
      if ((tlo > 0) == (fa > 0)) { ta = tau; fa = tlo; if (side == -1) fb *= 0.5; side = -1; }
      else { tb = tau; fb = tlo; if (side == 1) fa *= 0.5; side = 1; }
    }
    Event fold;
    fold.kind = EventKind::fold;
    fold.lambda = fold.lambda_before = lbest;
    specials.push_back({taubest, with_event(make_point(xbest, lbest, s + taubest * ds, tbest, 0, rbest, PointKind::fold), fold)});
  }
  std::stable_sort(specials.begin(), specials.end(), [](const Special& a, const Special& b) { return a.tau < b.tau; });
  for (Special& sp : specials)
    if (!emit(st, std::move(sp.point))) return false;
  return true;
}

Result Engine::run(Problem& p, const Eigen::VectorXd& x0, double lambda0, const Callback& cb) const {
  RunState st(p, cb);
  Workspace& ws = st.ws;
  st.zero = Eigen::VectorXd::Zero(p.size());
  st.x = x0;
  st.lambda = lambda0;
  const int it0 = correct(ws, p, st.x, st.lambda, st.zero, 1.0, st.x, st.lambda, true, st.rn);
  if (it0 < 0) return finish(st, Status::start_failed, "the start point did not converge");
  if (!tangent(ws, p, st.x, st.lambda, st.zero, static_cast<double>(o_.direction), st.tx, st.tl, true))
    return finish(st, Status::start_failed, "no tangent at the start point");

  Point start = make_point(st.x, st.lambda, 0.0, st.tl, it0, st.rn, PointKind::start);
  start.requested = is_requested(st.lambda);
  if (!emit(st, std::move(start))) return finish(st, Status::stopped_by_callback, "stopped by the callback");

  st.labels_prev.resize(labels_.size());
  st.labels_new.resize(labels_.size());
  st.g_prev.resize(continuous_.size());
  st.g_new.resize(continuous_.size());
  for (std::size_t k = 0; k < labels_.size(); ++k) st.labels_prev[k] = labels_[k].label(st.x, st.lambda);
  for (std::size_t k = 0; k < continuous_.size(); ++k) st.g_prev[k] = continuous_[k].g(st.x, st.lambda);

  st.h = o_.initial_step;
  st.x_prev_pt = st.x;
  st.l_prev_pt = st.lambda;

  Eigen::VectorXd dirx, xp, xn, txn, dxs;  // per step, allocated once
  while (true) {
    if (static_cast<int>(st.res.points.size()) >= o_.max_points) return finish(st, Status::max_points, "point limit reached");
    if (st.s >= o_.max_arclength) return finish(st, Status::max_arclength, "arclength limit reached");
    // Predictor.
    st.seg_ta = st.seg_tb = nullptr;  // no accepted segment yet
    dirx = st.tx;
    double dirl = st.tl;
    if (o_.predictor == Predictor::secant && st.have_prev) {
      dirx = st.x - st.x_prev_pt;
      dirl = st.lambda - st.l_prev_pt;
      const double nn = std::sqrt(ws.wdot(dirx, dirl, dirx, dirl));
      dirx /= nn;
      dirl /= nn;
    }
    xp = st.x + st.h * dirx;
    double lp = st.lambda + st.h * dirl;
    if (o_.predictor == Predictor::cubic && st.have_prev && st.ds_prev > 0.0) {
      // Cubic Hermite through the last two points with their tangents, in arclength,
      // extrapolated by h; the corrector's hyperplane stays normal to the current tangent.
      hermite_on_segment(st.x_prev_pt, st.l_prev_pt, st.tx_prev, st.tl_prev, st.x, st.lambda, st.tx, st.tl, st.ds_prev,
                         1.0 + st.h / st.ds_prev, xp, lp);
    }
    xn = xp;
    double ln = lp, rn = 0.0;
    const int its = correct(ws, p, xn, ln, dirx, dirl, xp, lp, false, rn);
    double tln = 0.0;
    bool ok = its >= 0 && tangent(ws, p, xn, ln, st.tx, st.tl, txn, tln, !(o_.reuse_linearization && its >= 1));
    if (ok) {
      const double cosang = std::clamp(ws.wdot(txn, tln, st.tx, st.tl), -1.0, 1.0);
      ok = std::acos(cosang) <= o_.max_tangent_angle_rad;
    }
    if (!ok) {
      ++st.res.corrector_failures;
      st.h *= 0.5;
      if (st.h >= o_.min_step) continue;
      // Jump over a discontinuity of F: corrections at fixed λ beyond the current point.
      const JumpOutcome jump = try_jump(st);
      if (jump == JumpOutcome::stopped) return finish(st, Status::stopped_by_callback, "stopped by the callback");
      if (jump == JumpOutcome::none) return finish(st, Status::step_too_small, "the corrector failed at the smallest step");
      if (st.lambda >= o_.lambda_max || st.lambda <= o_.lambda_min) {
        st.res.points.back().kind = PointKind::end;
        return finish(st, Status::finished, "reached the end of the parameter interval");
      }
      continue;
    }
    dxs = xn - st.x;
    const double ds = std::sqrt(ws.wdot(dxs, ln - st.lambda, dxs, ln - st.lambda));
    st.seg_ta = &st.tx;
    st.seg_tla = st.tl;
    st.seg_tb = &txn;
    st.seg_tlb = tln;
    st.seg_len = ds;

    // Does this step leave the λ interval? Then the segment ends at the bound.
    const bool beyond = ln > o_.lambda_max || ln < o_.lambda_min;
    const double bound = ln > o_.lambda_max ? o_.lambda_max : o_.lambda_min;
    const double seg_end_tau = beyond ? (bound - st.lambda) / (ln - st.lambda) : 1.0;
    if (!locate_specials(st, xn, ln, tln, rn, ds, seg_end_tau))
      return finish(st, Status::stopped_by_callback, "stopped by the callback");
    if (beyond) {
      Eigen::VectorXd xo;
      double ro = 0.0;
      const bool already = !st.res.points.empty() && same_parameter(st.res.points.back().lambda, bound);
      if (!already) {
        if (!point_at_lambda(st, st.x, st.lambda, xn, ln, bound, xo, ro))
          return finish(st, Status::step_too_small, "the end point did not converge");
        Point end = make_point(xo, bound, st.s + seg_end_tau * ds, st.tl, 0, ro, PointKind::end);
        end.requested = is_requested(bound);
        emit(st, std::move(end));  // the last point: the run ends whatever the callback says
      } else {
        // The callback has seen this point already (a requested λ or an event on the bound).
        st.res.points.back().kind = PointKind::end;
      }
      return finish(st, Status::finished, "reached the end of the parameter interval");
    }
    // Accept the regular point.
    st.s += ds;
    if (!emit(st, make_point(xn, ln, st.s, tln, its, rn, PointKind::regular)))
      return finish(st, Status::stopped_by_callback, "stopped by the callback");
    st.x_prev_pt = st.x;
    st.l_prev_pt = st.lambda;
    st.tx_prev = st.tx;
    st.tl_prev = st.tl;
    st.ds_prev = ds;
    st.have_prev = true;
    move_to(st, xn, ln, txn, tln, true);
    if (its <= o_.target_corrector_iterations / 2) st.h = std::min(st.h * 1.5, o_.max_step);
    else if (its > o_.target_corrector_iterations) st.h = std::max(st.h * 0.6, o_.min_step);
  }
}

}  // namespace vfbeam::continuation
