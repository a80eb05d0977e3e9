#pragma once
/// \file drive_level_set.hpp
/// (private to solvers/inverse) The drive's cost linearised about a point of the drive (R3), and
/// fits in the activations on it through the posture map (R4, R5): the level sets of the drive,
/// their representatives, and the profile ends of (R5) (docs/inverse.md §10).
#include <array>

#include <Eigen/Core>

#include "posture_map.hpp"
#include "vfbeam/solvers/inverse/glottis_fit.hpp"

namespace vfbeam::fit_detail {

/// A level set's edge is where ½|ρ|² rises this much above its value at the minimum [-]: the
/// family of a minimum, the activations whose drive is the minimum's (docs/inverse.md §10).
constexpr double kFamilyCost = 1e-3;
/// The weight of the rows that pull the representative of a level set toward the box's centre.
constexpr double kCentreWeight = 1e-2;

/// The drive's linearised cost about a point z_c of the drive: ½|r_c + J₃(z − z_c)|² =
/// const + ½|b + R(z − z_c)|² with J₃ = QR (thin QR) and b = Qᵀ r_c (docs/inverse.md eq. R3).
struct DriveModel {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  Eigen::Vector3d zc = Eigen::Vector3d::Zero();
  double c_floor = 0;  ///< ½|r_c|² − ½|b|²: the part of the cost no drive removes
  double cost(const Eigen::Vector3d& z) const { return c_floor + 0.5 * (b + R * (z - zc)).squaredNorm(); }
};

/// The linearisation (R3) about z_c from the residuals r_c and their Jacobian J₃ = dρ/dz there.
DriveModel drive_model(const Eigen::VectorXd& rc, const Eigen::MatrixXd& J3, const Eigen::Vector3d& zc);

/// Least ½|ρ(a)|² (+ the centre rows with μ > 0) from a0 with column `held` (≥ 0) fixed at
/// its value in a0; stops once ½|ρ|² ≤ stop_at. Returns the activations reached and sets
/// `cost` to ½|ρ|² there (without the centre rows; +∞ when the posture fails).
std::array<double, 5> drive_fit(PostureMap& pm, const DriveModel& d, const std::array<double, 5>& a0, const FitOptions& o,
                                int held, double mu, const std::array<double, 5>& centre, double stop_at, double& cost);

/// The end of {a_j : min over the others of ½|ρ(a)|² ≤ target} toward the bound on `side`,
/// by bisection as profile_end, each point a drive_fit with a_j held (warm-started from the
/// nearest point inside). With `refused`: set when a point beyond the end returned could not be
/// evaluated (the posture map refused it, e.g. near the vocal processes' collision), so that
/// the end may lie short of the true one. With `beyond` (a value between ac's a_j and the bound):
/// only ends beyond it are sought: the bound first, as without it, then NaN when the profile is
/// not inside at `beyond` either, else the bisection between it and the bound.
double drive_profile_end(PostureMap& pm, const DriveModel& d, const std::array<double, 5>& ac, int j, int side,
                         double target, const FitOptions& o, bool* refused = nullptr, const double* beyond = nullptr);

}  // namespace vfbeam::fit_detail
