#include "vfbeam/solvers/maps/boundary_tracing.hpp"
#include "vfbeam/solvers/base/stopwatch.hpp"

#include <chrono>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "vfbeam/continuation/engine.hpp"
#include "vfbeam/core/invalid_input.hpp"
#include "vfbeam/solvers/coupled/coupled_branch.hpp"

#include "boundary_grid.hpp"
#include "boundary_seed_trace.hpp"
#include "boundary_stitching.hpp"

namespace vfbeam {

void BoundaryOptions::validate() const {
  auto check_muscles = [](const char* field, const std::vector<Muscle>& m) {
    if (m.empty()) throw InvalidInput(field, "must name at least one muscle (lca, ia, pca, ct, ta)");
    for (std::size_t i = 0; i < m.size(); ++i) {
      require_in_closed(field, static_cast<int>(index_of(m[i])), 0, 4);  // a value cast into the enum
      for (std::size_t j = 0; j < i; ++j)
        if (m[i] == m[j]) throw InvalidInput(field, "names a muscle twice");
    }
  };
  check_muscles("x_muscles", x_muscles);
  check_muscles("y_muscles", y_muscles);
  for (Muscle a : x_muscles)
    for (Muscle b : y_muscles)
      if (a == b) throw InvalidInput("y_muscles", "shares a muscle with x_muscles; a muscle can be on one axis only");
  require_in_closed("x_min", x_min, 0.0, 1.0);
  require_in_closed("x_max", x_max, 0.0, 1.0);
  require_in_closed("y_min", y_min, 0.0, 1.0);
  require_in_closed("y_max", y_max, 0.0, 1.0);
  if (!(x_min < x_max)) throw InvalidInput("x_max", format_value(x_max), "(" + format_value(x_min) + ", 1] (above x_min)");
  if (!(y_min < y_max)) throw InvalidInput("y_max", format_value(y_max), "(" + format_value(y_min) + ", 1] (above y_min)");
  fixed.validate();
  require_in_closed("coarse", coarse, 3, 201);
  require_in_closed("resolution", resolution, 1e-4, 0.5);
}

Activations plane_activations(const BoundaryOptions& o, double a_x, double a_y) {
  Activations a = o.fixed;
  for (Muscle m : o.x_muscles) a[m] = a_x;
  for (Muscle m : o.y_muscles) a[m] = a_y;
  return a;
}

// The stages (docs/boundaries.md §6): the coarse grid and its seeds (boundary_grid.hpp), the
// trace of one seed (boundary_seed_trace.hpp, on the problem of plane_problem.hpp) and the
// stitching of the traced curves (boundary_stitching.hpp, on the geometry of
// boundary_geometry.hpp).
using maps_detail::CoarseGrid;
using maps_detail::Seed;
using maps_detail::SeedTrace;

const char* to_string(BoundaryEnd e) {
  switch (e) {
    case BoundaryEnd::box: return "box";
    case BoundaryEnd::closed: return "closed";
    case BoundaryEnd::another_boundary: return "another boundary";
    case BoundaryEnd::traced_curve: return "a traced curve";
    case BoundaryEnd::no_beam_section: return "no beam section";
    case BoundaryEnd::stopped: return "stopped";
  }
  return "?";
}

std::string ends_text(const BoundaryCurve& c) {
  if (c.closed) return "closed";
  auto one = [&](int k) {
    return std::string(c.ends[k] == BoundaryEnd::stopped ? continuation::to_string(c.stopped[k]) : to_string(c.ends[k]));
  };
  return one(0) + " / " + one(1);
}

BoundaryResult run_boundaries(const CoupledSettings& settings, const BoundaryOptions& o,
                              const ProgressCallback& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  o.validate();
  settings.validate();
  BoundaryResult res;
  const int n = o.coarse;
  CoarseGrid grid = maps_detail::grid_axes(o);
  res.grid_x = grid.x;
  res.grid_y = grid.y;
  auto finish = [&]() {
    res.seconds = seconds_since(t0);
    return res;
  };
  std::size_t calls = 0;
  auto stopped = [&](const std::string& line) {
    Progress at;
    at.done = ++calls;
    at.message = line;
    if (progress && !progress(at)) {
      res.status = SolverStatus::interrupted;
      res.message = "stopped by the progress callback";
      return true;
    }
    return false;
  };

  // The coarse grid of point solves.
  CoupledModel model(settings);
  const Activations a00 = plane_activations(o, o.x_min, o.y_min);
  CoupledProblem problem(settings, {a00, a00});
  if (!maps_detail::solve_grid(grid, model, problem, o, settings.pattern, res.point_solves, stopped)) return finish();
  for (const maps_detail::Cell& c : grid.cells) res.grid_pattern.push_back(c.ok ? static_cast<int>(c.pattern) : -1);

  // Seeds: the grid's, and, as curves are traced, the junctions and kinks met (Seed).
  std::vector<Seed> seeds = maps_detail::grid_seeds(grid);
  const std::size_t grid_seeds = seeds.size();
  const double kJunctionRadius = maps_detail::junction_radius(o);
  std::vector<Seed> junction_seeds_done;
  const std::size_t max_seeds = grid_seeds + 200;  // a bound on the junctions followed

  for (std::size_t si = 0; si < seeds.size() && si < max_seeds; ++si) {
    const Seed seed = seeds[si];
    if (maps_detail::covered(res.curves, seed, grid, kJunctionRadius)) continue;
    SeedTrace trace(problem, o, settings.pattern, seed, res);
    // The start: on the level set on the pair's grid line, or the junction itself.
    if (seed.a >= 0) {
      if (!trace.start_on_grid_line(grid)) continue;
    } else {
      bool done = false;
      for (const Seed& d : junction_seeds_done)
        done = done || (d.indicator == seed.indicator && std::abs(d.ax - seed.ax) < kJunctionRadius &&
                              std::abs(d.ay - seed.ay) < kJunctionRadius);
      if (done) continue;
      junction_seeds_done.push_back(seed);
      trace.start_at_seed();
    }
    trace.trace();
    trace.locate_ends(seeds);
    const std::size_t before = res.curves.size();
    maps_detail::stitch(trace, trace.polyline(), seeds, res.curves);
    if (res.curves.size() == before) continue;
    if (stopped("curve " + std::to_string(res.curves.size()) + " (" + to_string(seed.indicator) + "): " +
                std::to_string(res.curves.back().points.size()) + " points"))
      return finish();
  }
  res.status = SolverStatus::converged;
  const std::string capped =
      seeds.size() > max_seeds
          ? "; " + std::to_string(seeds.size() - max_seeds) + " further junctions and kinks not followed (at most " +
                std::to_string(max_seeds - grid_seeds) + ")"
          : std::string();
  res.message = std::to_string(res.curves.size()) + " boundary curves from " + std::to_string(grid_seeds) +
                " pattern changes between neighbouring cells of the " + std::to_string(n) + " x " + std::to_string(n) +
                " grid, " + std::to_string(junction_seeds_done.size()) + " junctions and kinks" + capped;
  return finish();
}

}  // namespace vfbeam
