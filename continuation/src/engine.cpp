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

double Engine::wdot(const Eigen::VectorXd& ax, double al, const Eigen::VectorXd& bx, double bl) const {
  return (w2_.array() * ax.array() * bx.array()).sum() + al * bl;
}

bool Engine::bordered_solve(Problem& p, bool factored, const Eigen::VectorXd& Fl, const Eigen::VectorXd& c,
                            double d, const Eigen::VectorXd& r, double rho, Eigen::VectorXd& dx, double& dl,
                            const Eigen::VectorXd* a_known, bool r_is_zero, bool b_in_workspace) {
  Eigen::VectorXd& b = work_b_;
  const Eigen::VectorXd* ap = a_known;
  double denom = 0.0, scale = 0.0;
  if (factored) {
    if (!ap) {
      p.solve(Fl, work_a_);
      ++work_.linear_solves;
      ap = &work_a_;
    }
    if (r_is_zero) {
      b.setZero(r.size());
    } else if (!b_in_workspace) {
      p.solve(r, b);
      ++work_.linear_solves;
    }
  }
  const Eigen::VectorXd& a = factored ? *ap : work_a_;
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
    ++work_.linear_solves;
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
  ++work_.fallback_solves;
  if (lu.info() != Eigen::Success) return false;
  Eigen::VectorXd rhs(n + 1);
  rhs << r, rho;
  const Eigen::VectorXd z = lu.solve(rhs);
  if (!z.allFinite()) return false;
  dx = z.head(n);
  dl = z[n];
  return true;
}

void Engine::set_weights(Problem& p) {
  w_ = p.weights();
  w2_ = w_.array().square().matrix();
}

bool Engine::linearize(Problem& p, const Eigen::VectorXd& x, double lambda) {
  last_factored_ = p.linearize(x, lambda);
  ++work_.linearizations;
  lin_prepared_ = false;
  return last_factored_;
}

bool Engine::prepare_parameter_solve(Problem& p, const Eigen::VectorXd* residual) {
  if (lin_prepared_) return false;
  p.parameter_derivative(lin_Fl_);
  lin_prepared_ = true;
  if (!last_factored_) return false;
  // F_x⁻¹ F_λ: every bordered solve on this linearisation reuses it. With a Newton residual F,
  // −F_x⁻¹ F shares the solve (two right sides for little more than one).
  if (!residual) {
    p.solve(lin_Fl_, lin_a_);
    ++work_.linear_solves;
    return false;
  }
  work_B_.resize(lin_Fl_.size(), 2);
  work_B_.col(0) = lin_Fl_;
  work_B_.col(1) = -*residual;
  p.solve(work_B_, work_Y_);
  work_.linear_solves += 2;
  lin_a_ = work_Y_.col(0);
  work_b_ = work_Y_.col(1);
  return true;
}

