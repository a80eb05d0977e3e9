// run_boundaries: the traced curves lie on pattern changes found independently by point
// solves, and cover the changes a finer grid of point solves shows.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>

#include "refused_field.hpp"
#include "vfbeam/core/invalid_input.hpp"
#include "vfbeam/solvers/maps/boundary_tracing.hpp"
#include "vfbeam/solvers/coupled/coupled_batch.hpp"

using namespace vfbeam;

namespace {
bool crosses(double p1x, double p1y, double p2x, double p2y, double q1x, double q1y, double q2x, double q2y) {
  auto o = [](double ax, double ay, double bx, double by, double cx, double cy) {
    const double v = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
    return (v > 0) - (v < 0);
  };
  return o(p1x, p1y, p2x, p2y, q1x, q1y) != o(p1x, p1y, p2x, p2y, q2x, q2y) &&
         o(q1x, q1y, q2x, q2y, p1x, p1y) != o(q1x, q1y, q2x, q2y, p2x, p2y);
}
/// Pairs of neighbouring cells of a G x G grid of point solves over the box with different
/// patterns, and how many of them a traced curve's segment crosses.
std::pair<int, int> grid_coverage(const CoupledSettings& st, const BoundaryOptions& o, const BoundaryResult& r, int G) {
  std::vector<Activations> acts;
  for (int j = 0; j < G; ++j)
    for (int i = 0; i < G; ++i)
      acts.push_back(plane_activations(o, o.x_min + (o.x_max - o.x_min) * i / (G - 1), o.y_min + (o.y_max - o.y_min) * j / (G - 1)));
  const BatchResult b = run_batch(st, acts);
  auto pattern = [&](int i, int j) {
    const BatchRow& row = b.rows[static_cast<std::size_t>(j * G + i)];
    return succeeded(row.status) ? static_cast<int>(row.shape.pattern) : -1;
  };
  auto at_x = [&](int i) { return o.x_min + (o.x_max - o.x_min) * i / (G - 1); };
  auto at_y = [&](int j) { return o.y_min + (o.y_max - o.y_min) * j / (G - 1); };
  int pairs = 0, covered = 0;
  for (int j = 0; j < G; ++j)
    for (int i = 0; i < G; ++i)
      for (bool vertical : {false, true}) {
        const int ii = vertical ? i : i + 1, jj = vertical ? j + 1 : j;
        if (ii >= G || jj >= G || pattern(i, j) < 0 || pattern(ii, jj) < 0 || pattern(i, j) == pattern(ii, jj)) continue;
        ++pairs;
        bool found = false;
        for (const BoundaryCurve& c : r.curves)
          for (std::size_t k = 1; k < c.points.size() && !found; ++k)
            found = crosses(c.points[k - 1].a_x, c.points[k - 1].a_y, c.points[k].a_x, c.points[k].a_y, at_x(i), at_y(j),
                            at_x(ii), at_y(jj));
        covered += found;
      }
  return {pairs, covered};
}
}  // namespace

