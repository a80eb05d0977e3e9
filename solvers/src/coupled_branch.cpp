#include "vfbeam/solvers/coupled_branch.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "vfbeam/core/invalid_input.hpp"

namespace vfbeam {

Activations ActivationPath::at(double l) const {
  auto mix = [l](double a, double b) { return a + l * (b - a); };
  return {mix(start.lca, end.lca), mix(start.ia, end.ia), mix(start.pca, end.pca), mix(start.ct, end.ct),
          mix(start.ta, end.ta)};
}

CoupledProblem::CoupledProblem(const CoupledSettings& settings, ActivationPath path)
    : settings_(settings),
      path_(path),
      posture_(posture_parameter_set(settings.set), settings.posture),
      beam_(settings.elements, settings.anterior),
      D_(posture_residual_scale(posture_.params())) {
  Jbq_.resize(beam_.unknowns(), 5);
}

BeamLoad CoupledProblem::load_of(const PostureOutputs& o, double lambda) const {
  return beam_load_from_posture(o, path_.at(lambda).ta);
}

void CoupledProblem::set_beam(const BeamLoad& load, const SectionProperties* section) {
  // The beam's data depend on the load alone: skip the set-up when it is unchanged.
  if (beam_set_ && load.strain == beam_load_.strain && load.theta_g_rad == beam_load_.theta_g_rad &&
      load.a_ta == beam_load_.a_ta)
    return;
  beam_.set_problem(settings_.beam, section ? *section : compute_section(settings_.beam, load), load);
  beam_load_ = load;
  beam_set_ = true;
}

Eigen::VectorXd CoupledProblem::pack(const JointState<double>& q, const Eigen::VectorXd& u) const {
  Eigen::VectorXd x(5 + u.size());
  x << q.xi_a, q.psi_a, q.theta_a, q.eps_t, q.eps_r, u;
  return x;
}

void CoupledProblem::residual(const Eigen::VectorXd& x, double lambda, Eigen::VectorXd& F) {
  const JointState<double> q = joints(x);
  F.resize(size());
  const auto rp = posture_.static_residual(q, path_.at(lambda));
  for (int i = 0; i < 5; ++i) F[i] = rp[i];
  u_ = x.tail(beam_.unknowns());
  set_beam(load_of(posture_.outputs(q), lambda));
  beam_.residual(u_, rb_);
  beam_ref_ = std::max(BeamSolver::scaled_norm(beam_, beam_.load()), 1e-300);
  F.tail(beam_.unknowns()) = rb_;
}

double CoupledProblem::residual_norm(const Eigen::VectorXd& F) const {
  const double rp = (D_.array() * F.head(5).array()).abs().maxCoeff() / 0.01;
  const double rb = BeamSolver::scaled_norm(beam_, F.tail(beam_.unknowns())) / beam_ref_;
  return std::max(rp, rb);
}

bool CoupledProblem::linearize(const Eigen::VectorXd& x, double lambda) {
  const JointState<double> q = joints(x);
  const Activations a = path_.at(lambda);
  Eigen::Matrix<double, 5, 1> rp;
  posture_residual_jacobian(posture_, q, a, rp, Jpp_);
  lu_.compute(Jpp_);
  const bool posture_ok = lu_.rcond() > 1e-14;

  // dε̄/dq and dθ_G/dq.
  const PostureOutputs o = posture_.outputs(q);
  Eigen::Matrix<double, 1, 5> de, dth;
  posture_drive_gradients(posture_, q, de, dth);

  // Beam: R_b depends on the load through L, μ_c, M_c,0 (ε̄, a_ta), M̃_r and tan θ_G (θ_G);
  // chain rule with the exact section and residual sensitivities.
  const BeamLoad load = load_of(o, lambda);
  u_ = x.tail(beam_.unknowns());
  const Eigen::VectorXd& u = u_;
  const SectionProperties sec = compute_section(settings_.beam, load);
  set_beam(load, &sec);
  const SectionLoadDerivatives sd = section_load_derivatives(settings_.beam, load, sec);
  beam_.residual_sensitivity(u, sens_);
  const double sec2 = 1.0 + beam_.tan_theta_g() * beam_.tan_theta_g();  // d tan θ / dθ
  dRde_ = sens_.d_length * sd.dL_dstrain_m + sens_.d_mu * sd.dmu_dstrain_N_m2 + sens_.d_Mc0 * sd.dMc0_dstrain_N_m;
  dRdt_ = sens_.d_tan_theta * sec2 + sens_.d_Mr * sd.dMr_dtheta_N_m_per_rad;
  Jbq_.noalias() = dRde_ * de;
  Jbq_.noalias() += dRdt_ * dth;
  const double dta = path_.end.ta - path_.start.ta;

  Fl_.resize(size());
  const Activations delta{path_.end.lca - path_.start.lca, path_.end.ia - path_.start.ia,
                          path_.end.pca - path_.start.pca, path_.end.ct - path_.start.ct, dta};
  const auto p1 = posture_.static_residual(q, delta);
  const auto p0 = posture_.static_residual(q, Activations{});
  for (int i = 0; i < 5; ++i) Fl_[i] = p1[i] - p0[i];  // the posture residual is affine in a
  Fl_.tail(beam_.unknowns()) = sens_.d_Mc0 * (sd.dMc0_da_ta_N_m * dta);  // R_b is affine in a_ta

  if (Jbb_.nonZeros() != beam_.stiffness().nonZeros()) {
    Jbb_ = beam_.stiffness();
    ldlt_.analyze(Jbb_);
  }
  beam_.jacobian(u, Jbb_);
  const bool beam_ok = ldlt_.factorize(Jbb_);
  return posture_ok && beam_ok;
}

void CoupledProblem::parameter_derivative(Eigen::VectorXd& F_lambda) { F_lambda = Fl_; }

void CoupledProblem::solve(const Eigen::VectorXd& b, Eigen::VectorXd& y) {
  b1_ = b;  // a block of one column
  solve(b1_, y1_);
  y = y1_.col(0);
}

void CoupledProblem::solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& Y) {
  // Block elimination: the posture block first (it does not see the beam), then the beam
  // block with the coupling moved to the right side.
  const int nb = beam_.unknowns();
  Y.resize(size(), B.cols());
  const Eigen::Matrix<double, 5, Eigen::Dynamic> yp = lu_.solve(B.topRows(5));
  Y.topRows(5) = yp;
  rhs2_ = B.bottomRows(nb);
  for (Eigen::Index j = 0; j < B.cols(); ++j)  // (a GEMM call costs more than it saves here)
    for (int k = 0; k < 5; ++k) rhs2_.col(j) -= yp(k, j) * Jbq_.col(k);
  ldlt_.solve(rhs2_, yb2_);
  Y.bottomRows(nb) = yb2_;
}

