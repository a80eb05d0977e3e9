#pragma once
/// \file drive_search.hpp
/// (private to solvers/inverse) The reduced search's global stage: screening the drive, local
/// fits there, and the minima mapped back to activations (docs/inverse.md §10).
#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "drive_local_fit.hpp"
#include "posture_map.hpp"
#include "vfbeam/solvers/inverse/glottis_fit.hpp"

namespace vfbeam::fit_detail {

/// The reduced search's global stage (docs/inverse.md §10): the reachable drive from posture
/// solves at Halton points of the box and its corners; their costs from beam solves; local
/// fits in the drive from the lowest-cost ones that lie apart; each distinct minimum mapped to
/// activations (the member of its level set reached from the nearest sample, pulled toward the
/// box's centre). Returns the mapped activations, best drive first: the starts of the coupled
/// polish.
std::vector<std::vector<double>> drive_search(GlottisMisfit& main, const GlottisMisfit& pristine, const CoupledSettings& st,
                                              const FitOptions& o, FitResult& result, std::atomic<bool>& stop,
                                              PostureCounts& posture_solves, DriveBox& box,
                                              const ProgressCallback& progress);

}  // namespace vfbeam::fit_detail
