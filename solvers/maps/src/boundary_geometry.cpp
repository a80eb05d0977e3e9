#include "boundary_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace vfbeam::maps_detail {

/// Whether segments (p1, p2) and (q1, q2) cross (proper or touching).
bool segments_cross(double p1x, double p1y, double p2x, double p2y, double q1x, double q1y, double q2x, double q2y) {
  auto orient = [](double ax, double ay, double bx, double by, double cx, double cy) {
    const double v = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
    return (v > 0) - (v < 0);
  };
  const int o1 = orient(p1x, p1y, p2x, p2y, q1x, q1y), o2 = orient(p1x, p1y, p2x, p2y, q2x, q2y);
  const int o3 = orient(q1x, q1y, q2x, q2y, p1x, p1y), o4 = orient(q1x, q1y, q2x, q2y, p2x, p2y);
  return o1 != o2 && o3 != o4;
}

/// The distance from (px, py) to the curve's polyline [-] (infinite for a curve without points).
double distance_to(const BoundaryCurve& c, double px, double py) {
  double d = c.points.empty() ? INFINITY : std::hypot(px - c.points[0].a_x, py - c.points[0].a_y);
  for (std::size_t k = 1; k < c.points.size(); ++k) {
    const double x1 = c.points[k - 1].a_x, y1 = c.points[k - 1].a_y, dx = c.points[k].a_x - x1,
                 dy = c.points[k].a_y - y1, len2 = dx * dx + dy * dy;
    const double t = len2 > 0 ? std::clamp(((px - x1) * dx + (py - y1) * dy) / len2, 0.0, 1.0) : 0.0;
    d = std::min(d, std::hypot(px - x1 - t * dx, py - y1 - t * dy));
  }
  return d;
}

/// The curve separates patterns a and b (on either side).
bool separates(const BoundaryCurve& c, Pattern a, Pattern b) {
  return (c.from == a && c.to == b) || (c.from == b && c.to == a);
}

}  // namespace vfbeam::maps_detail
