#pragma once
/// \file boundary_stitching.hpp
/// The stitching of the traced boundaries (internal to vfbeam::maps; docs/boundaries.md §6,
/// steps 5 and 6): whether a seed or a point is on the curves traced so far, and the cutting of
/// a traced polyline into one BoundaryCurve per stretch with the same patterns on its sides,
/// the stretches on a curve traced before left out.
#include <vector>

#include "vfbeam/core/glottal_pattern.hpp"
#include "vfbeam/core/pattern_indicators.hpp"
#include "vfbeam/solvers/maps/boundary_tracing.hpp"

#include "boundary_grid.hpp"
#include "boundary_seed_trace.hpp"

namespace vfbeam::maps_detail {

/// Whether the seed's boundary is traced already: for a junction or a point past a kink, a
/// curve of its indicator through it (within `junction_radius` [-] of a point or of the
/// polyline); for a grid seed, a curve of its indicator, or one separating the two cells'
/// patterns, crossing the segment between the cells.
bool covered(const std::vector<BoundaryCurve>& curves, const Seed& s, const CoarseGrid& grid, double junction_radius);

/// Whether a point (a_x, a_y) = (px, py) with indicators `ind` lies on a traced curve with the
/// same sides: within 1e-3 of its polyline, with that curve's indicator zero there (within
/// 1 µm; two indicators can vanish on the same boundary, as the closure and posterior ones
/// where the largest gap is the posterior one). 2 when that curve is of `indicator` (the level
/// set is being traced again), 1 when only of another, 0 when on none.
int on_traced(const std::vector<BoundaryCurve>& curves, double px, double py, Pattern from, Pattern to,
              const PatternIndicators& ind, PatternIndicator indicator);

/// The trace's polyline `pts` (SeedTrace::polyline) as curves appended to `curves`: one per
/// stretch with the same patterns on its two sides, the segments between two points on a curve
/// traced before left out; the junctions located where the sides change are pushed onto `seeds`.
/// Nothing when fewer than two points.
void stitch(SeedTrace& trace, std::vector<Traced> pts, std::vector<Seed>& seeds, std::vector<BoundaryCurve>& curves);

}  // namespace vfbeam::maps_detail
