#include "coupled_local_fit.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include <ceres/ceres.h>

#include "cost_below.hpp"

namespace vfbeam::fit_detail {

namespace {

/// GlottisMisfit as a Ceres cost function of one parameter block t, with the bounds built in:
/// a_j = lo_j + (hi_j − lo_j) sin² t_j, so that every t is feasible. (With Ceres' own bounds,
/// SetParameterLower/UpperBound, its projected steps stalled on an active bound: starts ended
/// "converged" with gradients of 10²–10³ in the interior activations.)
class MisfitCost final : public ceres::CostFunction {
public:
  /// `held` ≥ 0: that column stays at `held_value` whatever its t.
  /// `transformed` false: t is a itself (for a run with Ceres' own bounds).
  MisfitCost(GlottisMisfit& m, std::vector<double> lo, std::vector<double> hi, bool transformed, int held = -1,
             double held_value = 0)
      : m_(m), lo_(std::move(lo)), hi_(std::move(hi)), transformed_(transformed), held_(held), held_value_(held_value) {
    set_num_residuals(m.residuals());
    mutable_parameter_block_sizes()->push_back(m.parameters());
  }
  /// The activations of t, and back (t ∈ [0, π/2]).
  void to_activations(const double* t, std::vector<double>& a) const {
    a.resize(lo_.size());
    for (std::size_t j = 0; j < lo_.size(); ++j) {
      if (!transformed_) {
        a[j] = t[j];
        continue;
      }
      const double sn = std::sin(t[j]);
      a[j] = std::clamp(lo_[j] + (hi_[j] - lo_[j]) * sn * sn, lo_[j], hi_[j]);
    }
    if (held_ >= 0) a[static_cast<std::size_t>(held_)] = held_value_;
  }
  std::vector<double> to_parameters(const std::vector<double>& a) const {
    if (!transformed_) return a;
    std::vector<double> t(a.size());
    for (std::size_t j = 0; j < a.size(); ++j)
      t[j] = std::asin(std::sqrt(std::clamp((a[j] - lo_[j]) / (hi_[j] - lo_[j]), 0.0, 1.0)));
    return t;
  }
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const bool want_j = jacobians != nullptr && jacobians[0] != nullptr;
    to_activations(parameters[0], a_);
    if (!m_.evaluate(a_.data(), r_, want_j ? &J_ : nullptr)) return false;
    std::copy(r_.data(), r_.data() + r_.size(), residuals);
    if (want_j) {
      const int k = m_.parameters();
      for (int j = 0; j < k; ++j) {
        const auto ju = static_cast<std::size_t>(j);
        const double da_dt = transformed_ ? (hi_[ju] - lo_[ju]) * std::sin(2.0 * parameters[0][j]) : 1.0;
        for (Eigen::Index i = 0; i < J_.rows(); ++i) jacobians[0][i * k + j] = J_(i, j) * da_dt;  // row-major
      }
    }
    return true;
  }

private:
  GlottisMisfit& m_;
  std::vector<double> lo_, hi_;
  bool transformed_;
  int held_;
  double held_value_;
  mutable std::vector<double> a_;
  mutable Eigen::VectorXd r_;
  mutable Eigen::MatrixXd J_;
};

/// One Ceres run from p: in t with the bounds built in (`transformed`), or in a with Ceres'
/// own bounds; with `held` ≥ 0 that column stays at its value in p.
LocalSolution run_ceres(GlottisMisfit& misfit, const std::vector<double>& p, const FitOptions& o, int held,
                        bool transformed, double stop_at) {
  const std::vector<Muscle>& free = misfit.free_muscles();
  std::vector<double> lo, hi;
  for (Muscle m : free) {
    lo.push_back(o.lower[m]);
    hi.push_back(o.upper[m]);
  }
  MisfitCost cost(misfit, lo, hi, transformed, held, held >= 0 ? p[static_cast<std::size_t>(held)] : 0.0);
  std::vector<double> t = cost.to_parameters(p);
  ceres::Problem::Options po;
  po.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  po.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  problem.AddResidualBlock(&cost, nullptr, t.data());
  std::optional<ceres::SubsetManifold> hold;
  if (held >= 0) {
    hold.emplace(static_cast<int>(free.size()), std::vector<int>{held});
    problem.SetManifold(t.data(), &*hold);
  }
  if (!transformed)
    for (std::size_t j = 0; j < free.size(); ++j) {
      if (static_cast<int>(j) == held) continue;
      problem.SetParameterLowerBound(t.data(), static_cast<int>(j), lo[j]);
      problem.SetParameterUpperBound(t.data(), static_cast<int>(j), hi[j]);
    }
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  // Unscaled damping keeps the steps in the row space of the Jacobian: no motion along the
  // undetermined directions, where the curved valley of equal cost would refuse them.
  so.jacobi_scaling = false;
  so.max_num_iterations = o.max_iterations;
  // A profile point needs its cost to ~1e-6 of the threshold only.
  so.function_tolerance = held >= 0 ? 1e-8 : 1e-10;
  so.gradient_tolerance = 1e-12;
  so.parameter_tolerance = 1e-14;  // the valleys of unidentified combinations are long: stop on the cost
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  so.num_threads = 1;
  CostBelow below(stop_at);
  if (std::isfinite(stop_at)) so.callbacks.push_back(&below);
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  LocalSolution s;
  cost.to_activations(t.data(), s.p);
  s.cost = summary.IsSolutionUsable() ? summary.final_cost : std::numeric_limits<double>::infinity();
  s.converged = summary.termination_type == ceres::CONVERGENCE && summary.IsSolutionUsable();
  s.message = summary.message;
  s.iterations = static_cast<int>(summary.iterations.size());
  return s;
}

}  // namespace

