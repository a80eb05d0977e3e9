#pragma once
/// \file drive_local_fit.hpp
/// (private to solvers/inverse) Local fits in the drive z = (ε̄, θ_G, a_ta) on beam solves
/// (GlottisMisfit::evaluate_drive): Levenberg–Marquardt in the three coordinates, or in two with
/// the third held (the drive's exact profile) (docs/inverse.md §10).
#include <limits>

#include <Eigen/Core>
#include <ceres/ceres.h>

#include "vfbeam/solvers/inverse/glottis_fit.hpp"

namespace vfbeam::fit_detail {

/// Iterations of a local fit in the drive (at most FitOptions::max_iterations).
constexpr int kDriveIterations = 30;

/// The data residuals in the drive z = (ε̄, θ_G, a_ta) as a Ceres cost of z, from beam solves
/// (GlottisMisfit::evaluate_drive); the Jacobian by central differences (one-sided where a
/// side leaves the model's range), 2 × 3 more beam solves.
class DriveMisfitCost final : public ceres::CostFunction {
public:
  /// `central` false: forward differences (3 beam solves per Jacobian, for the local fits);
  /// true: central (6, for the linearisations R3 about the region's nodes).
  explicit DriveMisfitCost(GlottisMisfit& m, bool central = false) : m_(m), central_(central) {
    set_num_residuals(m.data_residuals());
    mutable_parameter_block_sizes()->push_back(3);
  }
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const double* z = parameters[0];
    Eigen::VectorXd r;
    if (!m_.evaluate_drive(BeamLoad{z[0], z[1], z[2]}, r)) return false;
    std::copy(r.data(), r.data() + r.size(), residuals);
    if (jacobians == nullptr || jacobians[0] == nullptr) return true;
    const int n = static_cast<int>(r.size());
    constexpr double h = 1e-6;  // [-], [rad], [-]
    for (int j = 0; j < 3; ++j) {
      std::array<double, 3> zp{z[0], z[1], z[2]}, zm = zp;
      zp[static_cast<std::size_t>(j)] += h;
      zm[static_cast<std::size_t>(j)] -= h;
      Eigen::VectorXd rp, rm;
      const bool okp = m_.evaluate_drive(BeamLoad{zp[0], zp[1], zp[2]}, rp);
      const bool okm = (central_ || !okp) && m_.evaluate_drive(BeamLoad{zm[0], zm[1], zm[2]}, rm);
      Eigen::VectorXd d;
      if (okp && okm) d = (rp - rm) / (2 * h);
      else if (okp) d = (rp - r) / h;
      else if (okm) d = (r - rm) / h;
      else return false;
      for (int i = 0; i < n; ++i) jacobians[0][i * 3 + j] = d[i];
    }
    return true;
  }

private:
  GlottisMisfit& m_;
  bool central_;
};

struct DriveLocal {
  Eigen::Vector3d z = Eigen::Vector3d::Zero();
  double cost = std::numeric_limits<double>::infinity();
  bool converged = false;
  Eigen::VectorXd r;   // data residuals at z
  Eigen::MatrixXd J3;  // dr/dz at z
};

/// A local fit in the drive from z0 within [lo, hi] (Ceres' bounds).
DriveLocal drive_local_fit(GlottisMisfit& m, const Eigen::Vector3d& z0, const Eigen::Vector3d& lo,
                           const Eigen::Vector3d& hi, const FitOptions& o);

/// The drive's search box (docs/inverse.md §10): the reachable drive's bounding box, widened.
struct DriveBox {
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Ones();
};

/// A local fit in the drive with coordinate `held` fixed at its value in z0 (the exact profile
/// of the drive's cost in that coordinate), within the box; stops once the cost is ≤ stop_at.
DriveLocal drive_held_fit(GlottisMisfit& m, const Eigen::Vector3d& z0, int held, const DriveBox& box, const FitOptions& o,
                          double stop_at);

}  // namespace vfbeam::fit_detail
