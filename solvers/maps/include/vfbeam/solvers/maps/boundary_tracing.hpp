#pragma once
/// \file boundary_tracing.hpp
/// Boundaries between glottal closure patterns in a plane of two activations, traced as curves
/// by continuation. Each pattern rule is the sign of a continuous indicator of the solution
/// (pattern_indicators.hpp); a boundary is a level set of one indicator, traced by
/// pseudo-arclength continuation of the coupled system augmented with the indicator equation
/// (continuation::LevelSetProblem), from starting points where a coarse grid of point solves
/// shows a pattern change between neighbours. The indicator is a max/min of gap samples: at
/// each linearisation the samples that attain it are frozen and their gradient used (a
/// generalised derivative), so Newton is semi-smooth across a change of the attaining sample.
/// Starts, and a curve's ends at the box's edge or at a junction with another indicator's level
/// set on which the curve's sides change, are solved for by Newton on the level set with a
/// second condition (a fixed activation, or the other indicator's equation); every junction
/// starts a trace of the other indicator, and a kink of the level set that is no junction (the
/// continuation cannot turn it) a trace from the level set's points a fifth of the resolution
/// past it. A curve ends where it leaves the box, where it closes on itself, or 5e-5 short of
/// the junction where the indicator's sign no longer changes the pattern (2e-4 or 8e-4 where
/// the boundaries meet at so small an angle that the solutions 1e-5 off the curve are not yet
/// on its two sides). The patterns on its two sides are those the indicators' signs give, or,
/// where another indicator is near zero, those of the solution 1e-5 off the curve along the
/// level set's normal (predicted to first order from the corrector's factorisation); a curve
/// is split where they change. Stretches on a curve traced before (another indicator vanishing
/// on the same boundary) are left out.
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "vfbeam/solvers/base/progress.hpp"
#include "vfbeam/continuation/engine.hpp"
#include "vfbeam/core/pattern_indicators.hpp"
#include "vfbeam/solvers/coupled/coupled_model.hpp"

namespace vfbeam {

struct BoundaryOptions {
  std::vector<Muscle> x_muscles{Muscle::lca, Muscle::ia};  ///< muscles tied to the x axis (a_lca = a_ia by default)
  std::vector<Muscle> y_muscles{Muscle::ta};              ///< muscles tied to the y axis
  double x_min = 0, x_max = 1, y_min = 0, y_max = 1;  ///< the box [-], within [0, 1]
  Activations fixed;                 ///< the muscles on neither axis (others are ignored)
  int coarse = 11;                   ///< coarse grid points per axis, ≥ 3
  double resolution = 0.02;          ///< largest step along a curve, in activation [-]
  void validate() const;             ///< throws InvalidInput naming the field
};

struct BoundaryPoint {
  double a_x = 0, a_y = 0;  ///< [-]
  double indicator_m = 0;   ///< the indicator at the converged point [m] (≈ 0)
};

/// Why one end of a traced boundary curve ended.
enum class BoundaryEnd {
  box,               ///< the edge of the plane's box
  closed,            ///< the curve closed on itself
  another_boundary,  ///< a junction with another boundary (the sides no longer change there)
  traced_curve,      ///< it ran onto a curve traced before (the same boundary)
  no_beam_section,   ///< the beam has no section there, so the tracing cannot go on
  stopped,           ///< the continuation stopped (its status in BoundaryCurve::stopped)
};
/// "box", "closed", "another boundary", "a traced curve", "no beam section", "stopped".
const char* to_string(BoundaryEnd e);

struct BoundaryCurve {
  PatternIndicator indicator = PatternIndicator::closure;
  Pattern from = Pattern::open, to = Pattern::open;  ///< negative and positive side of the indicator
  std::vector<BoundaryPoint> points;
  bool closed = false;
  /// Why each end ended: [0] at the first point, [1] at the last (both closed for a closed curve).
  std::array<BoundaryEnd, 2> ends{BoundaryEnd::box, BoundaryEnd::box};
  /// The continuation's status at an end that is BoundaryEnd::stopped (e.g. step_too_small).
  std::array<continuation::Status, 2> stopped{continuation::Status::finished, continuation::Status::finished};
};

/// The ends as the CSV's and JSON's `ends` name them: "closed" for a closed curve, else
/// "<first> / <last>", each end by to_string (a stopped end by its continuation status, e.g.
/// "step_too_small").
std::string ends_text(const BoundaryCurve& curve);

struct BoundaryResult {
  SolverStatus status = SolverStatus::converged;
  std::string message;
  std::vector<double> grid_x, grid_y;  ///< coarse grid axes
  std::vector<int> grid_pattern;       ///< Pattern per coarse cell (−1: not converged), index j·nx + i
  std::vector<BoundaryCurve> curves;
  int point_solves = 0;       ///< coarse-grid point solves
  int linearizations = 0;     ///< of the traced curves and the point solves onto them (each one factorisation of the coupled system)
  int residual_evaluations = 0;
  double seconds = 0;
};

/// The activations at (a_x, a_y).
Activations plane_activations(const BoundaryOptions& o, double a_x, double a_y);

/// Trace every boundary between patterns that the coarse grid shows. `progress` receives a
/// line per stage (Progress::message; done counts the calls); returning false stops (status
/// interrupted, the curves so far kept).
BoundaryResult run_boundaries(const CoupledSettings& settings, const BoundaryOptions& options,
                              const ProgressCallback& progress = {});

/// Deprecated: the name before the entry points' one convention (docs/layout.md, "Entry points").
[[deprecated("use run_boundaries")]] inline BoundaryResult trace_boundaries(const CoupledSettings& settings,
                                                                            const BoundaryOptions& options,
                                                                            const ProgressCallback& progress = {}) {
  return run_boundaries(settings, options, progress);
}
/// Deprecated: the old name and the callback of the line alone; use run_boundaries with a
/// ProgressCallback (Progress::message).
[[deprecated("use run_boundaries with a ProgressCallback (Progress::message)")]]
inline BoundaryResult trace_boundaries(const CoupledSettings& settings, const BoundaryOptions& options,
                                       const std::function<bool(const std::string&)>& progress) {
  return run_boundaries(settings, options, progress_lines(progress));
}

}  // namespace vfbeam