/// A local fit from p; with `held` ≥ 0 that column stays at its value in p (a profile). First in
/// t (bounds built in), which moves freely along active bounds but approaches a minimum on a
/// bound only linearly (da/dt vanishes there); then polished with Ceres' own bounds from there.
LocalSolution local_fit(GlottisMisfit& misfit, std::vector<double> p, const FitOptions& o, int held, double stop_at) {
  if (held >= 0 && misfit.free_muscles().size() == 1) {  // nothing left to fit
    LocalSolution s;
    s.p = p;
    Eigen::VectorXd r;
    s.converged = misfit.evaluate(p.data(), r, nullptr);
    s.cost = s.converged ? 0.5 * r.squaredNorm() : std::numeric_limits<double>::infinity();
    return s;
  }
  LocalSolution first = run_ceres(misfit, p, o, held, true, stop_at);
  LocalSolution s = first;
  if (std::isfinite(first.cost) && !(first.cost <= stop_at)) {
    LocalSolution polished = run_ceres(misfit, first.p, o, held, false, stop_at);
    // The polished point is the answer when it is better and as certain: a polishing run that
    // hit its iteration cap does not replace a first run that converged. What is reported
    // (the flag, the message) is the kept run's own.
    if (polished.cost <= first.cost && (polished.converged || !first.converged)) {
      polished.iterations += first.iterations;
      s = std::move(polished);
    } else {
      s.iterations += polished.iterations;
    }
  }
  if (s.converged && held < 0) {
    Eigen::VectorXd r;
    if (misfit.evaluate(s.p.data(), r, nullptr)) s.r = r.head(misfit.data_residuals());
  }
  return s;
}

/// The 95 % profile-likelihood interval's end of column j on one side (+1 upper, −1 lower):
/// the farthest value of p_j toward its bound at which the least cost over the other
/// activations stays within `threshold` (cost_best + ½ χ²₁(0.95)), by bisection on the profile
/// (each point a local fit with p_j held, warm-started from the nearest point inside).
double profile_end(GlottisMisfit& misfit, const LocalSolution& best, int j, int side, double threshold,
                   const FitOptions& o, int bisections) {
  const Muscle m = misfit.free_muscles()[static_cast<std::size_t>(j)];
  const double bound = side > 0 ? o.upper[m] : o.lower[m];
  const auto ju = static_cast<std::size_t>(j);
  double in = best.p[ju], out = bound, c_in = best.cost, c_out = 0;
  if (std::abs(bound - in) < 1e-9) return bound;
  std::vector<double> inside = best.p;
  auto profile = [&](double v) {
    std::vector<double> start = inside;
    start[ju] = v;
    return local_fit(misfit, start, o, j);
  };
  const LocalSolution at_bound = profile(bound);
  if (at_bound.cost <= threshold) return bound;
  c_out = at_bound.cost;
  for (int it = 0; it < bisections; ++it) {
    const double mid = 0.5 * (in + out);
    const LocalSolution l = profile(mid);
    if (l.cost <= threshold) {
      in = mid;
      c_in = l.cost;
      inside = l.p;
    } else {
      out = mid;
      c_out = l.cost;
    }
  }
  // The bound once more, from the nearest point inside (the refit from the best point may have
  // stopped in a worse local minimum there).
  if (inside != best.p && profile(bound).cost <= threshold) return bound;
  if (!std::isfinite(c_out) || !(c_out > c_in)) return in;
  return in + (out - in) * std::clamp((threshold - c_in) / (c_out - c_in), 0.0, 1.0);
}

}  // namespace vfbeam::fit_detail
