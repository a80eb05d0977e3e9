#pragma once
/// \file boundary_seed_trace.hpp
/// The trace of one seed's level set (internal to vfbeam::maps; docs/boundaries.md §6, steps 3
/// to 5): its start, its two halves by level-set continuation, their ends located exactly (at
/// the box's edge or short of a junction, new seeds at junctions and kinks), and the point
/// operations on the level set (docs/boundaries.md §7) that the ends and the stitching use.
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "vfbeam/continuation/engine.hpp"
#include "vfbeam/continuation/level_set.hpp"
#include "vfbeam/core/glottal_pattern.hpp"
#include "vfbeam/core/pattern_indicators.hpp"
#include "vfbeam/solvers/coupled/coupled_branch.hpp"
#include "vfbeam/solvers/maps/boundary_tracing.hpp"

#include "boundary_grid.hpp"
#include "plane_problem.hpp"

namespace vfbeam::maps_detail {

/// Why one half of a trace ended, and the continuation's status when it stopped.
struct End {
  BoundaryEnd reason = BoundaryEnd::box;
  continuation::Status status = continuation::Status::finished;
};

/// A traced point: its plane point, side patterns, state and indicators.
struct Traced {
  BoundaryPoint point;
  Pattern from = Pattern::open, to = Pattern::open;
  Eigen::VectorXd x;
  PatternIndicators ind;
  bool junction = false;  // on two level sets: no sides of its own
  bool traced = false;    // on a curve traced before, with the same sides
  bool near_junction = false;  // short of a junction start (see short_of)
};

/// One seed's level set in the box, traced both ways from its start: the PlaneProblem of the
/// seed's indicator (μ1 along the pair of cells of a vertical grid seed, else a_x), the box in
/// (μ1, μ2), and the traced points of the two halves with their ends. The linearisations and
/// residual evaluations of its solves are counted in the result's; the curves traced so far
/// (the result's) end a half that runs onto one of them.
class SeedTrace {
public:
  SeedTrace(CoupledProblem& problem, const BoundaryOptions& o, const PatternOptions& po, const Seed& seed,
            BoundaryResult& res);
  SeedTrace(const SeedTrace&) = delete;
  SeedTrace& operator=(const SeedTrace&) = delete;

  const Seed& seed() const { return seed_; }
  /// The half's end: [0] the last point's (direction +1 in μ2), [1] the first point's.
  const End& end(int half) const { return ends_[half]; }
  bool closed() const { return closed_; }

  /// The start of a grid seed: on the level set on the pair's grid line (from the nearer cell's
  /// state). False when the point solve fails or lands off the pair's segment of the line.
  bool start_on_grid_line(const CoarseGrid& grid);
  /// The start of a junction seed or of one past a kink: the seed's own point.
  void start_at_seed();
  /// Both halves by level-set continuation from the start (the second not when the first
  /// closed on itself).
  void trace();
  /// Each half's end located exactly; the junctions and kinks met are pushed onto `seeds`.
  void locate_ends(std::vector<Seed>& seeds);
  /// The traced polyline: the second half reversed, then the first (closed: back to its first
  /// point), a junction start replaced by the points short of it. Empty when the start did not
  /// converge onto the boundary.
  std::vector<Traced> polyline();

  /// A point on the traced level set meeting the second condition, from a guess; accepted
  /// within `reach` of the point P it continues (not on another branch of the level set), with
  /// P's sides.
  bool solve_point(const SecondCondition& second, Eigen::VectorXd x, double a1, double a2, const Traced& P,
                   double reach, Traced& out);
  /// Whether the other indicator's sign changes the curve's sides at P (a junction with its
  /// level set), rather than only vanishing nearby.
  bool changes_sides(const Traced& P, PatternIndicator other) const;
  /// The end between the last point P and the first past it Q, located exactly: on the box's
  /// edge in μ1 (`to_box`), or at the junction with the indicator (`other`) whose sign change
  /// between P and Q made the traced one's sign irrelevant.
  bool locate_between(const Traced& P, const Traced& Q, bool to_box, Traced& out, PatternIndicator& other);
  /// The curve's end at a junction J, reached from P: the point of the level set 5e-5 short of
  /// J toward P (a point solve at that μ1 or μ2, whichever changes more from J to P), so that
  /// the solutions 1e-5 off it along the normal are on the curve's two sides, which they are
  /// not at J itself, where a third pattern meets them. Where the boundaries meet at so small
  /// an angle that they are not there yet (the offsets' patterns, predicted as side_patterns
  /// does, differ from P's sides), 4 and 16 times farther.
  bool short_of(const Traced& J, const Traced& P, Traced& out);
  /// A seed of the other indicator at the junction J.
  static void add_junction_seed(std::vector<Seed>& seeds, PatternIndicator other, const Traced& J);

  static constexpr double kTolBox = 1e-12;        ///< the box's tolerance in μ [-]
  static constexpr double kCorrectorTol = 1e-9;  ///< the continuation's and the point solves' tolerance

private:
  const BoundaryOptions& o_;
  BoundaryResult& res_;
  const Seed seed_;  // a copy: new seeds are pushed while it is traced
  const bool from_grid_, swapped_;
  PlaneProblem pp_;
  continuation::LevelSetProblem ls_;
  const double m1_lo_, m1_hi_, m2_lo_, m2_hi_;  // the box in (μ1, μ2) [-]
  Eigen::VectorXd x0_;  // the start's state and parameters
  double m1_ = 0, m2_ = 0;
  std::vector<Traced> halves_[2];
  End ends_[2];
  std::optional<Traced> beyond_[2];  // the first point past each end (outside the box in μ1, or of no boundary)
  bool closed_ = false;
};

}  // namespace vfbeam::maps_detail
