#include "vfbeam/solvers/beam/beam_solver.hpp"
#include "vfbeam/solvers/base/stopwatch.hpp"

#include <algorithm>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "vfbeam/core/invalid_input.hpp"

namespace vfbeam {
namespace {

using Clock = std::chrono::steady_clock;
/// The largest row sum of |K| [N/m, N, N·m]: a bound on |xᵀ K x| / ‖x‖² for any x.
double max_abs_row_sum(const Eigen::SparseMatrix<double>& K) {
  Eigen::VectorXd s = Eigen::VectorXd::Zero(K.rows());
  for (int j = 0; j < K.outerSize(); ++j)
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, j); it; ++it) s[it.row()] += std::abs(it.value());
  return s.size() > 0 ? s.maxCoeff() : 0.0;
}

/// An upper bound of the size of Π's terms at x (HermiteBeam::energy's magnitude), from
/// Π(x) = ½ xᵀKx − Fᵀx + C(x) and the bound ρ = max_abs_row_sum(K): the magnitude
/// ½|x|ᵀ|K||x| + |F|ᵀ|x| + C is at most ρ‖x‖² + 2|F|ᵀ|x| + Π(x), doubled against round-off [J].
double energy_magnitude_bound(const HermiteBeam& beam, const Eigen::VectorXd& x, double pi, double rho) {
  return 2.0 * (rho * x.squaredNorm() + 2.0 * beam.load().cwiseAbs().dot(x.cwiseAbs()) + std::abs(pi));
}

}  // namespace

void BeamSolverOptions::validate() const {
  require_in_closed("relative_residual_tol", relative_residual_tol, 1e-16, 1e-2);
  if (max_newton_iterations < 1 || max_newton_iterations > 100000)
    throw InvalidInput("max_newton_iterations", std::to_string(max_newton_iterations), "[1, 100000]");
  if (max_line_search_steps < 0 || max_line_search_steps > 200)
    throw InvalidInput("max_line_search_steps", std::to_string(max_line_search_steps), "[0, 200]");
  require_in_closed("armijo_c", armijo_c, 0.0, 0.5);
  require_in_closed("precision_limited_accuracy", precision_limited_accuracy, 0.0, 1e-2);
}

std::string BeamSolverResult::brief_report() const {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s after %d Newton iterations, |R| = %.3e (ref %.3e), %.3f ms",
                to_string(status), newton_iterations, residual_norm, residual_reference,
                1e3 * total_seconds);
  return buf;
}

BeamSolver::BeamSolver(BeamSolverOptions options) : options_(options) { options_.validate(); }

double BeamSolver::scaled_norm(const HermiteBeam& beam, const Eigen::VectorXd& r) {
  // The force rows are those of HermiteBeam::is_deflection_unknown, the odd rows but the last
  // (strided sums here; the test checks the two agree).
  const double h = beam.element_size_m();
  const Eigen::Index n = r.size();
  if (n < 2) return r.norm();
  const Eigen::Index n_odd = (n - 1) / 2;  // odd indices 1, 3, …, below n − 1
  const Eigen::Index n_even = (n + 1) / 2;
  const double forces = Eigen::Map<const Eigen::VectorXd, 0, Eigen::InnerStride<2>>(r.data() + 1, n_odd).squaredNorm();
  const double moments = Eigen::Map<const Eigen::VectorXd, 0, Eigen::InnerStride<2>>(r.data(), n_even).squaredNorm();
  const double last = (n % 2 == 0) ? r[n - 1] * r[n - 1] : 0.0;  // n is even: n − 1 is odd
  return std::sqrt(h * h * forces + moments + last);
}

double BeamSolver::residual_floor(const HermiteBeam& beam, const Eigen::VectorXd& u) {
  // eps times the size of the terms that cancel in R = K u − F + f_c: |K||u| + |F| + |f_c|,
  // in the scaled norm.
  const Eigen::SparseMatrix<double>& K = beam.stiffness();
  Eigen::VectorXd s = Eigen::VectorXd::Zero(u.size());
  for (int j = 0; j < K.outerSize(); ++j)
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, j); it; ++it) s[it.row()] += std::abs(it.value() * u[it.col()]);
  Eigen::VectorXd fc(u.size());
  beam.contact_force(u, fc);
  s += beam.load().cwiseAbs() + fc.cwiseAbs();
  return std::numeric_limits<double>::epsilon() * scaled_norm(beam, s);
}

