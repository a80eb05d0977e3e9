#pragma once
/// \file drive_intervals.hpp
/// (private to solvers/inverse) The reduced search's family and profile intervals of a reported
/// minimum, on the level sets of the drive (docs/inverse.md §10, eqs. R3–R6).
#include <atomic>

#include <Eigen/Core>

#include "drive_local_fit.hpp"
#include "vfbeam/solvers/inverse/glottis_fit.hpp"

namespace vfbeam::fit_detail {

/// The reduced search's intervals and family of a described minimum at activations s.activations
/// (docs/inverse.md §10, eqs. R3–R6): J₃ = J_d Z⁺ from the coupled sensitivities J_d and the
/// posture's dz/da = Z; the family and a profile by drive_profile_end on the linearisation
/// there; with profiles, the same about nodes along the drive's 95 % region (its exact profiles
/// in each drive coordinate, beam solves), each linearised there, the intervals being the union.
/// False when the posture map fails at the minimum.
bool drive_intervals(GlottisMisfit& main, const GlottisMisfit& pristine, const CoupledSettings& st, const FitOptions& o,
                     const DriveBox& box, FitSolution& s, const Eigen::MatrixXd& J, const Eigen::VectorXd& r,
                     double threshold, bool profile, std::atomic<int>& posture_solves);

}  // namespace vfbeam::fit_detail