int Engine::correct(Problem& p, Eigen::VectorXd& x, double& lambda, const Eigen::VectorXd& tx, double tl,
                    const Eigen::VectorXd& xp, double lp, bool fix_lambda, double& rnorm) {
  Eigen::VectorXd& c = work_c_;
  Eigen::VectorXd& F = work_F_;
  Eigen::VectorXd& dx = work_dx_;
  c = (w2_.array() * tx.array()).matrix();
  bool factored = false, have_linearization = false, b_known = false;
  double previous = INFINITY, best = INFINITY;
  int stalled = 0;  // iterations since the residual last reached a new minimum
  for (int k = 0; k <= o_.max_corrector_iterations; ++k) {
    p.residual(x, lambda, F);
    ++work_.residual_evaluations;
    rnorm = p.residual_norm(F);
    if (!std::isfinite(rnorm)) return -1;
    if (rnorm <= o_.corrector_tol) return k;
    if (k == o_.max_corrector_iterations) break;
    // Newton cycling (typically across a discontinuity of F): give up early.
    if (rnorm < 0.9 * best) { best = rnorm; stalled = 0; }
    else if (++stalled >= o_.max_stalled_iterations) break;
    // Chord Newton: keep the linearisation while it contracts the residual well.
    if (!o_.chord_newton || !have_linearization || rnorm > 0.25 * previous) {
      factored = linearize(p, x, lambda);
      have_linearization = true;
      if (!factored && fix_lambda) return -1;
      if (!fix_lambda) b_known = prepare_parameter_solve(p, &F);
    }
    previous = rnorm;
    if (fix_lambda) {
      p.solve(-F, dx);
      ++work_.linear_solves;
      if (!dx.allFinite()) return -1;
      x += dx;
    } else {
      work_d_ = x - xp;
      const double N = c.dot(work_d_) + tl * (lambda - lp);
      double dl = 0.0;
      if (!bordered_solve(p, factored, lin_Fl_, c, tl, -F, -N, dx, dl, factored ? &lin_a_ : nullptr, false, b_known))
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
                     double ref_lambda, Eigen::VectorXd& t_x, double& t_lambda, bool relinearize) {
  if (w_.size() != p.size()) set_weights(p);
  ++work_.tangents;
  const bool factored = relinearize ? linearize(p, x, lambda) : last_factored_;
  prepare_parameter_solve(p);  // nothing to do when the corrector already did it
  Eigen::VectorXd& c = work_tc_;
  c = (w2_.array() * ref_x.array()).matrix();
  if (!bordered_solve(p, factored, lin_Fl_, c, ref_lambda, Eigen::VectorXd::Zero(p.size()), 1.0, t_x, t_lambda,
                      factored ? &lin_a_ : nullptr, true))
    return false;
  const double nrm = std::sqrt(wdot(t_x, t_lambda, t_x, t_lambda));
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

Point make_point(const Eigen::VectorXd& x, double lambda, double s, double t_lambda, int its, double r, PointKind k,
                 std::string label = {}) {
  Point pt;
  pt.s = s;
  pt.lambda = lambda;
  pt.x = x;
  pt.tangent_lambda = t_lambda;
  pt.corrector_iterations = its;
  pt.residual_norm = r;
  pt.kind = k;
  pt.label = std::move(label);
  return pt;
}

}  // namespace

/// The state of one run: the current point and tangent, the previous point, the event
/// detectors armed at the current point, and the accepted step that guesses on it use.
struct Engine::RunState {
  RunState(Problem& problem, const Callback& callback) : p(problem), cb(callback) {}
  Problem& p;
  const Callback& cb;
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

Result Engine::finish(RunState& st, Status status, std::string message) const {
  st.res.status = status;
  st.res.message = std::move(message);
  st.res.work = work_;
  st.res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - st.t_start).count();
  return std::move(st.res);
}

bool Engine::emit(RunState& st, Point pt) const {
  st.res.points.push_back(std::move(pt));
  return !st.cb || st.cb(st.res.points.back());
}

Point Engine::label_point(Point pt, std::size_t k, int from, int to) const {
  pt.label = labels_[k].name + ":" + std::to_string(from) + "->" + std::to_string(to);
  pt.label_from = from;
  pt.label_to = to;
  return pt;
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
                              double tau, Eigen::VectorXd& xo, double& lo, double& ro) {
  const Eigen::VectorXd cx = xb - xa;
  const double cl = lb - la;
  const double cn = std::sqrt(wdot(cx, cl, cx, cl));
  ++work_.event_corrections;
  guess_on_segment(st, xa, la, xb, lb, tau, xo, lo);
  const Eigen::VectorXd xp = xo;
  const double lp = lo;
  return correct(st.p, xo, lo, cx / cn, cl / cn, xp, lp, false, ro) >= 0;
}

bool Engine::point_at_lambda(RunState& st, const Eigen::VectorXd& xa, double la, const Eigen::VectorXd& xb, double lb,
                             double target, Eigen::VectorXd& xo, double& ro) {
  ++work_.event_corrections;
  const double tau = (target - la) / (lb - la);
  double lo = target;
  guess_on_segment(st, xa, la, xb, lb, tau, xo, lo);
  lo = target;
  return correct(st.p, xo, lo, st.zero, 1.0, xo, target, true, ro) >= 0;
}

void Engine::move_to(RunState& st, const Eigen::VectorXd& xm, double lm, const Eigen::VectorXd& txm, double tlm,
                     bool known) {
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

Engine::JumpOutcome Engine::try_jump(RunState& st) {
  const double sgn = st.tl >= 0 ? 1.0 : -1.0;
  if (!(o_.max_jump > 0 && std::abs(st.tl) > 1e-8)) return JumpOutcome::none;
  for (double dl = 10 * o_.event_tol; dl <= o_.max_jump * (1 + 1e-12); dl *= 2.0) {
    double lt = st.lambda + sgn * dl;
    if (lt > o_.lambda_max || lt < o_.lambda_min) lt = sgn > 0 ? o_.lambda_max : o_.lambda_min;
    Eigen::VectorXd xj = st.x + ((lt - st.lambda) / st.tl) * st.tx;
    double lj = lt, rj = 0.0;
    const int kj = correct(st.p, xj, lj, st.zero, 1.0, xj, lt, true, rj);
    Eigen::VectorXd txj;
    double tlj = 0.0;
    if (kj < 0 || !tangent(st.p, xj, lj, st.tx, st.tl, txj, tlj)) {
      if (lt == o_.lambda_max || lt == o_.lambda_min) break;
      continue;
    }
    const Eigen::VectorXd dxj = xj - st.x;
    st.s += std::sqrt(wdot(dxj, lj - st.lambda, dxj, lj - st.lambda));
    if (!emit(st, make_point(xj, lj, st.s, tlj, kj, rj, PointKind::event, "jump"))) return JumpOutcome::stopped;
    // Events passed over by the jump are reported at the far side of it.
    for (std::size_t k = 0; k < continuous_.size(); ++k) {
      const double gj = continuous_[k].g(xj, lj);
      if ((gj < 0) != (st.g_prev[k] < 0) && st.g_prev[k] != 0.0)
        st.res.points.push_back(make_point(xj, lj, st.s, tlj, kj, rj, PointKind::event, continuous_[k].name));
    }
    for (std::size_t k = 0; k < labels_.size(); ++k) {
      const int lj2 = labels_[k].label(xj, lj);
      if (lj2 != st.labels_prev[k])
        st.res.points.push_back(
            label_point(make_point(xj, lj, st.s, tlj, kj, rj, PointKind::event), k, st.labels_prev[k], lj2));
    }
    move_to(st, xj, lj, txj, tlj, false);
    st.have_prev = false;
    st.h = o_.initial_step;
    return JumpOutcome::jumped;
  }
  return JumpOutcome::none;
}

bool Engine::locate_specials(RunState& st, const Eigen::VectorXd& xn, double ln, double tln, double rn, double ds,
                             double seg_end_tau) {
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
    specials.push_back({tau, make_point(xo, target, s + tau * ds, tl + tau * (tln - tl), 0, ro, PointKind::requested, "requested")});
  }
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
      specials.push_back({tb, make_point(xo, lo, s + tb * ds, tl + tb * (tln - tl), 0, ro, PointKind::event, continuous_[k].name)});
  }
  // Label events (bisection).
  for (std::size_t k = 0; k < labels_.size(); ++k) {
    const int l1 = labels_[k].label(xn, ln);
    st.labels_new[k] = l1;
    if (l1 == st.labels_prev[k]) continue;
    double ta = 0, tb = 1, la = lambda, lb = ln;
    int lab_b = l1;
    Eigen::VectorXd xb = xn, xo;
    double lo = ln, ro = 0.0, rb = rn;
    for (int iter = 0; iter < 200 && std::abs(lb - la) > o_.event_tol; ++iter) {
      const double tau = 0.5 * (ta + tb);
      if (!point_on_segment(st, x, lambda, xn, ln, tau, xo, lo, ro)) break;
      const int lm = labels_[k].label(xo, lo);
      if (lm == st.labels_prev[k]) { ta = tau; la = lo; }
      else { tb = tau; lb = lo; xb = xo; lab_b = lm; rb = ro; }
    }
    if (tb <= seg_end_tau)
      specials.push_back({tb, label_point(make_point(xb, lb, s + tb * ds, tl + tb * (tln - tl), 0, rb, PointKind::event),
                                          k, st.labels_prev[k], lab_b)});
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
      if (!tangent(st.p, xo, lo, st.tx, tl, txo, tlo)) break;
      xbest = xo; lbest = lo; rbest = ro; tbest = tlo; taubest = tau;
      if (std::abs(tlo) <= 1e-10 || tb - ta <= 1e-12) break;
      if ((tlo > 0) == (fa > 0)) { ta = tau; fa = tlo; if (side == -1) fb *= 0.5; side = -1; }
      else { tb = tau; fb = tlo; if (side == 1) fa *= 0.5; side = 1; }
    }
    specials.push_back({taubest, make_point(xbest, lbest, s + taubest * ds, tbest, 0, rbest, PointKind::fold, "fold")});
  }
  std::stable_sort(specials.begin(), specials.end(), [](const Special& a, const Special& b) { return a.tau < b.tau; });
  for (Special& sp : specials)
    if (!emit(st, std::move(sp.point))) return false;
  return true;
}