double BeamSolver::residual_floor_bound(const HermiteBeam& beam, const Eigen::VectorXd& u, double residual_norm) {
  return std::numeric_limits<double>::epsilon() *
         (2.0 * beam.stiffness_magnitude_bound(u) + 2.0 * scaled_norm(beam, beam.load()) + residual_norm);
}

double BeamSolver::max_abs_deflection(const HermiteBeam& beam, const Eigen::VectorXd& v) {
  double m = 0.0;
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (beam.is_deflection_unknown(static_cast<int>(i))) m = std::max(m, std::abs(v[i]));
  return m;
}

double BeamSolver::deflection_scale(const HermiteBeam& beam, const Eigen::VectorXd& u) {
  return std::max(beam.length_m() * std::abs(beam.tan_theta_g()), max_abs_deflection(beam, u));
}

BeamSolverResult BeamSolver::solve(const HermiteBeam& beam, const Eigen::VectorXd& u0) {
  const auto t_start = Clock::now();
  BeamSolverResult res;
  const int n = beam.unknowns();
  if (u0.size() != 0 && u0.size() != n)
    throw InvalidInput("u0", std::to_string(u0.size()) + " values",
                       "empty or " + std::to_string(n) + " (the beam's free unknowns)");
  Eigen::VectorXd u = u0.size() == n ? u0 : Eigen::VectorXd::Zero(n);
  if (!u.allFinite()) u.setZero();

  const Eigen::SparseMatrix<double>& K = beam.stiffness();
  const auto* outer = K.outerIndexPtr();
  const auto* inner = K.innerIndexPtr();
  const bool same_pattern =
      static_cast<Eigen::Index>(analysed_outer_.size()) == K.outerSize() + 1 &&
      static_cast<Eigen::Index>(analysed_inner_.size()) == K.nonZeros() &&
      std::equal(analysed_outer_.begin(), analysed_outer_.end(), outer) &&
      std::equal(analysed_inner_.begin(), analysed_inner_.end(), inner);
  if (!same_pattern) {
    J_ = K;
    ldlt_.analyze(J_);
    analysed_outer_.assign(outer, outer + K.outerSize() + 1);
    analysed_inner_.assign(inner, inner + K.nonZeros());
  }

  Eigen::VectorXd r(n), du(n), trial(n), r_trial(n);
  auto t = Clock::now();
  double pi = beam.energy_and_residual(u, r);
  res.assembly_seconds += seconds_since(t);
  res.initial_energy_J = pi;
  ++res.energy_evaluations;
  const double ref = std::max(BeamSolver::scaled_norm(beam, beam.load()),
                              std::numeric_limits<double>::min());
  res.residual_reference = ref;
  const double tol = options_.relative_residual_tol * ref;
  const double eps = std::numeric_limits<double>::epsilon();

  // At the floor: precision_limited when the last Newton correction left the contact set
  // settled and is within the promised accuracy of the deflection scale,
  // precision_insufficient otherwise.
  bool correction_settled = false;
  auto at_floor = [&](const Eigen::VectorXd& x) {
    res.accuracy_bound_m = options_.precision_limited_accuracy * deflection_scale(beam, x);
    return correction_settled && res.last_correction_m <= res.accuracy_bound_m ? SolverStatus::precision_limited
                                                                               : SolverStatus::precision_insufficient;
  };

  double rnorm = BeamSolver::scaled_norm(beam, r);
  bool stagnated = false;
  bool have_jacobian = false;  // J_ already holds J(u)
  int in_contact = 0;
  double k_row_sum = -1.0;  // max_abs_row_sum(K), when first needed
  res.status = SolverStatus::max_iterations;
  for (int it = 0;; ++it) {
    if (!std::isfinite(rnorm) || !u.allFinite()) { res.status = SolverStatus::non_finite; break; }
    if (rnorm <= tol) { res.status = SolverStatus::converged; break; }
    // Below the round-off floor the residual cannot be trusted to fall further: stop there,
    // but only once Newton has stagnated (the last step no longer halved the residual or
    // hardly moved u), so an unconverged contact set is never reported as a solution.
    if (stagnated) {  // only when Newton stopped making progress: the floor costs a pass
      const double floor = residual_floor(beam, u);
      res.residual_floor = floor;
      // A correction above the promised accuracy means Newton is still moving (a contact set
      // that changes under the floor): iterate on.
      if (rnorm <= floor && at_floor(u) == SolverStatus::precision_limited) {
        res.status = SolverStatus::precision_limited;
        break;
      }
    }
    if (it >= options_.max_newton_iterations) {
      res.residual_floor = residual_floor(beam, u);
      res.status = rnorm <= res.residual_floor ? at_floor(u) : SolverStatus::max_iterations;
      break;
    }

    t = Clock::now();
    if (!have_jacobian) in_contact = beam.jacobian(u, J_);  // else assembled with the last residual
    have_jacobian = false;
    res.assembly_seconds += seconds_since(t);
    t = Clock::now();
    const bool ok = ldlt_.factorize(J_);
    res.factorization_seconds += seconds_since(t);
    ++res.factorizations;
    if (!ok) { res.status = SolverStatus::linear_solver_failed; break; }
    t = Clock::now();
    du = ldlt_.solve(-r);
    res.solve_seconds += seconds_since(t);
    if (!du.allFinite()) { res.status = SolverStatus::linear_solver_failed; break; }
    // The undamped Newton correction of the deflections: at the floor, their noise.
    res.last_correction_m = max_abs_deflection(beam, du);

    // Line search on Π along du. φ(α) = Π(u + α du) is convex and C¹ with φ'(α) = R·du, so
    // when the full step fails the Armijo test and φ'(1) > 0, the minimiser is bracketed in
    // (0, 1) and located by Illinois regula falsi on φ' (a contact set that the linear step
    // overshoots is then found in a few steps); plain halving is the fallback. The regula
    // falsi runs on the restriction of Π to the ray (EnergyRay: φ and φ' without residual
    // assemblies) until a step passes the test, and that step is then evaluated in full.
    const double slope = r.dot(du);  // φ'(0) < 0 since J is SPD
    double alpha = 1.0;
    bool accepted = false;
    double pi_trial = pi, pi_noise = 0.0;
    double lo = 0.0, flo = slope, hi = 1.0, fhi = 0.0;
    int contact_trial = 0;   // elements in contact after the full step
    int contact_damped = 0;  // the same after the step from the ray
    bool trial_jacobian = false;  // J_trial_ holds J(trial)
    int side = 0;
    bool bracketed = false;
    // The bracket (lo, hi) after a step to alpha with φ'(alpha) = dphi, and the next step.
    auto illinois_update = [&](double a, double dphi) {
      if (dphi > 0.0) { hi = a; fhi = dphi; if (side == 1) flo *= 0.5; side = 1; }
      else { lo = a; flo = dphi; if (side == -1) fhi *= 0.5; side = -1; }
    };
    auto illinois_next = [&] {
      const double a = lo - flo * (hi - lo) / (fhi - flo);
      return (a > lo && a < hi) ? a : 0.5 * (lo + hi);
    };
    // The test of a step inside the bracket: sufficient decrease and |φ'| down by 10.
    auto bracketed_step_passes = [&](double a, double phi, double dphi) {
      return phi <= pi + options_.armijo_c * a * slope && std::abs(dphi) <= 0.1 * std::abs(slope);
    };
    for (int ls = 0; ls <= options_.max_line_search_steps; ++ls) {
      trial = u + alpha * du;
      t = Clock::now();
      // The full step is usually accepted, and so is the step the regula falsi found on the
      // ray: assemble their Jacobians in the same pass.
      const bool from_ray = ls == 1 && bracketed;
      if (ls == 0) pi_trial = beam.energy_residual_jacobian(trial, r_trial, J_trial_, contact_trial);
      else if (from_ray) pi_trial = beam.energy_residual_jacobian(trial, r_trial, J_trial_, contact_damped);
      else pi_trial = beam.energy_and_residual(trial, r_trial);
      trial_jacobian = ls == 0 || from_ray;
      ++res.energy_evaluations;
      res.assembly_seconds += seconds_since(t);
      const double dphi = r_trial.dot(du);
      const bool armijo = pi_trial <= pi + options_.armijo_c * alpha * slope;
      if (armijo && (ls == 0 || !bracketed || bracketed_step_passes(alpha, pi_trial, dphi))) {
        accepted = true;
      } else if (!armijo) {
        // Near the solution Π changes by less than its own round-off; then a step that
        // lowers the residual is accepted (Π is flat to working precision there). The exact
        // size of Π's terms costs a pass: it is computed only when a cheap bound of it does
        // not already rule the step out.
        if (BeamSolver::scaled_norm(beam, r_trial) < rnorm) {
          if (k_row_sum < 0.0) k_row_sum = max_abs_row_sum(beam.stiffness());
          if (std::abs(pi_trial - pi) <= 64.0 * eps * energy_magnitude_bound(beam, trial, pi_trial, k_row_sum)) {
            double magnitude = 0.0;
            beam.energy(trial, &magnitude);
            pi_noise = 64.0 * eps * magnitude;
            if (std::abs(pi_trial - pi) <= pi_noise) accepted = true;
          }
        }
      }
      if (accepted) break;
      if (ls == 0 && dphi > 0.0) { bracketed = true; fhi = dphi; }
      if (bracketed) {
        if (ls > 0) illinois_update(alpha, dphi);
        alpha = illinois_next();
        if (ls == 0) {
          t = Clock::now();
          ray_.set(beam, u, du, pi, slope);
          for (int k = 0; k < options_.max_line_search_steps; ++k) {
            const EnergyRay::Point p = ray_(alpha);
            ++res.ray_evaluations;
            if (bracketed_step_passes(alpha, p.phi, p.dphi)) break;
            illinois_update(alpha, p.dphi);
            alpha = illinois_next();
          }
          res.assembly_seconds += seconds_since(t);
        }
      } else {
        alpha *= 0.5;
      }
    }
    // The contact set is settled when the full Newton step changes it by at most one element.
    correction_settled = std::abs(contact_trial - in_contact) <= 1;
    if (!accepted) {
      res.residual_floor = residual_floor(beam, u);
      res.status = (rnorm <= res.residual_floor) ? at_floor(u) : SolverStatus::line_search_failed;
      break;
    }
    const double step_rel = alpha * du.norm() / std::max(u.norm(), 1e-300);
    u.swap(trial);
    r.swap(r_trial);
    const int contact_at_linearisation = in_contact;
    if (trial_jacobian) {
      J_.swap(J_trial_);
      in_contact = alpha == 1.0 ? contact_trial : contact_damped;
      have_jacobian = true;
    }
    pi = pi_trial;
    const double rnorm_new = BeamSolver::scaled_norm(beam, r);
    // A contact set still on the move is progress the residual may no longer show (near the
    // floor of a fine mesh): only a settled set (full step, the same number of elements in
    // contact before and after, up to one) can stagnate.
    const bool settled = alpha == 1.0 && std::abs(contact_trial - contact_at_linearisation) <= 1;
    stagnated = (settled && rnorm_new > 0.5 * rnorm) || step_rel <= 1e-12;
    rnorm = rnorm_new;
    ++res.newton_iterations;
    res.history.push_back({res.newton_iterations, rnorm, pi, pi_noise, alpha, contact_at_linearisation});
  }
  res.residual_norm = rnorm;
  res.u = std::move(u);
  res.total_seconds = seconds_since(t_start);
  switch (res.status) {
    case SolverStatus::converged: res.message = "residual below tolerance"; break;
    case SolverStatus::precision_limited:
      res.message = "residual reached the double-precision floor of this mesh (" +
                    format_value(res.residual_floor) + " N*m) above the requested tolerance (" +
                    format_value(tol) + " N*m); the last correction moved the deflection by " +
                    format_value(res.last_correction_m) + " m, within the promised " +
                    format_value(res.accuracy_bound_m) + " m";
      break;
    case SolverStatus::precision_insufficient:
      res.message = "residual reached the double-precision floor of this mesh (" +
                    format_value(res.residual_floor) + " N*m), but the last correction moved the deflection by " +
                    format_value(res.last_correction_m) + " m, more than the promised " +
                    format_value(res.accuracy_bound_m) + " m: use fewer elements";
      break;
    case SolverStatus::max_iterations: res.message = "Newton iteration limit reached"; break;
    case SolverStatus::line_search_failed: res.message = "line search found no decrease"; break;
    case SolverStatus::linear_solver_failed: res.message = "CHOLMOD factorisation failed"; break;
    case SolverStatus::non_finite: res.message = "non-finite iterate"; break;
    case SolverStatus::time_limit:
    case SolverStatus::sliding_equilibrium:
    case SolverStatus::interrupted:
    case SolverStatus::homotopy_failed: res.message = to_string(res.status); break;
  }
  return res;
}

}  // namespace vfbeam