TEST_CASE("traced boundaries lie on the indicator's zero and cover a finer grid's pattern changes",
          "[solvers][boundaries]") {
  CoupledSettings st;
  st.elements = 40;
  BoundaryOptions o;  // (a_lca = a_ia, a_ta) over [0, 1]²
  const BoundaryResult r = run_boundaries(st, o);
  REQUIRE(r.status == SolverStatus::converged);
  REQUIRE(r.curves.size() >= 5);
  CHECK(r.point_solves == 121);
  // Every point, recomputed by an independent point solve, has its indicator at zero (to the
  // accuracy of the point solve) and is inside the box.
  CoupledModel model(st);
  int points = 0, on_zero = 0;
  for (const BoundaryCurve& c : r.curves) {
    CHECK(c.from != c.to);
    for (const BoundaryPoint& p : c.points) {
      CHECK(p.a_x >= o.x_min - 1e-12);
      CHECK(p.a_x <= o.x_max + 1e-12);
      CHECK(p.a_y >= o.y_min - 1e-12);
      CHECK(p.a_y <= o.y_max + 1e-12);
      CHECK(std::abs(p.indicator_m) < 1e-11);
      const CoupledSolution s = model.solve(plane_activations(o, p.a_x, p.a_y));
      if (!succeeded(s.status)) continue;
      ++points;
      const PatternIndicators ind = pattern_indicators(s.shape.pattern_s, s.shape.pattern_gap_m, st.pattern);
      if (std::abs(ind[c.indicator].value_m) < 1e-8) ++on_zero;
    }
  }
  INFO(on_zero << " of " << points << " points have |indicator| < 1e-8 m in a point solve");
  CHECK(on_zero >= 0.97 * points);
  // Point solves 1e-5 off the curve on either side (normal from the neighbouring points) give
  // the curve's two patterns.
  int normals = 0, sides_right = 0;
  for (const BoundaryCurve& c : r.curves)
    for (std::size_t k = 1; k + 1 < c.points.size(); k += 3) {
      const BoundaryPoint &a = c.points[k - 1], &p = c.points[k], &q = c.points[k + 1];
      const double tx = q.a_x - a.a_x, ty = q.a_y - a.a_y, len = std::hypot(tx, ty);
      if (len == 0) continue;
      const double nx = -ty / len, ny = tx / len, e = 1e-5;
      auto pattern_at = [&](double x, double y) {
        const CoupledSolution s = model.solve(plane_activations(o, std::clamp(x, 0.0, 1.0), std::clamp(y, 0.0, 1.0)));
        return succeeded(s.status) ? static_cast<int>(s.shape.pattern) : -1;
      };
      const int p1 = pattern_at(p.a_x + e * nx, p.a_y + e * ny), p2 = pattern_at(p.a_x - e * nx, p.a_y - e * ny);
      ++normals;
      const int f = static_cast<int>(c.from), t = static_cast<int>(c.to);
      sides_right += (p1 == f && p2 == t) || (p1 == t && p2 == f);
    }
  INFO(sides_right << " of " << normals << " normal checks give the curve's two patterns");
  CHECK(normals > 30);
  CHECK(sides_right >= 0.95 * normals);
  // A curve that ends at the box ends on its edge.
  for (const BoundaryCurve& c : r.curves) {
    if (c.ends[0] != BoundaryEnd::box && c.ends[1] != BoundaryEnd::box) continue;
    auto on_edge = [&](const BoundaryPoint& p) {
      return std::abs(p.a_x - o.x_min) < 1e-9 || std::abs(p.a_x - o.x_max) < 1e-9 || std::abs(p.a_y - o.y_min) < 1e-9 ||
             std::abs(p.a_y - o.y_max) < 1e-9;
    };
    INFO("curve " << to_string(c.indicator) << " " << to_string(c.from) << "|" << to_string(c.to) << " ends " << ends_text(c));
    if (c.ends[0] == BoundaryEnd::box) CHECK(on_edge(c.points.front()));
    if (c.ends[1] == BoundaryEnd::box) CHECK(on_edge(c.points.back()));
  }
  // A 41 x 41 grid of point solves: every pair of neighbouring cells with different patterns
  // (but for one near a tie) has a traced curve between them.
  const auto [pairs, covered] = grid_coverage(st, o, r, 41);
  INFO(covered << " of " << pairs << " neighbouring pairs with different patterns have a traced curve between them");
  CHECK(pairs > 50);
  CHECK(covered >= pairs - 1);
}

TEST_CASE("the boundaries of the (a_pca, a_ta) plane: junctions, kinks and a sliver of hourglass found",
          "[solvers][boundaries]") {
  CoupledSettings st;
  st.elements = 40;
  BoundaryOptions o;
  o.x_muscles = {Muscle::pca};
  o.y_muscles = {Muscle::ta};
  o.fixed.lca = o.fixed.ia = 0.45;
  const BoundaryResult r = run_boundaries(st, o);
  REQUIRE(r.status == SolverStatus::converged);
  // The coarse grid is 121 solves; the tracing costs less than a 41 x 41 grid's 1681.
  CHECK(r.point_solves + r.linearizations < 1681);
  const auto [pairs, covered] = grid_coverage(st, o, r, 41);
  INFO(covered << " of " << pairs << " neighbouring pairs with different patterns have a traced curve between them");
  CHECK(pairs > 30);
  CHECK(covered >= pairs - 1);
}

TEST_CASE("boundary options: bad values are refused naming the field", "[solvers][boundaries]") {
  auto field = [](const std::function<void(BoundaryOptions&)>& edit) { return test::refused_field(BoundaryOptions{}, edit); };
  CHECK(field([](BoundaryOptions&) {}) == "(accepted)");
  CHECK(field([](BoundaryOptions& o) { o.x_muscles = {}; }) == "x_muscles");
  CHECK(field([](BoundaryOptions& o) { o.y_muscles = {Muscle::lca}; }) == "y_muscles");
  CHECK(field([](BoundaryOptions& o) { o.x_muscles = {Muscle::ia, Muscle::ia}; }) == "x_muscles");
  CHECK(field([](BoundaryOptions& o) { o.x_muscles = {static_cast<Muscle>(7)}; }) == "x_muscles");
  CHECK(field([](BoundaryOptions& o) { o.x_max = o.x_min; }) == "x_max");
  CHECK(field([](BoundaryOptions& o) { o.y_min = -0.1; }) == "y_min");
  CHECK(field([](BoundaryOptions& o) { o.coarse = 2; }) == "coarse");
  CHECK(field([](BoundaryOptions& o) { o.resolution = 0; }) == "resolution");
  CHECK(field([](BoundaryOptions& o) { o.fixed.pca = 2; }) == "a_pca");
}