Result Engine::run(Problem& p, const Eigen::VectorXd& x0, double lambda0, const Callback& cb) {
  RunState st(p, cb);
  set_weights(p);
  work_ = WorkCounters{};
  last_factored_ = lin_prepared_ = false;
  st.zero = Eigen::VectorXd::Zero(p.size());
  st.x = x0;
  st.lambda = lambda0;
  const int it0 = correct(p, st.x, st.lambda, st.zero, 1.0, st.x, st.lambda, true, st.rn);
  if (it0 < 0) return finish(st, Status::start_failed, "the start point did not converge");
  if (!tangent(p, st.x, st.lambda, st.zero, static_cast<double>(o_.direction), st.tx, st.tl))
    return finish(st, Status::start_failed, "no tangent at the start point");

  const bool start_requested = std::any_of(o_.output_at.begin(), o_.output_at.end(),
                                            [&](double l) { return std::abs(l - st.lambda) <= 1e-14; });
  if (!emit(st, make_point(st.x, st.lambda, 0.0, st.tl, it0, st.rn, PointKind::start, start_requested ? "requested" : "")))
    return finish(st, Status::stopped_by_callback, "stopped by the callback");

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
      const double nn = std::sqrt(wdot(dirx, dirl, dirx, dirl));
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
    const int its = correct(p, xn, ln, dirx, dirl, xp, lp, false, rn);
    double tln = 0.0;
    bool ok = its >= 0 && tangent(p, xn, ln, st.tx, st.tl, txn, tln, !(o_.reuse_linearization && its >= 1));
    if (ok) {
      const double cosang = std::clamp(wdot(txn, tln, st.tx, st.tl), -1.0, 1.0);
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
    const double ds = std::sqrt(wdot(dxs, ln - st.lambda, dxs, ln - st.lambda));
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
      const bool already = !st.res.points.empty() && std::abs(st.res.points.back().lambda - bound) <= 1e-14;
      if (!already) {
        if (!point_at_lambda(st, st.x, st.lambda, xn, ln, bound, xo, ro))
          return finish(st, Status::step_too_small, "the end point did not converge");
        st.res.points.push_back(make_point(xo, bound, st.s + seg_end_tau * ds, st.tl, 0, ro, PointKind::end));
      } else {
        st.res.points.back().kind = PointKind::end;
      }
      if (cb) cb(st.res.points.back());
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
