#pragma once
/// \file coupled_local_fit.hpp
/// (private to solvers/inverse) A local fit of the free activations on coupled point solves
/// (Ceres, docs/inverse.md §5), optionally with one activation held (a profile point), and the
/// 95 % profile-likelihood interval's end by bisection on such fits (§7).
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "vfbeam/solvers/inverse/glottis_fit.hpp"

namespace vfbeam::fit_detail {

struct LocalSolution {
  std::vector<double> p;
  double cost = std::numeric_limits<double>::infinity();
  bool converged = false;
  int iterations = 0;
  std::string message;
  Eigen::VectorXd r;  // the data residuals at p
};

/// A local fit from p; with `held` ≥ 0 that column stays at its value in p (a profile). First in
/// t (bounds built in), which moves freely along active bounds but approaches a minimum on a
/// bound only linearly (da/dt vanishes there); then polished with Ceres' own bounds from there.
/// With `stop_at` finite, each run stops once the cost is at most stop_at (and the polish is
/// skipped when the first run got there): a check against a threshold needs no more.
LocalSolution local_fit(GlottisMisfit& misfit, std::vector<double> p, const FitOptions& o, int held = -1,
                        double stop_at = -std::numeric_limits<double>::infinity());

/// The 95 % profile-likelihood interval's end of column j on one side (+1 upper, −1 lower):
/// the farthest value of p_j toward its bound at which the least cost over the other
/// activations stays within `threshold` (cost_best + ½ χ²₁(0.95)), by bisection on the profile
/// (each point a local fit with p_j held, warm-started from the nearest point inside).
double profile_end(GlottisMisfit& misfit, const LocalSolution& best, int j, int side, double threshold,
                   const FitOptions& o, int bisections);

}  // namespace vfbeam::fit_detail