bool CoupledProblem::jacobian(Eigen::SparseMatrix<double>& J) {
  const int n = size(), nb = beam_.unknowns();
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(25 + 5 * nb + Jbb_.nonZeros());
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) t.emplace_back(i, j, Jpp_(i, j));
  for (int i = 0; i < nb; ++i)
    for (int j = 0; j < 5; ++j)
      if (Jbq_(i, j) != 0.0) t.emplace_back(5 + i, j, Jbq_(i, j));
  for (int k = 0; k < Jbb_.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(Jbb_, k); it; ++it)
      t.emplace_back(5 + it.row(), 5 + it.col(), it.value());
  J.resize(n, n);
  J.setFromTriplets(t.begin(), t.end());
  return true;
}

Eigen::VectorXd CoupledProblem::weights() const {
  Eigen::VectorXd w(size());
  w.head(5) << 1e3, 1e3, 10.0, 10.0, 10.0;  // 1 mm, 1 mm, 0.1 rad, 0.1, 0.1 count as 1
  const double sn = std::sqrt(static_cast<double>(beam_.elements()));
  for (int i = 0; i < beam_.unknowns(); ++i) {
    // The whole fold counts as one unit: 1 mm of deflection, 0.1 of slope.
    w[5 + i] = beam_.is_deflection_unknown(i) ? 1.0 / (1e-3 * sn) : 1.0 / (0.1 * sn);
  }
  return w;
}

const BeamSolution& CoupledProblem::shape(const Eigen::VectorXd& x, double lambda, SectionProperties* section) {
  if (!(lambda == shape_lambda_ && shape_x_.size() == x.size() && shape_x_ == x)) {
    const BeamLoad load = load_of(posture_.outputs(joints(x)), lambda);
    shape_section_ = compute_section(settings_.beam, load);
    set_beam(load, &shape_section_);
    shape_cache_ = postprocess(beam_, shape_section_, x.tail(beam_.unknowns()), settings_.pattern);
    shape_x_ = x;
    shape_lambda_ = lambda;
  }
  if (section) *section = shape_section_;
  return shape_cache_;
}

BeamSolution CoupledProblem::take_shape(const Eigen::VectorXd& x, double lambda, SectionProperties* section) {
  shape(x, lambda, section);
  shape_lambda_ = NAN;  // the cache is moved out
  return std::move(shape_cache_);
}

void SweepOptions::validate() const {
  path.start.validate();
  path.end.validate();
  for (double l : at) require_in_closed("--at", l, 0.0, 1.0);
  require_in_closed("--max-step", max_step, 1e-6, 1.0);
  require_in_closed("event_tol", event_tol, 1e-12, 1e-2);
}

