#include "vfbeam/solvers/posture/posture_static_solver.hpp"
#include "vfbeam/solvers/base/stopwatch.hpp"

#include <chrono>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <unsupported/Eigen/AutoDiff>

#include "vfbeam/core/invalid_input.hpp"
#include "vfbeam/solvers/posture/posture_relaxation.hpp"

namespace vfbeam {
namespace {

using Vec5 = Eigen::Matrix<double, 5, 1>;
using Mat5 = Eigen::Matrix<double, 5, 5>;
using AD = Eigen::AutoDiffScalar<Vec5>;

JointState<double> from_vec(const Vec5& v) { return {v[0], v[1], v[2], v[3], v[4]}; }
Vec5 to_vec(const JointState<double>& q) {
  Vec5 v;
  v << q.xi_a, q.psi_a, q.theta_a, q.eps_t, q.eps_r;
  return v;
}

Vec5 residual(const PostureModel& m, const Vec5& q, const Activations& a) {
  const auto r = m.static_residual(from_vec(q), a);
  return Vec5(r.data());
}

/// q with each component seeded as an independent variable.
JointState<AD> seeded(const JointState<double>& q) {
  return {AD(q.xi_a, 5, 0), AD(q.psi_a, 5, 1), AD(q.theta_a, 5, 2), AD(q.eps_t, 5, 3), AD(q.eps_r, 5, 4)};
}

}  // namespace

void PostureStaticOptions::validate() const {
  require_greater("force_tol_N", force_tol_N, 0.0);
  if (max_iterations < 1) throw InvalidInput("max_iterations", std::to_string(max_iterations), "[1, inf)");
  if (max_line_search_steps < 0)
    throw InvalidInput("max_line_search_steps", std::to_string(max_line_search_steps), "[0, inf)");
  require_greater("max_step_rad", max_step_rad, 0.0);
  require_greater("max_step_m", max_step_m, 0.0);
  require_greater("max_step_strain", max_step_strain, 0.0);
}

Eigen::Matrix<double, 5, 1> posture_residual_scale(const PostureParameters& p) {
  Vec5 d;
  d << 1.0, 1.0, 1.0 / p.R_caj_m(), 1.0 / p.h_ta_m, 1.0;
  return d;
}

double posture_residual_norm(const PostureModel& model, const JointState<double>& q, const Activations& a) {
  const Vec5 D = posture_residual_scale(model.params());
  return D.cwiseProduct(residual(model, to_vec(q), a)).cwiseAbs().maxCoeff();
}

void posture_residual_jacobian(const PostureModel& model, const JointState<double>& q,
                               const Activations& a, Vec5& r, Mat5& J) {
  const JointState<AD> qa = seeded(q);
  const auto ra = model.static_residual(qa, a);  // with the vocal-process load and its ∂Q/∂θ_a
  for (int i = 0; i < 5; ++i) {
    r[i] = ra[i].value();
    J.row(i) = ra[i].derivatives().transpose();
  }
}

void posture_drive_gradients(const PostureModel& model, const JointState<double>& q,
                             Eigen::Matrix<double, 1, 5>& d_strain, Eigen::Matrix<double, 1, 5>& d_theta_g) {
  const JointState<AD> qa = seeded(q);
  d_strain = posture::vf_strain(model.params(), qa).derivatives().transpose();
  d_theta_g = posture::glottal_half_angle(model.params(), qa).derivatives().transpose();
}

PostureStaticResult solve_posture_static(const PostureModel& model, const Activations& a,
                                         const PostureStaticOptions& o, const JointState<double>* q0) {
  o.validate();
  a.validate();
  const auto t0 = std::chrono::steady_clock::now();
  PostureStaticResult res;
  const Vec5 D = posture_residual_scale(model.params());
  Vec5 q = q0 ? to_vec(*q0) : Vec5::Zero();
  Vec5 r;
  Mat5 J;
  posture_residual_jacobian(model, from_vec(q), a, r, J);
  ++res.residual_evaluations;
  auto merit = [&](const Vec5& rr) { return 0.5 * D.cwiseProduct(rr).squaredNorm(); };
  double phi = merit(r);
  double lm = 0.0;  // Levenberg–Marquardt damping, used only when Newton fails to descend
  int stalled = 0;
  auto budget_left = [&] { return o.max_stalled_steps < 0 || stalled < o.max_stalled_steps; };
  res.status = SolverStatus::max_iterations;
  for (int it = 0;; ++it) {
    const double rn = D.cwiseProduct(r).cwiseAbs().maxCoeff();
    res.residual_norm_N = rn;
    if (!std::isfinite(rn) || !q.allFinite()) { res.status = SolverStatus::non_finite; break; }
    if (rn <= o.force_tol_N) { res.status = SolverStatus::converged; break; }
    if (it >= o.max_iterations) break;
    if (!budget_left()) {
      res.status = SolverStatus::line_search_failed;
      break;
    }
    // Scaled Newton (or LM) step: (DJ)ᵀ(DJ) + λ diag for LM, plain LU otherwise.
    const Mat5 DJ = D.asDiagonal() * J;
    Vec5 dq;
    Eigen::PartialPivLU<Mat5> lu(DJ);
    const double rcond = lu.rcond();
    if (lm == 0.0 && rcond > 1e-14) {
      dq = lu.solve(-D.cwiseProduct(r));
    } else {
      Mat5 N = DJ.transpose() * DJ;
      const double lam = std::max(lm, 1e-12) * N.diagonal().maxCoeff();
      N.diagonal().array() += lam;
      dq = N.ldlt().solve(-DJ.transpose() * D.cwiseProduct(r));
    }
    // Step limits (safeguard against wild first steps).
    double scale = 1.0;
    const double lim[5] = {o.max_step_m, o.max_step_m, o.max_step_rad, o.max_step_strain, o.max_step_strain};
    for (int i = 0; i < 5; ++i) scale = std::min(scale, lim[i] / std::max(std::abs(dq[i]), 1e-300));
    dq *= scale;
    double alpha = 1.0;
    bool accepted = false;
    Vec5 qt, rt;
    for (int ls = 0; ls <= o.max_line_search_steps; ++ls) {
      qt = q + alpha * dq;
      rt = residual(model, qt, a);
      ++res.residual_evaluations;
      if (merit(rt) <= (1.0 - 1e-4 * alpha) * phi) {
        accepted = true;
        if (ls >= kStallHalvings) ++stalled;
        break;
      }
      alpha *= 0.5;
    }
    if (!accepted) {
      ++stalled;
      if (lm < 1e6) { lm = lm == 0.0 ? 1e-6 : lm * 10.0; continue; }  // safeguard: damp more
      res.status = SolverStatus::line_search_failed;
      break;
    }
    lm = lm > 0.0 ? lm * 0.1 : 0.0;
    if (lm < 1e-9) lm = 0.0;
    q = qt;
    ++res.iterations;
    posture_residual_jacobian(model, from_vec(q), a, r, J);
    ++res.residual_evaluations;
    phi = merit(r);
  }
  res.q = from_vec(q);
  res.outputs = model.outputs(res.q);
  res.seconds = seconds_since(t0);
  switch (res.status) {
    case SolverStatus::converged: res.message = "force and moment balance satisfied"; break;
    case SolverStatus::max_iterations: res.message = "Newton iteration limit reached"; break;
    case SolverStatus::line_search_failed:
      res.message = !budget_left() ? "the line search stalled " + std::to_string(stalled) + " times (max_stalled_steps)"
                                       : "no step reduced the residual";
      break;
    case SolverStatus::non_finite: res.message = "non-finite iterate"; break;
    default: res.message = to_string(res.status); break;
  }
  return res;
}

PostureStaticResult solve_posture_equilibrium(const PostureModel& model, const Activations& a,
                                              const PostureStaticOptions& options,
                                              const JointState<double>* q0) {
  PostureStaticResult r = solve_posture_static(model, a, options, q0);
  if (succeeded(r.status)) return r;
  const PostureRelaxationResult rel = relax_posture(model, a);
  PostureStaticResult polished = solve_posture_static(model, a, options, &rel.q);
  polished.relaxations = 1;
  if (succeeded(polished.status)) {
    polished.message += " (Newton from rest failed: " + r.message + "; started from the relaxed state)";
    polished.seconds += r.seconds + rel.seconds;
    polished.warnings.push_back("the posture Newton from rest failed (" + r.message +
                                "); the equilibrium was found by the slower path, from the odeint relaxation");
    return polished;
  }
  // The dynamics settled, but no root of the balance exists nearby: a steady state on the
  // collision switch, where the reaction (and the original collision-angle search) jumps.
  const double xi02 = rel.outputs.xi02;
  if (succeeded(rel.status) && model.options().collision && std::abs(xi02) < 1e-5) {
    PostureStaticResult s;
    s.status = SolverStatus::sliding_equilibrium;
    s.message = "steady state of the dynamics on the collision switch (xi02 = " + format_value(xi02) +
                " m): the joint balance jumps there and has no root; residual reported";
    s.q = rel.q;
    s.outputs = rel.outputs;
    s.iterations = r.iterations;
    s.relaxations = 1;
    s.residual_norm_N = posture_residual_norm(model, rel.q, a);
    s.seconds = r.seconds + rel.seconds + polished.seconds;
    s.warnings.push_back("the posture Newton from rest failed (" + r.message +
                         "); the steady state was found by the slower path, the odeint relaxation");
    return s;
  }
  r.relaxations = 1;
  return r;
}

}  // namespace vfbeam
