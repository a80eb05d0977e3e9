#pragma once
/// \file boundary_grid.hpp
/// The boundary tracing's coarse grid (internal to vfbeam::maps; docs/boundaries.md §6, steps 1
/// and 2): the point solves on a grid of the plane, and the seeds of the traces, first the
/// pairs of neighbouring grid points with different patterns.
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "vfbeam/core/glottal_pattern.hpp"
#include "vfbeam/core/pattern_indicators.hpp"
#include "vfbeam/solvers/coupled/coupled_branch.hpp"
#include "vfbeam/solvers/maps/boundary_tracing.hpp"

namespace vfbeam::maps_detail {

/// One point solve of the coarse grid: whether it succeeded, and its pattern, indicators and
/// state.
struct Cell {
  bool ok = false;
  Pattern pattern = Pattern::open;
  PatternIndicators indicators;
  Eigen::VectorXd x;
};

/// The coarse grid: n × n plane points from (x_min, y_min) to (x_max, y_max), the cells row by
/// row (index j·n + i at (x[i], y[j])).
struct CoarseGrid {
  int n = 0;
  std::vector<double> x, y;  ///< the axes' activations a_x, a_y [-]
  std::vector<Cell> cells;
  double x_of(int index) const { return x[index % n]; }  ///< a_x of a cell [-]
  double y_of(int index) const { return y[index / n]; }  ///< a_y of a cell [-]
  const Cell& cell(int index) const { return cells[static_cast<std::size_t>(index)]; }
};

/// The grid's axes for o.coarse points per axis (the cells not yet solved).
CoarseGrid grid_axes(const BoundaryOptions& o);

/// The coarse grid of point solves, row by row, counted in `point_solves`, each cell's state
/// packed as `problem` packs it. `stopped` is called after each row with a progress line;
/// false when it returns true (the remaining rows are not solved).
bool solve_grid(CoarseGrid& grid, CoupledModel& model, const CoupledProblem& problem, const BoundaryOptions& o,
                const PatternOptions& po, int& point_solves, const std::function<bool(const std::string&)>& stopped);

/// A seed of a trace: neighbouring cells with different patterns, and each indicator whose
/// sign change between them changes the pattern; and, as curves are traced, the junctions
/// where a curve meets another indicator's level set on which the pattern changes (the
/// boundaries that start there, however short, are traced from the junction).
struct Seed {
  PatternIndicator indicator;
  int a = -1, b = -1;     // grid seed: the two cells
  bool vertical = false;  // the cells are on a vertical grid line
  Eigen::VectorXd x;      // junction seed: the state there
  double ax = 0, ay = 0;  // and its activations
  bool past_kink = false; // not a junction: a point on the level set past a kink
};

/// Junctions closer than this (in activation [-]) are one: where several boundaries meet, the
/// junctions of different pairs of indicators lie this close.
inline double junction_radius(const BoundaryOptions& o) { return 0.05 * o.resolution; }

/// The indicator is positive (its sign as the pattern rules read it).
inline bool positive(const IndicatorValue& v) { return v.value_m > 0.0; }

/// The grid seeds: per pair of neighbouring solved cells with different patterns (along x,
/// then y), each indicator whose sign change between them changes the pattern.
std::vector<Seed> grid_seeds(const CoarseGrid& grid);

}  // namespace vfbeam::maps_detail
