#pragma once
/// \file paper.hpp
/// The main job: the five maneuvers of the paper's Section 4 (beam-model.md §6), each traced
/// by continuation, with figures of glottal shapes and induced moments, CSV data, and a
/// summary.md table of patterns per level with the paper's claims checked.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "vfbeam/solvers/coupled_branch.hpp"

namespace vfbeam::cli {

struct Maneuver {
  std::string id;          ///< file prefix, e.g. "1_lca_ia"
  std::string title;       ///< the paper's figure, in words
  std::string varying;     ///< name of the varying activation (axis label)
  ActivationPath path;
  double level_start = 0, level_end = 1;  ///< the varying activation at λ = 0 and λ = 1
  std::vector<double> levels;  ///< values of the varying activation with a shape curve
  /// Varying activation at λ (affine along the straight path) and its inverse.
  double level_of(double lambda) const { return level_start + lambda * (level_end - level_start); }
  double lambda_of(double level) const { return (level - level_start) / (level_end - level_start); }
};

/// The five maneuvers with their activation levels.
std::vector<Maneuver> paper_maneuvers();

/// Figure of the glottal shapes at the maneuver's levels: both folds mirrored in the paper's
/// (x1, x2) frame [mm], one curve per level, labelled with its pattern (SVG).
std::string shapes_svg(const Maneuver& m, const SweepResult& r);
/// Figure of the induced moments M̃_ta, M̃_muc, M̃_r and their sum [N·mm] against the varying
/// activation along the branch (SVG).
std::string moments_svg(const Maneuver& m, const SweepResult& r);

/// A sweep seen as a maneuver: λ is the varying quantity, the requested λ values (or λ = 0 and
/// 1 when none) are the levels.
Maneuver sweep_maneuver(const SweepOptions& o);

struct ClaimCheck {
  std::string claim;
  bool holds = false;
  std::string observed;
};

struct PaperResult {
  std::map<std::string, std::string> files;  ///< relative path → content
  std::vector<ClaimCheck> claims;
  std::vector<SweepResult> sweeps;            ///< one per maneuver, in order
  bool all_converged = true;
};

/// Run everything in memory (nothing is written). `progress` receives one line per stage.
PaperResult run_paper(const CoupledSettings& settings, const std::function<void(const std::string&)>& progress = {});

}  // namespace vfbeam::cli
