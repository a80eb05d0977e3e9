#pragma once
/// \file branch_figures.hpp
/// Figures of a traced branch as the paper draws them: the glottal shapes at chosen levels of
/// the varying activation, and the induced moments along the branch (SVG).
#include <string>
#include <vector>

#include "vfbeam/cli/svg_plot.hpp"
#include "vfbeam/solvers/coupled/coupled_branch.hpp"

namespace vfbeam::cli {

/// A branch along a straight activation path, with the activation that varies on it.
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

/// Both folds of `shape` in the paper's (x1, x2) frame [mm], mirrored about the medial plane, as
/// two series of `plot` (the left fold carries `name` in the legend).
void add_folds(Plot& plot, const BeamSolution& shape, const std::string& name, const std::string& color,
               bool dashed = false);

/// The branch point at λ (continuation::same_parameter), or null.
const BranchPoint* branch_point_at(const SweepResult& r, double lambda);

/// The label of a curve at λ on the path: the activations that vary along it at λ and the
/// pattern, e.g. "a_lca = a_ia = 0.75 (bowed)".
std::string activations_label(const ActivationPath& path, double lambda, Pattern pattern);

/// The two panels of a shapes figure, empty: both folds at equal aspect [mm] titled `title`,
/// and the left fold's half-gap on its own scale [µm] below it.
struct ShapePanels {
  Plot folds, gap;
  explicit ShapePanels(const std::string& title);
  /// One curve in both panels.
  void add(const BeamSolution& shape, const std::string& name, const std::string& color, bool dashed = false);
  /// The figure, with the midline in the half-gap panel.
  std::string svg() const;
};

/// The half-gap x2 of the left fold against x1 [mm and µm] as a series of `plot`.
void add_half_gap(Plot& plot, const BeamSolution& shape, const std::string& name, const std::string& color,
                  bool dashed = false);

/// Figure of the glottal shapes at the maneuver's levels: both folds mirrored in the paper's
/// (x1, x2) frame [mm] at equal aspect, and below it the half-gap on its own scale [µm] (an
/// hourglass or a near closure is read there), one curve per level, labelled with its
/// activations and pattern (SVG).
std::string shapes_svg(const Maneuver& m, const SweepResult& r);
/// Figure of the induced moments M̃_ta, M̃_muc, M̃_r and their sum [N·mm] against the varying
/// activation along the branch (SVG).
std::string moments_svg(const Maneuver& m, const SweepResult& r);

/// A sweep seen as a maneuver: λ is the varying quantity, the requested λ values (or λ = 0 and
/// 1 when none) are the levels.
Maneuver sweep_maneuver(const SweepOptions& o);

}  // namespace vfbeam::cli