SweepResult run_sweep(const CoupledSettings& settings, const SweepOptions& options,
                      const std::function<void(double)>& progress) {
  options.validate();
  settings.validate();
  const auto t0 = std::chrono::steady_clock::now();
  SweepResult res;
  CoupledModel model(settings);
  const CoupledSolution start = model.solve(options.path.at(0.0));
  if (!succeeded(start.status)) {
    res.status = continuation::Status::start_failed;
    res.message = "the start point did not converge: " + start.message;
    return res;
  }
  CoupledProblem problem(settings, options.path);
  const Eigen::VectorXd x0 = problem.pack(start.posture.q, start.beam.u);

  continuation::Options co;
  co.lambda_min = 0.0;
  co.lambda_max = 1.0;
  co.max_step = options.max_step;
  co.initial_step = std::min(0.02, options.max_step);
  co.min_step = 1e-6;
  co.max_jump = 0.1;  // the posture residual jumps at the collision switch (ξ02 = 0)
  co.output_at = options.at;
  co.event_tol = options.event_tol;
  co.corrector_tol = 1e-9;
  co.max_corrector_iterations = 15;
  co.target_corrector_iterations = 5;
  co.chord_newton = true;
  co.predictor = continuation::Predictor::cubic;

  continuation::Engine engine(co);
  engine.add_event(continuation::LabelEvent{
      "pattern", [&](const Eigen::VectorXd& x, double l) { return static_cast<int>(problem.shape(x, l).pattern); }});
  engine.add_event(continuation::LabelEvent{"contact", [&](const Eigen::VectorXd& x, double l) {
                                              return problem.shape(x, l).contact.contact_length_m > 0.0 ? 1 : 0;
                                            }});
  engine.add_event(continuation::ContinuousEvent{
      "vocal_process", [&](const Eigen::VectorXd& x, double) { return problem.posture_outputs(x).xi02; }});

  auto names = [](int pattern) { return std::string(to_string(static_cast<Pattern>(pattern))); };
  // Each accepted point is post-processed once, in the callback (the label events have just
  // evaluated the same state, so the shape comes from the problem's cache).
  const continuation::Result cr = engine.run(problem, x0, 0.0, [&](const continuation::Point& p) {
    if (progress) progress(p.lambda);
    BranchPoint bp;
    bp.lambda = p.lambda;
    bp.activations = options.path.at(p.lambda);
    bp.kind = p.kind;
    bp.label = p.label;
    bp.posture = problem.posture_outputs(p.x);
    bp.shape = problem.take_shape(p.x, p.lambda, &bp.section);  // the labels were evaluated already
    bp.u = problem.beam_state(p.x);
    if (p.kind == continuation::PointKind::event || p.kind == continuation::PointKind::fold) {
      BranchEvent ev;
      ev.lambda = p.lambda;
      ev.activations = bp.activations;
      if (p.kind == continuation::PointKind::fold) {
        ev.kind = "fold";
      } else if (p.label.rfind("pattern:", 0) == 0) {
        ev.kind = "pattern_change";
        ev.detail = names(p.label_from) + "->" + names(p.label_to);
      } else if (p.label.rfind("contact:", 0) == 0) {
        ev.kind = p.label_to == 1 ? "contact_onset" : "contact_loss";
      } else if (p.label == "jump") {
        ev.kind = "discontinuity";
        char buf[160];
        std::snprintf(buf, sizeof buf, "jump from lambda = %.9g (the posture balance jumps at the collision switch xi02 = 0)",
                      res.points.empty() ? 0.0 : res.points.back().lambda);
        ev.detail = buf;
      } else if (p.label == "vocal_process") {
        ev.kind = bp.posture.xi02 <= 0 ? "vocal_process_closure" : "vocal_process_opening";
      } else {
        ev.kind = p.label;
      }
      res.events.push_back(ev);
    }
    res.points.push_back(std::move(bp));
    return true;
  });
  res.status = cr.status;
  res.message = cr.message;
  res.corrector_failures = cr.corrector_failures;
  res.work = cr.work;
  // Requested λ values inside a jump (no root of the balance there) get a point solve, whose
  // posture falls back to the relaxed steady state on the collision switch.
  for (double l : options.at) {
    const bool present = std::any_of(res.points.begin(), res.points.end(), [&](const BranchPoint& p) {
      return std::abs(p.lambda - l) <= 1e-12 && (p.kind == continuation::PointKind::requested || p.label == "requested" ||
                                                 p.kind == continuation::PointKind::start || p.kind == continuation::PointKind::end);
    });
    if (present || res.status != continuation::Status::finished) continue;
    const CoupledSolution ps = model.solve(options.path.at(l));
    if (!succeeded(ps.status)) continue;
    BranchPoint bp;
    bp.lambda = l;
    bp.activations = options.path.at(l);
    bp.kind = continuation::PointKind::requested;
    bp.label = std::string("point solve: ") + to_string(ps.posture.status);
    bp.posture = ps.posture.outputs;
    bp.section = ps.section;
    bp.shape = ps.shape;
    bp.u = ps.beam.u;
    const auto it = std::find_if(res.points.begin(), res.points.end(), [&](const BranchPoint& p) { return p.lambda > l; });
    res.points.insert(it, std::move(bp));
  }
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace vfbeam
