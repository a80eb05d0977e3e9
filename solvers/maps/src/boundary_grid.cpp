#include "boundary_grid.hpp"

#include <cstddef>

namespace vfbeam::maps_detail {

CoarseGrid grid_axes(const BoundaryOptions& o) {
  CoarseGrid g;
  const int n = o.coarse;
  g.n = n;
  for (int i = 0; i < n; ++i) {
    g.x.push_back(o.x_min + (o.x_max - o.x_min) * i / (n - 1));
    g.y.push_back(o.y_min + (o.y_max - o.y_min) * i / (n - 1));
  }
  return g;
}

bool solve_grid(CoarseGrid& grid, CoupledModel& model, const CoupledProblem& problem, const BoundaryOptions& o,
                const PatternOptions& po, int& point_solves, const std::function<bool(const std::string&)>& stopped) {
  const int n = grid.n;
  grid.cells.assign(static_cast<std::size_t>(n * n), Cell{});
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const CoupledSolution s = model.solve(plane_activations(o, grid.x[i], grid.y[j]));
      ++point_solves;
      Cell& c = grid.cells[static_cast<std::size_t>(j * n + i)];
      c.ok = succeeded(s.status);
      if (!c.ok) continue;
      c.pattern = s.shape.pattern;
      c.indicators = pattern_indicators(s.shape.pattern_s, s.shape.pattern_gap_m, po);
      c.x = problem.pack(s.posture.q, s.beam.u);
    }
    if (stopped("coarse grid: row " + std::to_string(j + 1) + " of " + std::to_string(n))) return false;
  }
  return true;
}

std::vector<Seed> grid_seeds(const CoarseGrid& grid) {
  const int n = grid.n;
  std::vector<Seed> seeds;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      for (bool vertical : {false, true}) {
        const int ii = vertical ? i : i + 1, jj = vertical ? j + 1 : j;
        if (ii >= n || jj >= n) continue;
        const Cell& A = grid.cell(j * n + i);
        const Cell& B = grid.cell(jj * n + ii);
        if (!A.ok || !B.ok || A.pattern == B.pattern) continue;
        for (PatternIndicator k : kPatternIndicators) {
          if (positive(A.indicators[k]) == positive(B.indicators[k])) continue;
          const bool matters = pattern_with(A.indicators, k, -1e-12) != pattern_with(A.indicators, k, 1e-12) ||
                               pattern_with(B.indicators, k, -1e-12) != pattern_with(B.indicators, k, 1e-12);
          if (matters) seeds.push_back({k, j * n + i, jj * n + ii, vertical, {}, 0, 0, false});
        }
      }
  return seeds;
}

}  // namespace vfbeam::maps_detail
