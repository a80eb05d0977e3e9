#pragma once
/// \file boundary_geometry.hpp
/// The boundary tracing's plane geometry (internal to vfbeam::maps): crossings of segments, a
/// point's distance to a traced curve, and which patterns a curve separates.
#include "vfbeam/core/glottal_pattern.hpp"
#include "vfbeam/solvers/maps/boundary_tracing.hpp"

namespace vfbeam::maps_detail {

/// Whether segments (p1, p2) and (q1, q2) cross (proper or touching).
bool segments_cross(double p1x, double p1y, double p2x, double p2y, double q1x, double q1y, double q2x, double q2y);

/// The distance from (px, py) to the curve's polyline [-] (infinite for a curve without points).
double distance_to(const BoundaryCurve& c, double px, double py);

/// The curve separates patterns a and b (on either side).
bool separates(const BoundaryCurve& c, Pattern a, Pattern b);

}  // namespace vfbeam::maps_detail
