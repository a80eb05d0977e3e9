#pragma once
/// \file drive_intervals.hpp
/// (private to solvers/inverse) The reduced search's family and profile intervals of a reported
/// minimum, on the level sets of the drive (docs/inverse.md §10, eqs. R3–R6).
#include <array>
#include <atomic>
#include <functional>

#include <Eigen/Core>

#include "drive_local_fit.hpp"
#include "fit_tasks.hpp"
#include "posture_map.hpp"
#include "vfbeam/solvers/inverse/glottis_fit.hpp"

namespace vfbeam::fit_detail {

/// The coupled checks of the interval ends (FitResult::interval_ends_checked, …_moved, …_check_fits).
struct EndCheckCounts {
  int checked = 0, moved = 0, fits = 0;
};

/// The reduced search's intervals and family of a described minimum at activations s.activations
/// (docs/inverse.md §10, eqs. R3–R6): J₃ = J_d Z⁺ from the coupled sensitivities J_d and the
/// posture's dz/da = Z; the family and a profile by drive_profile_end on the linearisation
/// there; with profiles, the same about nodes along the drive's 95 % region (its exact profiles
/// in each drive coordinate, beam solves), each linearised there, the intervals being the union.
/// With profiles and FitOptions::check_interval_ends, each end is then checked by coupled
/// constrained fits and moved back where they show the cost above the threshold (or out to
/// its bound where that is inside)
/// (check_interval_end; counted in `checks`), except those within the reach (the union of the
/// intervals of the minima described before: such an end cannot widen the best's union, and
/// stays as the linearised profile gave it). `reach_when_ready` (optional) is called before the
/// checks and returns the reach (nullptr: none) once it is known: the minima can then be
/// described concurrently, each waiting there for those before it. `merged` (optional): the
/// extent per muscle of the local fits merged into this minimum, which the checked ends hold as
/// they hold the family. `lane` (optional): every task runs in a slot of its gate.
/// False when the posture map fails at the minimum.
using ReachWhenReady = std::function<const std::array<ActivationInterval, 5>*()>;
bool drive_intervals(GlottisMisfit& main, const GlottisMisfit& pristine, const CoupledSettings& st, const FitOptions& o,
                     const DriveBox& box, FitSolution& s, const Eigen::MatrixXd& J, const Eigen::VectorXd& r,
                     double threshold, bool profile, PostureCounts& posture_solves, EndCheckCounts& checks,
                     const ReachWhenReady& reach_when_ready = {},
                     const std::array<ActivationInterval, 5>* merged = nullptr, const GateLane* lane = nullptr);

}  // namespace vfbeam::fit_detail
