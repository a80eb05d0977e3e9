#pragma once
/// \file beam_solution.hpp
/// Post-processing of a beam solution: nodal fields, contact measures, the glottal profile in
/// the paper's (x1, x2) frame, the glottal gap area and the two shape labels.
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "vfbeam/core/glottal_pattern.hpp"
#include "vfbeam/core/section.hpp"
#include "vfbeam/core/small_deflection.hpp"
#include "vfbeam/solvers/beam/hermite_beam.hpp"

namespace vfbeam {

/// Values at one point of the fold.
struct BeamPoint {
  double x_m = 0;      ///< position along the deformed fold from the anterior margin [m]
  double w_m = 0;      ///< deflection, positive toward the medial plane [m]
  double dw = 0;       ///< w' [-]
  double d2w_per_m = 0;///< w'' [1/m] (at a node: mean of the two element limits)
  double Mc_N_m = 0;   ///< M_c = μ_c w'' + M_c,0, eq. (McSimplified) [N·m]
  double q_N_per_m = 0;///< contact load K_col (w − x tan θ_G)₊, eq. (ContactModel) [N/m]
  double x1_m = 0;     ///< glottal frame, along the medial plane toward posterior [m]
  double x2_m = 0;     ///< half-gap (perpendicular to the medial plane; < 0 is overlap) [m]
};

/// The fields of BeamPoint at every mesh node, anterior to posterior, as columns (entry k is
/// node k): what a table, a plot or a binding reads without copying field by field.
struct NodalFields {
  Eigen::VectorXd x_m, w_m, dw, d2w_per_m, Mc_N_m, q_N_per_m, x1_m, x2_m;  ///< units as in BeamPoint

  Eigen::Index size() const { return x_m.size(); }
  bool empty() const { return x_m.size() == 0; }
  /// n nodes, values unset.
  void resize(Eigen::Index n);
  /// Drops every column (size 0).
  void clear() { resize(0); }
  BeamPoint at(Eigen::Index k) const;
  void set(Eigen::Index k, const BeamPoint& p);
};

struct BeamSolution {
  NodalFields nodes;                    ///< one entry per mesh node, anterior to posterior
  ContactMeasures contact;
  double gap_area_m2 = 0;               ///< glottal gap area between both folds, projected on the
                                        ///< medial plane [m²] (≥ 0)
  double max_gap_m = 0;                 ///< largest half-gap x2 [m]
  double posterior_gap_m = 0;           ///< x2 at the posterior end [m]
  double anterior_reaction_N = 0;       ///< support reaction R_0 at the anterior end [N], +w
  double posterior_reaction_N = 0;      ///< support reaction R_L at the vocal process [N], +w
                                        ///< (the fold pushes the vocal process with −R_L)
  double anterior_slope = 0;            ///< w'(0) [-]
  double max_abs_slope = 0;             ///< max |w'| at the nodes [-]; the model assumes small
                                        ///< deflections (paper assumption 6): values near 1 or
                                        ///< above are outside its validity
  std::vector<double> profile_s;        ///< s = x/L of the gap profile (0, 0.05, …, 1)
  std::vector<double> profile_gap_m;    ///< x2 at profile_s [m]
  /// The samples the pattern is classified from: s = x/L and the half-gap x2 [m] at the nodes
  /// and element midpoints, in order (sample k at element k/2, ξ = (k mod 2)/2; the last, 2N,
  /// at the posterior end).
  std::vector<double> pattern_s, pattern_gap_m;
  Curvature curvature = Curvature::straight;
  Pattern pattern = Pattern::open;
  /// Sentences on what limits the solution's validity (e.g. a slope beyond
  /// kSmallDeflectionSlopeBound); empty when none.
  std::vector<std::string> warnings;
  /// The estimated largest error of x2 from the discretisation (discretisation_error.hpp) [m],
  /// set by the front ends that report the solution; NaN when not estimated.
  double discretisation_error_m = std::numeric_limits<double>::quiet_NaN();
};

/// Point values at x ∈ [0, L] (Hermite interpolation of u).
BeamPoint evaluate_at(const HermiteBeam& beam, const SectionProperties& section,
                      const Eigen::VectorXd& u, double x_m);

/// Everything a solution reports. The pattern is classified from the half-gap at the nodes
/// and element midpoints; the curvature from w'' at three points per element (ends and
/// midpoint) that are not in contact — closed (half-gap ≤ the closure threshold δ) counts as
/// contact, as it does for the pattern — with |w''| below 8·(0.1 µm)/L² counting as zero
/// (a circular arc of that curvature deviates by 0.1 µm from its chord).
BeamSolution postprocess(const HermiteBeam& beam, const SectionProperties& section,
                         const Eigen::VectorXd& u, const PatternOptions& pattern_options,
                         int profile_points = 21);

/// The curvature tolerance used by postprocess [1/m].
double curvature_tolerance_per_m(double length_m);

}  // namespace vfbeam
