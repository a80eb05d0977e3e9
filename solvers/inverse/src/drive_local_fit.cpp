#include "drive_local_fit.hpp"

#include <algorithm>
#include <array>
#include <vector>

#include "cost_below.hpp"

namespace vfbeam::fit_detail {

namespace {

/// Whether the beam solve at the start z of a drive fit succeeds.
bool start_solves(DriveMisfitCost& f, const GlottisMisfit& m, const std::array<double, 3>& z) {
  std::vector<double> r0(static_cast<std::size_t>(m.data_residuals()));
  const double* pz = z.data();
  return f.Evaluate(&pz, r0.data(), nullptr);
}

}  // namespace

/// A local fit in the drive from z0 within [lo, hi] (Ceres' bounds).
DriveLocal drive_local_fit(GlottisMisfit& m, const Eigen::Vector3d& z0, const Eigen::Vector3d& lo,
                           const Eigen::Vector3d& hi, const FitOptions& o) {
  DriveMisfitCost f(m);
  std::array<double, 3> z{z0[0], z0[1], z0[2]};
  if (!start_solves(f, m, z)) return DriveLocal{};  // nothing to fit (and no message from Ceres)
  ceres::Problem::Options po;
  po.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  problem.AddResidualBlock(&f, nullptr, z.data());
  for (int j = 0; j < 3; ++j) {
    problem.SetParameterLowerBound(z.data(), j, lo[j]);
    problem.SetParameterUpperBound(z.data(), j, hi[j]);
  }
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  // A start for the coupled polish, which refines it: the cost to 1e-7 relative is enough.
  so.max_num_iterations = std::min(o.max_iterations, kDriveIterations);
  so.function_tolerance = 1e-7;
  so.gradient_tolerance = 1e-12;
  so.parameter_tolerance = 1e-10;
  so.logging_type = ceres::SILENT;
  so.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  DriveLocal d;
  d.z = {z[0], z[1], z[2]};
  d.converged = summary.termination_type == ceres::CONVERGENCE && summary.IsSolutionUsable();
  DriveMisfitCost fc(m, true);
  std::vector<double> r(static_cast<std::size_t>(m.data_residuals()));
  std::vector<double> J(r.size() * 3);
  const double* pz = z.data();
  double* pj = J.data();
  if (summary.IsSolutionUsable() && fc.Evaluate(&pz, r.data(), &pj)) {
    d.r = Eigen::Map<Eigen::VectorXd>(r.data(), static_cast<Eigen::Index>(r.size()));
    d.J3 = Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>(J.data(), static_cast<Eigen::Index>(r.size()), 3);
    d.cost = 0.5 * d.r.squaredNorm();
  } else {
    d.converged = false;
  }
  return d;
}

/// A local fit in the drive with coordinate `held` fixed at its value in z0 (the exact profile
/// of the drive's cost in that coordinate), within the box; stops once the cost is ≤ stop_at.
DriveLocal drive_held_fit(GlottisMisfit& m, const Eigen::Vector3d& z0, int held, const DriveBox& box, const FitOptions& o,
                          double stop_at) {
  DriveMisfitCost f(m);
  std::array<double, 3> z{z0[0], z0[1], z0[2]};
  if (!start_solves(f, m, z)) return DriveLocal{};  // nothing to fit (and no message from Ceres)
  ceres::Problem::Options po;
  po.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  po.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  problem.AddResidualBlock(&f, nullptr, z.data());
  ceres::SubsetManifold hold(3, {held});
  problem.SetManifold(z.data(), &hold);
  for (int j = 0; j < 3; ++j) {
    if (j == held) continue;
    problem.SetParameterLowerBound(z.data(), j, box.lo[j]);
    problem.SetParameterUpperBound(z.data(), j, box.hi[j]);
  }
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  so.max_num_iterations = std::min(o.max_iterations, kDriveIterations);
  so.function_tolerance = 1e-6;  // the profile's decision: its cost against the threshold
  so.gradient_tolerance = 1e-12;
  so.parameter_tolerance = 1e-10;
  so.logging_type = ceres::SILENT;
  so.num_threads = 1;
  CostBelow below(stop_at);  // a point of the region is all a node needs
  so.callbacks.push_back(&below);
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  DriveLocal d;
  d.z = {z[0], z[1], z[2]};
  d.converged = summary.termination_type == ceres::CONVERGENCE && summary.IsSolutionUsable();
  d.cost = summary.IsSolutionUsable() ? summary.final_cost : std::numeric_limits<double>::infinity();
  return d;
}

}  // namespace vfbeam::fit_detail
