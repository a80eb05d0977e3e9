#include "boundary_stitching.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>

#include "boundary_geometry.hpp"

namespace vfbeam::maps_detail {

bool covered(const std::vector<BoundaryCurve>& curves, const Seed& s, const CoarseGrid& grid, double junction_radius) {
  if (s.a < 0) {  // a junction or a point past a kink: a curve of its indicator through it already
    auto near = [&](const BoundaryPoint& p) {
      return std::abs(p.a_x - s.ax) < junction_radius && std::abs(p.a_y - s.ay) < junction_radius;
    };
    for (const BoundaryCurve& c : curves)
      if (c.indicator == s.indicator &&
          (std::any_of(c.points.begin(), c.points.end(), near) || distance_to(c, s.ax, s.ay) < junction_radius))
        return true;
    return false;
  }
  const double ax = grid.x_of(s.a), ay = grid.y_of(s.a), bx = grid.x_of(s.b), by = grid.y_of(s.b);
  const Pattern pa = grid.cell(s.a).pattern, pb = grid.cell(s.b).pattern;
  for (const BoundaryCurve& c : curves) {
    if (c.indicator != s.indicator && !separates(c, pa, pb)) continue;
    for (std::size_t k = 1; k < c.points.size(); ++k)
      if (segments_cross(c.points[k - 1].a_x, c.points[k - 1].a_y, c.points[k].a_x, c.points[k].a_y, ax, ay, bx, by))
        return true;
  }
  return false;
}

int on_traced(const std::vector<BoundaryCurve>& curves, double px, double py, Pattern from, Pattern to,
              const PatternIndicators& ind, PatternIndicator indicator) {
  int found = 0;
  for (const BoundaryCurve& c : curves) {
    if (!separates(c, from, to) || !(std::abs(ind[c.indicator].value_m) < 1e-6)) continue;
    if (distance_to(c, px, py) >= 1e-3) continue;
    if (c.indicator == indicator) return 2;
    found = 1;
  }
  return found;
}

void stitch(SeedTrace& trace, std::vector<Traced> pts, std::vector<Seed>& seeds, std::vector<BoundaryCurve>& curves) {
  const PatternIndicator indicator = trace.seed().indicator;
  // The points on a curve traced before (with the same sides): the segments between two
  // of them are left out below.
  for (Traced& t : pts) t.traced = on_traced(curves, t.point.a_x, t.point.a_y, t.from, t.to, t.ind, indicator) > 0;
  if (pts.size() < 2) return;

  // One curve per stretch with the same patterns on its two sides. Where they change between
  // two points, the stretch ends at the junction there (located as a trace's ends are,
  // SeedTrace::locate_between) and the next starts from it; without one, at the first point
  // with the other sides, so that no segment of the traced level set is dropped.
  BoundaryCurve curve;
  std::size_t first = 0;
  auto open_curve = [&](const Traced& t) {
    curve = BoundaryCurve{};
    curve.indicator = indicator;
    curve.from = t.from;
    curve.to = t.to;
  };
  auto close_curve = [&](bool at_start_end, bool at_last_end) {
    const End first_end = at_start_end ? trace.end(1) : End{BoundaryEnd::another_boundary};
    const End last_end = at_last_end ? trace.end(0) : End{BoundaryEnd::another_boundary};
    curve.ends = {first_end.reason, last_end.reason};
    curve.stopped = {first_end.status, last_end.status};
    if (curve.points.size() >= 2 && curve.from != curve.to) curves.push_back(std::move(curve));
  };
  open_curve(pts[0]);
  curve.points.push_back(pts[0].point);
  bool split = false;
  for (std::size_t k = 1; k < pts.size(); ++k) {
    const Traced& A = pts[k - 1];
    const Traced& B = pts[k];
    if (B.from == curve.from && B.to == curve.to) {
      if (A.traced && B.traced) {  // a segment of a curve traced before: left out
        close_curve(first == 0, false);
        open_curve(B);
        first = k;
      }
      curve.points.push_back(B.point);
      continue;
    }
    split = true;
    Traced J;
    PatternIndicator other = indicator;
    if (A.near_junction && B.near_junction) {  // on either side of a junction start
      close_curve(first == 0, false);
      open_curve(B);
      curve.points.push_back(B.point);
    } else if (trace.locate_between(A, B, false, J, other)) {
      Traced E;
      if (trace.short_of(J, A, E)) curve.points.push_back(E.point);
      close_curve(first == 0, false);
      SeedTrace::add_junction_seed(seeds, other, J);
      open_curve(B);
      if (trace.short_of(J, B, E)) curve.points.push_back(E.point);
      curve.points.push_back(B.point);
    } else {
      curve.points.push_back(B.point);
      close_curve(first == 0, false);
      open_curve(B);
      curve.points.push_back(B.point);
    }
    first = k;
  }
  if (trace.closed() && !split) {
    curve.closed = true;
    curve.ends = {BoundaryEnd::closed, BoundaryEnd::closed};
    if (curve.points.size() >= 2 && curve.from != curve.to) curves.push_back(std::move(curve));
  } else {
    close_curve(first == 0, true);
  }
}

}  // namespace vfbeam::maps_detail
