// CoupledProblem (coupled_problem.hpp): the coupled model as a continuation problem.
#include "vfbeam/solvers/coupled/coupled_problem.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "vfbeam/core/invalid_input.hpp"
#include "vfbeam/core/warnings.hpp"

namespace vfbeam {

Activations ActivationPath::at(double l) const {
  auto mix = [l](double a, double b) { return a + l * (b - a); };
  return {mix(start.lca, end.lca), mix(start.ia, end.ia), mix(start.pca, end.pca), mix(start.ct, end.ct),
          mix(start.ta, end.ta)};
}

CoupledProblem::CoupledProblem(const CoupledSettings& settings, ActivationPath path)
    : settings_(settings),
      path_(path),
      posture_(posture_parameters(settings.set, settings.posture_overrides), settings.posture),
      beam_(settings.elements, settings.anterior),
      D_(posture_residual_scale(posture_.params())) {
  Jbq_.resize(beam_.unknowns(), 5);
  strength_ = settings.coupling == Coupling::two_way ? 1.0 : 0.0;
}

VocalProcessLoad CoupledProblem::load_on_vocal_process(const Eigen::VectorXd& u) const {
  const double R = beam_.support_reactions(u).posterior_N;
  const double th = std::atan(beam_.tan_theta_g());
  return {R * std::cos(th), R * std::sin(th), -settings_.beam.K_p_N_m_per_rad * u[beam_.unknowns() - 1]};
}

VocalProcessLoad CoupledProblem::fold_load(const Eigen::VectorXd& x, double lambda) {
  set_beam(load_of(posture_.outputs(joints(x)), lambda));
  return load_on_vocal_process(x.tail(beam_.unknowns()));
}

void CoupledProblem::activation_derivative(const Activations& d, Eigen::VectorXd& F_a) const {
  F_a.resize(size());
  const auto p1 = posture_.static_residual(lin_q_, d);
  const auto p0 = posture_.static_residual(lin_q_, Activations{});
  for (int i = 0; i < 5; ++i) F_a[i] = p1[i] - p0[i];  // the posture residual is affine in a
  F_a.tail(beam_.unknowns()) = sens_.d_Mc0 * (dMc0_da_ta_ * d.ta);
}

void CoupledProblem::coupling_derivative(Eigen::VectorXd& F_s) const {
  F_s.setZero(size());
  F_s.head(5) = Qs_;
}

BeamLoad CoupledProblem::load_of(const PostureOutputs& o, double lambda) const {
  return beam_load_from_posture(o, path_.at(lambda).ta);
}

void CoupledProblem::set_beam(const BeamLoad& load, const SectionProperties* section) {
  // The beam's data depend on the load alone: skip the set-up when it is unchanged.
  if (beam_set_ && load.strain == beam_load_.strain && load.theta_g_rad == beam_load_.theta_g_rad &&
      load.a_ta == beam_load_.a_ta)
    return;
  // Predicted states may lie just outside the activation range (λ slightly beyond 1), where
  // the section is still defined: no range check here. A refused section leaves the beam as
  // it was but no longer set up for beam_load_.
  beam_set_ = false;
  beam_.set_problem_with_section(settings_.beam, section ? *section : compute_section(settings_.beam, load), load);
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
  u_ = x.tail(beam_.unknowns());
  if (!x.allFinite()) {
    F.setConstant(std::numeric_limits<double>::quiet_NaN());
    return;
  }
  try {
    set_beam(load_of(posture_.outputs(q), lambda));
  } catch (const InvalidInput&) {
    // A trial state far from any solution (a wild Newton step) can give a section without
    // bending stiffness: no residual there, which Newton and the engine treat as a failed step.
    F.setConstant(std::numeric_limits<double>::quiet_NaN());
    return;
  }
  VocalProcessLoad load;
  if (strength_ != 0.0) {
    load = load_on_vocal_process(u_);
    load.fx_N *= strength_;
    load.fy_N *= strength_;
    load.moment_N_m *= strength_;
    if (!std::isfinite(load.fx_N) || !std::isfinite(load.fy_N) || !std::isfinite(load.moment_N_m)) {
      F.setConstant(std::numeric_limits<double>::quiet_NaN());
      return;
    }
  }
  posture_.set_vocal_process_load(load);
  const auto rp = posture_.static_residual(q, path_.at(lambda));
  for (int i = 0; i < 5; ++i) F[i] = rp[i];
  beam_.residual(u_, rb_);
  F.tail(beam_.unknowns()) = rb_;
}

double CoupledProblem::NormParts::value() const {
  return std::max(posture, std::max(0.0, beam - beam_floor) / beam_ref);
}

CoupledProblem::NormParts CoupledProblem::norm_parts(const Eigen::VectorXd& x, double lambda,
                                                     const Eigen::VectorXd& F) {
  NormParts n;
  n.posture = (D_.array() * F.head(5).array()).abs().maxCoeff() / 0.01;
  const int nb = beam_.unknowns();
  set_beam(load_of(posture_.outputs(joints(x)), lambda));  // as residual() left it (cached)
  n.beam = BeamSolver::scaled_norm(beam_, F.tail(nb));
  n.beam_ref = std::max(BeamSolver::scaled_norm(beam_, beam_.load()), 1e-300);
  // The part of the beam residual above its round-off floor: on fine meshes the floor lies
  // above any relative tolerance, and a residual at the floor is as converged as it can be.
  // The floor costs a pass over K and the contact force (about a fifth of a sweep's time if
  // taken at every residual); a residual more than 100 times above the floor's bound is left
  // whole (at most 1 % high).
  const Eigen::Ref<const Eigen::VectorXd> u = x.tail(nb);
  if (!(n.beam > 1e2 * BeamSolver::residual_floor_bound(beam_, u, n.beam))) {
    const bool same = std::isfinite(floor_) && floor_load_.strain == beam_load_.strain &&
                      floor_load_.theta_g_rad == beam_load_.theta_g_rad && floor_load_.a_ta == beam_load_.a_ta &&
                      floor_u_.size() == u.size() && floor_u_ == u;
    if (!same) {
      floor_ = BeamSolver::residual_floor(beam_, u);
      floor_load_ = beam_load_;
      floor_u_ = u;
    }
    n.beam_floor = floor_;
  }
  return n;
}

double CoupledProblem::residual_norm(const Eigen::VectorXd& x, double lambda, const Eigen::VectorXd& F) {
  if (!x.allFinite() || !F.allFinite()) return std::numeric_limits<double>::quiet_NaN();
  try {
    return norm_parts(x, lambda, F).value();
  } catch (const InvalidInput&) {
    return std::numeric_limits<double>::quiet_NaN();  // no beam section at x (as in residual())
  }
}

bool CoupledProblem::accept(const Eigen::VectorXd& x, double lambda, const Eigen::VectorXd& F, double tol,
                            const Eigen::VectorXd& dx) {
  if (!x.allFinite() || !F.allFinite()) return false;
  NormParts n;
  try {
    n = norm_parts(x, lambda, F);
  } catch (const InvalidInput&) {
    return false;
  }
  if (n.value() > tol) return false;
  if (std::max(n.posture, n.beam / n.beam_ref) <= tol) return true;  // converged without the floor
  if (dx.size() != x.size()) return false;
  const int nb = beam_.unknowns();
  const Eigen::VectorXd u = x.tail(nb), du = dx.tail(nb);
  const double bound_m =
      settings_.beam_solver.precision_limited_accuracy * BeamSolver::deflection_scale(beam_, u);
  if (BeamSolver::max_abs_deflection(beam_, du) > bound_m) return false;
  const int now = beam_.contact_measures(u).elements_in_contact;
  const int before = beam_.contact_measures(u - du).elements_in_contact;
  return std::abs(now - before) <= 1;
}

bool CoupledProblem::linearize(const Eigen::VectorXd& x, double lambda) {
  const JointState<double> q = joints(x);
  const Activations a = path_.at(lambda);
  lin_ok_ = false;
  lin_strength_ = strength_;
  if (!x.allFinite()) return false;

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
  try {
    set_beam(load, &sec);
  } catch (const InvalidInput&) {
    return false;  // as in residual(): no beam at this state
  }
  // The fold's load is computed under two-way coupling only (also at strength 0: the
  // homotopy's derivative ∂F/∂s needs it); the one-way model has none.
  const bool two_way = settings_.coupling == Coupling::two_way || strength_ != 0.0;
  VocalProcessLoad fold;
  if (two_way) {
    fold = load_on_vocal_process(u);  // at strength 1
    if (!std::isfinite(fold.fx_N) || !std::isfinite(fold.fy_N) || !std::isfinite(fold.moment_N_m)) return false;
  }
  posture_.set_vocal_process_load(strength_ != 0.0 ? VocalProcessLoad{strength_ * fold.fx_N, strength_ * fold.fy_N,
                                                                        strength_ * fold.moment_N_m}
                                                   : VocalProcessLoad{});
  Eigen::Matrix<double, 5, 1> rp;
  posture_residual_jacobian(posture_, q, a, rp, Jpp_);  // with ∂Q/∂θ_a at the fixed load
  const SectionLoadDerivatives sd = section_load_derivatives(settings_.beam, load, sec);
  lin_q_ = q;
  dMc0_da_ta_ = sd.dMc0_da_ta_N_m;
  beam_.residual_sensitivity(u, sens_);
  const double sec2 = 1.0 + beam_.tan_theta_g() * beam_.tan_theta_g();  // d tan θ / dθ
  dRde_ = sens_.d_length * sd.dL_dstrain_m + sens_.d_mu * sd.dmu_dstrain_N_m2 + sens_.d_Mc0 * sd.dMc0_dstrain_N_m;
  if (beam_.theory() == BeamTheory::timoshenko) dRde_ += sens_.d_shear * sd.dS_dstrain_N;
  dRdt_ = sens_.d_tan_theta * sec2 + sens_.d_Mr * sd.dMr_dtheta_N_m_per_rad;
  Jbq_.noalias() = dRde_ * de;
  Jbq_.noalias() += dRdt_ * dth;

  // Two-way: F = s R_L (cos θ_G, sin θ_G) depends on q through R_L's section and θ_G, and on u
  // through R_L; the moment −s K_p φ(L) on u alone.
  Qs_.setZero();
  P_.setZero();
  if (two_way) {
    const auto Jv = posture::vocal_process_jacobian(posture_.params(), q.theta_a);
    const double th = std::atan(beam_.tan_theta_g()), c = std::cos(th), sn = std::sin(th);
    const double R = beam_.support_reactions(u).posterior_N;
    const ResidualSensitivity::Reaction& r = sens_.reaction;
    double dR_de = r.d_length * sd.dL_dstrain_m + r.d_mu * sd.dmu_dstrain_N_m2;
    if (beam_.theory() == BeamTheory::timoshenko) dR_de += r.d_shear * sd.dS_dstrain_N;
    const Eigen::Matrix<double, 1, 5> dR_dq = dR_de * de + r.d_tan_theta * sec2 * dth;
    // ∂F/∂q (2 × 5) at strength 1, and Jᵀ (3 × 2).
    Eigen::Matrix<double, 2, 5> dF;
    dF.row(0) = c * dR_dq - R * sn * dth;
    dF.row(1) = sn * dR_dq + R * c * dth;
    Eigen::Matrix<double, 3, 2> Jt;
    for (int i = 0; i < 3; ++i) {
      Jt(i, 0) = Jv[0][static_cast<std::size_t>(i)];
      Jt(i, 1) = Jv[1][static_cast<std::size_t>(i)];
    }
    Qs_.head(3) = Jt * Eigen::Vector2d(fold.fx_N, fold.fy_N);
    Qs_[2] += fold.moment_N_m;
    P_.block<3, 1>(0, 0) = Jt * Eigen::Vector2d(c, sn);
    P_(2, 1) = 1.0;
    if (strength_ != 0.0) Jpp_.topRows(3).noalias() += strength_ * (Jt * dF);
  }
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
  Eigen::Matrix<double, 5, 5> A = Jpp_;
  if (strength_ != 0.0) {
    // The posture-beam block s P Wᵀ, and the posture block of the Schur complement
    // Jpp − s P (Zᵀ Jbq), Z = Jbb⁻¹ W.
    const int nb = beam_.unknowns();
    W_.setZero(nb, 2);
    Eigen::VectorXd g;
    beam_.posterior_reaction_gradient(u, g);
    W_.col(0) = g;
    W_(nb - 1, 1) = -settings_.beam.K_p_N_m_per_rad;
    if (beam_ok) {
      ldlt_.solve(W_, Z_);
      A.noalias() -= strength_ * P_ * (Z_.transpose() * Jbq_);
    }
  }
  lin_ok_ = true;  // every block is assembled (jacobian() works even if a factorisation failed)
  lu_.compute(A);
  const bool posture_ok = lu_.rcond() > 1e-14;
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
  Eigen::Matrix<double, 5, Eigen::Dynamic> bp = B.topRows(5);
  if (lin_strength_ != 0.0) bp.noalias() -= lin_strength_ * P_ * (Z_.transpose() * B.bottomRows(nb));
  const Eigen::Matrix<double, 5, Eigen::Dynamic> yp = lu_.solve(bp);
  Y.topRows(5) = yp;
  rhs2_ = B.bottomRows(nb);
  for (Eigen::Index j = 0; j < B.cols(); ++j)  // (a GEMM call costs more than it saves here)
    for (int k = 0; k < 5; ++k) rhs2_.col(j) -= yp(k, j) * Jbq_.col(k);
  ldlt_.solve(rhs2_, yb2_);
  Y.bottomRows(nb) = yb2_;
}

bool CoupledProblem::jacobian(Eigen::SparseMatrix<double>& J) {
  if (!lin_ok_) return false;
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
  if (lin_strength_ != 0.0) {  // s P Wᵀ: nonzero in the last element's columns only
    const int m = std::min(6, nb);
    const Eigen::MatrixXd PW = lin_strength_ * P_ * W_.bottomRows(m).transpose();
    for (int i = 0; i < 5; ++i)
      for (int j = 0; j < m; ++j)
        if (PW(i, j) != 0.0) t.emplace_back(i, 5 + nb - m + j, PW(i, j));
  }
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

const BeamSolution& CoupledProblem::cached_shape(const Eigen::VectorXd& x, double lambda, SectionProperties* section) {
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

BeamSolution CoupledProblem::shape(const Eigen::VectorXd& x, double lambda, SectionProperties* section) {
  return cached_shape(x, lambda, section);
}

Pattern CoupledProblem::pattern(const Eigen::VectorXd& x, double lambda) { return cached_shape(x, lambda, nullptr).pattern; }

double CoupledProblem::contact_length_m(const Eigen::VectorXd& x, double lambda) {
  return cached_shape(x, lambda, nullptr).contact.contact_length_m;
}

BeamSolution CoupledProblem::take_shape(const Eigen::VectorXd& x, double lambda, SectionProperties* section) {
  cached_shape(x, lambda, section);
  shape_lambda_ = NAN;  // the cache is moved out
  return std::move(shape_cache_);
}

}  // namespace vfbeam
