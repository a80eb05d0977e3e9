#pragma once
/// \file progress.hpp
/// The one shape of the progress callbacks of long runs (sweeps, batches, boundary maps, fits).
#include <cmath>
#include <cstddef>
#include <functional>
#include <string>

namespace vfbeam {

/// Where a long run is: `done` of `total` units of its own kind (batch rows; fit starts;
/// sweep points, total 0 as the branch's length is not known ahead), the continuation
/// parameter λ where the run has one (NaN otherwise), and a line for a person ("lambda =
/// 0.250", "start 3/16: …"), empty where the numbers say it all.
struct Progress {
  std::size_t done = 0;
  std::size_t total = 0;  ///< 0: not known ahead
  double lambda = std::nan("");
  std::string message;
};

/// Called as a run goes, one call at a time; returning false stops the run at its next safe
/// point, with what was done kept and a status that says so.
using ProgressCallback = std::function<bool(const Progress&)>;

/// A callback of the line alone (the older form of some entry points) as a ProgressCallback that
/// passes it Progress::message; empty when `lines` is. `lines` must outlive the result.
inline ProgressCallback progress_lines(const std::function<bool(const std::string&)>& lines) {
  if (!lines) return {};
  return [&lines](const Progress& at) { return lines(at.message); };
}

}  // namespace vfbeam
