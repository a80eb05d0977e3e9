#include "vfbeam/solvers/maps/boundary_tracing.hpp"
#include "vfbeam/solvers/base/stopwatch.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "vfbeam/continuation/engine.hpp"
#include "vfbeam/continuation/level_set.hpp"
#include "vfbeam/core/invalid_input.hpp"
#include "vfbeam/solvers/coupled/coupled_branch.hpp"

#include "boundary_geometry.hpp"
#include "plane_problem.hpp"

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

// The problem and the geometry (plane_problem.hpp, boundary_geometry.hpp); this file stitches
// the curves.
using maps_detail::distance_to;
using maps_detail::PlaneProblem;
using maps_detail::point_on_level_set;
using maps_detail::SecondCondition;
using maps_detail::segments_cross;
using maps_detail::separates;
using maps_detail::side_patterns;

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

namespace {

/// Why one half of a trace ended, and the continuation's status when it stopped.
struct End {
  BoundaryEnd reason = BoundaryEnd::box;
  continuation::Status status = continuation::Status::finished;
};

struct Cell {
  bool ok = false;
  Pattern pattern = Pattern::open;
  PatternIndicators indicators;
  Eigen::VectorXd x;
};

}  // namespace

BoundaryResult trace_boundaries(const CoupledSettings& settings, const BoundaryOptions& o,
                                const std::function<bool(const std::string&)>& progress) {
  ProgressCallback p;
  if (progress) p = [&progress](const Progress& at) { return progress(at.message); };
  return trace_boundaries(settings, o, p);
}

BoundaryResult trace_boundaries(const CoupledSettings& settings, const BoundaryOptions& o,
                                const ProgressCallback& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  o.validate();
  settings.validate();
  BoundaryResult res;
  const int n = o.coarse;
  for (int i = 0; i < n; ++i) {
    res.grid_x.push_back(o.x_min + (o.x_max - o.x_min) * i / (n - 1));
    res.grid_y.push_back(o.y_min + (o.y_max - o.y_min) * i / (n - 1));
  }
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
  std::vector<Cell> cells(static_cast<std::size_t>(n * n));
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const CoupledSolution s = model.solve(plane_activations(o, res.grid_x[i], res.grid_y[j]));
      ++res.point_solves;
      Cell& c = cells[static_cast<std::size_t>(j * n + i)];
      c.ok = succeeded(s.status);
      if (!c.ok) continue;
      c.pattern = s.shape.pattern;
      c.indicators = pattern_indicators(s.shape.pattern_s, s.shape.pattern_gap_m, settings.pattern);
      c.x = problem.pack(s.posture.q, s.beam.u);
    }
    if (stopped("coarse grid: row " + std::to_string(j + 1) + " of " + std::to_string(n))) return finish();
  }
  for (const Cell& c : cells) res.grid_pattern.push_back(c.ok ? static_cast<int>(c.pattern) : -1);

  // Seeds: neighbouring cells with different patterns, and each indicator whose sign change
  // between them changes the pattern; and, as curves are traced, the junctions where a curve
  // meets another indicator's level set on which the pattern changes (the boundaries that
  // start there, however short, are traced from the junction).
  struct Seed {
    PatternIndicator indicator;
    int a = -1, b = -1;     // grid seed: the two cells
    bool vertical = false;  // the cells are on a vertical grid line
    Eigen::VectorXd x;      // junction seed: the state there
    double ax = 0, ay = 0;  // and its activations
    bool past_kink = false; // not a junction: a point on the level set past a kink
  };
  std::vector<Seed> seeds;
  auto positive = [](const IndicatorValue& v) { return v.value_m > 0.0; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      for (bool vertical : {false, true}) {
        const int ii = vertical ? i : i + 1, jj = vertical ? j + 1 : j;
        if (ii >= n || jj >= n) continue;
        const Cell& A = cells[static_cast<std::size_t>(j * n + i)];
        const Cell& B = cells[static_cast<std::size_t>(jj * n + ii)];
        if (!A.ok || !B.ok || A.pattern == B.pattern) continue;
        for (PatternIndicator k : kPatternIndicators) {
          if (positive(A.indicators[k]) == positive(B.indicators[k])) continue;
          const bool matters = pattern_with(A.indicators, k, -1e-12) != pattern_with(A.indicators, k, 1e-12) ||
                               pattern_with(B.indicators, k, -1e-12) != pattern_with(B.indicators, k, 1e-12);
          if (matters) seeds.push_back({k, j * n + i, jj * n + ii, vertical, {}, 0, 0, false});
        }
      }
  const std::size_t grid_seeds = seeds.size();
  // Junctions closer than this (in activation) are one: where several boundaries meet, the
  // junctions of different pairs of indicators lie this close.
  const double kJunctionRadius = 0.05 * o.resolution;

  auto covered = [&](const Seed& s) {
    if (s.a < 0) {  // a junction or a point past a kink: a curve of its indicator through it already
      auto near = [&](const BoundaryPoint& p) {
        return std::abs(p.a_x - s.ax) < kJunctionRadius && std::abs(p.a_y - s.ay) < kJunctionRadius;
      };
      for (const BoundaryCurve& c : res.curves)
        if (c.indicator == s.indicator &&
            (std::any_of(c.points.begin(), c.points.end(), near) || distance_to(c, s.ax, s.ay) < kJunctionRadius))
          return true;
      return false;
    }
    const double ax = res.grid_x[s.a % n], ay = res.grid_y[s.a / n], bx = res.grid_x[s.b % n], by = res.grid_y[s.b / n];
    const Pattern pa = cells[static_cast<std::size_t>(s.a)].pattern, pb = cells[static_cast<std::size_t>(s.b)].pattern;
    for (const BoundaryCurve& c : res.curves) {
      if (c.indicator != s.indicator && !separates(c, pa, pb)) continue;
      for (std::size_t k = 1; k < c.points.size(); ++k)
        if (segments_cross(c.points[k - 1].a_x, c.points[k - 1].a_y, c.points[k].a_x, c.points[k].a_y, ax, ay, bx, by))
          return true;
    }
    return false;
  };

  // Whether a point (a_x, a_y) with indicators `ind` lies on a traced curve with the same sides:
  // within 1e-3 of its polyline, with that curve's indicator zero there (within 1 µm; two
  // indicators can vanish on the same boundary, as the closure and posterior ones where the
  // largest gap is the posterior one). 2 when that curve is of `indicator` (the level set is
  // being traced again), 1 when only of another, 0 when on none.
  auto on_traced = [&](double px, double py, Pattern from, Pattern to, const PatternIndicators& ind,
                       PatternIndicator indicator) {
    int found = 0;
    for (const BoundaryCurve& c : res.curves) {
      if (!separates(c, from, to) || !(std::abs(ind[c.indicator].value_m) < 1e-6)) continue;
      if (distance_to(c, px, py) >= 1e-3) continue;
      if (c.indicator == indicator) return 2;
      found = 1;
    }
    return found;
  };

  // A traced point: its plane point, side patterns, state and indicators.
  struct Traced {
    BoundaryPoint point;
    Pattern from = Pattern::open, to = Pattern::open;
    Eigen::VectorXd x;
    PatternIndicators ind;
    bool junction = false;  // on two level sets: no sides of its own
    bool traced = false;    // on a curve traced before, with the same sides
    bool near_junction = false;  // short of a junction start (see short_of)
  };
  const double tol_box = 1e-12, corrector_tol = 1e-9;
  std::vector<Seed> junction_seeds_done;
  const std::size_t max_seeds = grid_seeds + 200;  // a bound on the junctions followed

  for (std::size_t si = 0; si < seeds.size() && si < max_seeds; ++si) {
    const Seed seed = seeds[si];
    if (covered(seed)) continue;
    const bool from_grid = seed.a >= 0;
    const bool swapped = from_grid && seed.vertical;  // μ1 runs along the pair
    PlaneProblem pp(problem, o, settings.pattern, seed.indicator, swapped);
    continuation::LevelSetProblem ls(pp);
    const double m1_lo = swapped ? o.y_min : o.x_min, m1_hi = swapped ? o.y_max : o.x_max;
    const double m2_lo = swapped ? o.x_min : o.y_min, m2_hi = swapped ? o.x_max : o.y_max;

    // The start: on the level set on the pair's grid line (from the nearer cell's state), or
    // the junction itself.
    Eigen::VectorXd x0;
    double m1 = 0, m2 = 0;
    if (from_grid) {
      const Cell& A = cells[static_cast<std::size_t>(seed.a)];
      const Cell& B = cells[static_cast<std::size_t>(seed.b)];
      const double ax = res.grid_x[seed.a % n], ay = res.grid_y[seed.a / n], bx = res.grid_x[seed.b % n],
                   by = res.grid_y[seed.b / n];
      const double va = A.indicators[seed.indicator].value_m, vb = B.indicators[seed.indicator].value_m;
      const double t = std::clamp(va / (va - vb), 0.0, 1.0);
      m1 = swapped ? ay + t * (by - ay) : ax + t * (bx - ax);
      m2 = swapped ? ax : ay;
      x0 = t < 0.5 ? A.x : B.x;
      SecondCondition on_line{SecondCondition::Kind::mu2, seed.indicator, m2};
      if (!point_on_level_set(pp, on_line, x0, m1, m2, corrector_tol, res.linearizations, res.residual_evaluations))
        continue;
      // On the pair's segment of the grid line (not another crossing of the same line).
      const double s_lo = std::min(swapped ? ay : ax, swapped ? by : bx), s_hi = std::max(swapped ? ay : ax, swapped ? by : bx);
      const double margin = 0.1 * (s_hi - s_lo);
      if (m1 < std::max(m1_lo, s_lo - margin) - tol_box || m1 > std::min(m1_hi, s_hi + margin) + tol_box) continue;
    } else {
      bool done = false;
      for (const Seed& d : junction_seeds_done)
        done = done || (d.indicator == seed.indicator && std::abs(d.ax - seed.ax) < kJunctionRadius &&
                              std::abs(d.ay - seed.ay) < kJunctionRadius);
      if (done) continue;
      junction_seeds_done.push_back(seed);
      x0 = seed.x;
      m1 = seed.ax;
      m2 = seed.ay;
    }
    const Eigen::VectorXd X0 = ls.pack(x0, m1);

    std::vector<Traced> halves[2];
    End ends[2];
    std::optional<Traced> beyond[2];  // the first point past each end (outside the box in μ1, or of no boundary)
    bool closed = false;
    double start_x = NAN, start_y = NAN;
    for (int half = 0; half < 2 && !closed; ++half) {
      int overlapping = 0;  // consecutive points on a traced curve
      continuation::Options eo;
      eo.lambda_min = m2_lo;
      eo.lambda_max = m2_hi;
      eo.initial_step = 0.5 * o.resolution;
      eo.max_step = o.resolution;
      // A step below 1/20 of the resolution fails the curve there: that is where a level set
      // turns sharply, at a junction with another indicator, which is then located by a point
      // solve (the end's point is within the smallest step of it).
      eo.min_step = 0.05 * o.resolution;
      eo.corrector_tol = corrector_tol;
      eo.max_corrector_iterations = 10;
      eo.target_corrector_iterations = 6;  // chord iterations: cheap, no factorisation
      eo.chord_newton = true;
      eo.predictor = continuation::Predictor::cubic;
      eo.event_tol = 1e-7;
      eo.max_points = 100000;
      eo.direction = half == 0 ? +1 : -1;
      continuation::Engine engine(eo);
      End why;
      bool ended = false;  // why was set by the callback
      const continuation::Result r = engine.run(ls, X0, m2, [&](const continuation::Point& pt) {
        const double q1 = continuation::LevelSetProblem::mu1(pt.x), q2 = pt.lambda;
        const auto [px, py] = pp.plane(q1, q2);
        Traced tr;
        tr.point = {px, py, 0.0};
        tr.x = pt.x.head(pp.size());
        try {
          tr.ind = pp.indicators(tr.x, q1, q2);
        } catch (const InvalidInput&) {
          why = {BoundaryEnd::no_beam_section};
          ended = true;
          return false;
        }
        tr.point.indicator_m = tr.ind[seed.indicator].value_m;
        if (q1 < m1_lo - tol_box || q1 > m1_hi + tol_box || q2 < m2_lo - tol_box || q2 > m2_hi + tol_box) {
          why = {BoundaryEnd::box};
          ended = true;
          beyond[half] = std::move(tr);
          return false;
        }
        const bool start = pt.kind == continuation::PointKind::start;
        if (start && half == 1) return true;  // the first half has it
        if (start && !from_grid && !seed.past_kink) {
          tr.junction = true;
        } else {
          if (!side_patterns(pp, tr.x, q1, q2, tr.ind, tr.from, tr.to)) {
            why = {BoundaryEnd::no_beam_section};
            ended = true;
            return false;
          }
          if (tr.from == tr.to) {
            why = {BoundaryEnd::another_boundary};
            ended = true;
            beyond[half] = std::move(tr);
            return false;
          }
          const int on = on_traced(px, py, tr.from, tr.to, tr.ind, seed.indicator);
          tr.traced = on > 0;
          overlapping = on == 2 ? overlapping + 1 : 0;
          if (overlapping == 2) {
            why = {BoundaryEnd::traced_curve};
            ended = true;
            return false;
          }
        }
        if (start) {
          start_x = px;
          start_y = py;
        } else if (pt.s > 3.0 * o.resolution && std::hypot(px - start_x, py - start_y) < 0.6 * o.resolution) {
          closed = true;
          why = {BoundaryEnd::closed};
          ended = true;
          return false;
        }
        halves[half].push_back(std::move(tr));
        return true;
      });
      res.linearizations += r.work.linearizations;
      res.residual_evaluations += r.work.residual_evaluations;
      if (!ended)
        why = r.status == continuation::Status::finished ? End{BoundaryEnd::box} : End{BoundaryEnd::stopped, r.status};
      ends[half] = why;
    }

    // The end of a half, located exactly: on the box's edge in μ1, or at the junction with the
    // indicator whose sign change between the last point and the next made the traced one's
    // sign irrelevant. Returns the indicator of a junction (for a new seed).
    // A point on the traced level set meeting the second condition, from a guess; accepted
    // within `reach` of the point P it continues (not on another branch of the level set), with
    // P's sides.
    auto solve_point = [&](const SecondCondition& second, Eigen::VectorXd x, double a1, double a2, const Traced& P,
                           double reach, Traced& out) -> bool {
      if (!point_on_level_set(pp, second, x, a1, a2, corrector_tol, res.linearizations, res.residual_evaluations))
        return false;
      const auto [p1, p2] = pp.params(P.point.a_x, P.point.a_y);
      if (std::hypot(a1 - p1, a2 - p2) > reach + 1e-9) return false;
      if (a1 < m1_lo - tol_box || a1 > m1_hi + tol_box || a2 < m2_lo - tol_box || a2 > m2_hi + tol_box) return false;
      const auto [ax, ay] = pp.plane(a1, a2);
      out.x = x;
      try {
        out.ind = pp.indicators(x, a1, a2);
      } catch (const InvalidInput&) {
        return false;
      }
      out.point = {ax, ay, out.ind[seed.indicator].value_m};
      out.from = P.from;
      out.to = P.to;
      return true;
    };
    // Whether the other indicator's sign changes the curve's sides at P (a junction with its
    // level set), rather than only vanishing nearby.
    auto changes_sides = [&](const Traced& P, PatternIndicator other) {
      PatternIndicators flipped = P.ind;
      flipped[other].value_m = P.ind[other].value_m > 0 ? -1e-12 : 1e-12;
      return pattern_with(flipped, seed.indicator, -1e-12) != P.from ||
             pattern_with(flipped, seed.indicator, 1e-12) != P.to;
    };
    auto locate_between = [&](const Traced& P, const Traced& Q, bool to_box, Traced& out,
                              PatternIndicator& other) -> bool {
      const auto [p1, p2] = pp.params(P.point.a_x, P.point.a_y);
      const auto [q1, q2] = pp.params(Q.point.a_x, Q.point.a_y);
      SecondCondition second;
      double tau = 0.5;
      if (to_box) {
        const double edge = q1 > m1_hi ? m1_hi : m1_lo;
        if (!(std::abs(q1 - p1) > 0)) return false;
        tau = (edge - p1) / (q1 - p1);
        second = {SecondCondition::Kind::mu1, seed.indicator, edge};
      } else {
        double best = INFINITY;
        for (PatternIndicator j : kPatternIndicators) {
          if (j == seed.indicator) continue;
          const double vp = P.ind[j].value_m, vq = Q.ind[j].value_m;
          if (positive(P.ind[j]) == positive(Q.ind[j]) || !(vp != vq) || !changes_sides(P, j)) continue;
          const double t = vp / (vp - vq);
          if (t < best) {
            best = t;
            other = j;
          }
        }
        if (!std::isfinite(best)) return false;
        tau = std::clamp(best, 0.0, 1.0);
        second = {SecondCondition::Kind::indicator, other, 0.0};
      }
      Eigen::VectorXd x = P.x + tau * (Q.x - P.x);
      const double a1 = p1 + tau * (q1 - p1), a2 = p2 + tau * (q2 - p2);
      return solve_point(second, x, a1, a2, P, 1.5 * std::hypot(q1 - p1, q2 - p2), out);
    };
    auto add_junction_seed = [&](PatternIndicator other, const Traced& J) {
      seeds.push_back({other, -1, -1, false, J.x, J.point.a_x, J.point.a_y, false});
    };
    // The curve's end at a junction J, reached from P: the point of the level set 5e-5 short of
    // J toward P (a point solve at that μ1 or μ2, whichever changes more from J to P), so that
    // the solutions 1e-5 off it along the normal are on the curve's two sides, which they are
    // not at J itself, where a third pattern meets them. Where the boundaries meet at so small
    // an angle that they are not there yet (the offsets' patterns, predicted as side_patterns
    // does, differ from P's sides), 4 and 16 times farther.
    auto short_of = [&](const Traced& J, const Traced& P, Traced& out) -> bool {
      const auto [j1, j2] = pp.params(J.point.a_x, J.point.a_y);
      const auto [p1, p2] = pp.params(P.point.a_x, P.point.a_y);
      const double len = std::hypot(p1 - j1, p2 - j2);
      const bool along1 = std::abs(p1 - j1) >= std::abs(p2 - j2);
      for (double back : {5e-5, 2e-4, 8e-4}) {
        if (!(len > 2 * back)) break;
        const double tau = back / len;
        const SecondCondition at{along1 ? SecondCondition::Kind::mu1 : SecondCondition::Kind::mu2, seed.indicator,
                                 along1 ? j1 + tau * (p1 - j1) : j2 + tau * (p2 - j2)};
        Traced E;
        if (!solve_point(at, J.x + tau * (P.x - J.x), j1 + tau * (p1 - j1), j2 + tau * (p2 - j2), P, len, E)) break;
        const auto [e1, e2] = pp.params(E.point.a_x, E.point.a_y);
        Pattern from = E.from, to = E.to;
        if (side_patterns(pp, E.x, e1, e2, E.ind, from, to) && from == P.from && to == P.to) {
          out = E;
          return true;
        }
      }
      return false;  // no point near J with the curve's sides: the curve ends at P
    };
    for (int half = 0; half < 2; ++half) {
      if (halves[half].empty()) continue;
      const Traced& P = halves[half].back();
      Traced J;
      PatternIndicator other = seed.indicator;
      if (beyond[half]) {
        const bool to_box = ends[half].reason == BoundaryEnd::box;
        if (!locate_between(P, *beyond[half], to_box, J, other)) continue;
        if (to_box) {
          halves[half].push_back(J);
          continue;
        }
        add_junction_seed(other, J);
        Traced E;
        if (short_of(J, P, E)) halves[half].push_back(E);
      } else if (ends[half].reason == BoundaryEnd::stopped && ends[half].status == continuation::Status::step_too_small) {
        // The level set turns sharply here, typically at a junction with another indicator
        // whose level set passes within the smallest step: locate it from the last point.
        double smallest = INFINITY;
        for (PatternIndicator j : kPatternIndicators)
          if (j != seed.indicator && std::abs(P.ind[j].value_m) < smallest) {
            smallest = std::abs(P.ind[j].value_m);
            other = j;
          }
        const Traced last = P;
        const auto [p1, p2] = pp.params(last.point.a_x, last.point.a_y);
        if (smallest < 1e-5 && changes_sides(last, other) &&
            solve_point({SecondCondition::Kind::indicator, other, 0.0}, last.x, p1, p2, last, 0.5 * o.resolution, J)) {
          add_junction_seed(other, J);
          ends[half] = {BoundaryEnd::another_boundary};
          Traced E;
          if (short_of(J, last, E)) halves[half].push_back(E);
          continue;
        }
        if (seed.past_kink) continue;  // one restart per kink: no cascade of them
        // Not a junction: the level set may go on past a kink (where its attaining samples
        // change). Its points at a fixed μ1 or μ2 a fifth of the resolution away, on either
        // side, start traces of their own (those on a traced curve are skipped).
        const double delta = 0.2 * o.resolution;
        for (int c = 0; c < 4; ++c) {
          const bool along1 = c < 2;
          const double sg = c % 2 == 0 ? 1.0 : -1.0, s1 = p1 + (along1 ? sg * delta : 0.0),
                       s2 = p2 + (along1 ? 0.0 : sg * delta);
          Traced S;
          if (!solve_point({along1 ? SecondCondition::Kind::mu1 : SecondCondition::Kind::mu2, seed.indicator,
                            along1 ? s1 : s2},
                           last.x, s1, s2, last, 2.0 * delta, S))
            continue;
          const auto [q1, q2] = pp.params(S.point.a_x, S.point.a_y);
          // The same boundary on past the kink (as the V-shaped bottom of a region): the same sides.
          if (!side_patterns(pp, S.x, q1, q2, S.ind, S.from, S.to) || S.from != last.from || S.to != last.to) continue;
          seeds.push_back({seed.indicator, -1, -1, false, S.x, S.point.a_x, S.point.a_y, true});
        }
      }
    }

    if (closed) ends[0] = ends[1] = {BoundaryEnd::closed};
    std::vector<Traced> pts(halves[1].rbegin(), halves[1].rend());
    pts.insert(pts.end(), halves[0].begin(), halves[0].end());
    if (pts.size() < 2) continue;  // the start did not converge onto the boundary
    if (closed) pts.push_back(pts.front());
    // A junction start is replaced by the points short of it toward its neighbours, which have
    // their sides.
    {
      std::vector<Traced> kept;
      for (std::size_t k = 0; k < pts.size(); ++k) {
        if (!pts[k].junction) {
          kept.push_back(pts[k]);
          continue;
        }
        Traced E;
        if (k > 0 && short_of(pts[k], pts[k - 1], E)) {
          E.near_junction = true;
          kept.push_back(E);
        }
        if (k + 1 < pts.size() && short_of(pts[k], pts[k + 1], E)) {
          E.near_junction = true;
          kept.push_back(E);
        }
      }
      pts = std::move(kept);
    }
    // The points on a curve traced before (with the same sides): the segments between two
    // of them are left out below.
    for (Traced& t : pts) t.traced = on_traced(t.point.a_x, t.point.a_y, t.from, t.to, t.ind, seed.indicator) > 0;
    if (pts.size() < 2) continue;

    // One curve per stretch with the same patterns on its two sides. Where they change between
    // two points, the stretch ends at the junction there (located as above) and the next starts
    // from it; without one, at the first point with the other sides, so that no segment of the
    // traced level set is dropped.
    const std::size_t before = res.curves.size();
    BoundaryCurve curve;
    std::size_t first = 0;
    auto open_curve = [&](const Traced& t) {
      curve = BoundaryCurve{};
      curve.indicator = seed.indicator;
      curve.from = t.from;
      curve.to = t.to;
    };
    auto close_curve = [&](bool at_start_end, bool at_last_end) {
      const End first_end = at_start_end ? ends[1] : End{BoundaryEnd::another_boundary};
      const End last_end = at_last_end ? ends[0] : End{BoundaryEnd::another_boundary};
      curve.ends = {first_end.reason, last_end.reason};
      curve.stopped = {first_end.status, last_end.status};
      if (curve.points.size() >= 2 && curve.from != curve.to) res.curves.push_back(std::move(curve));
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
      PatternIndicator other = seed.indicator;
      if (A.near_junction && B.near_junction) {  // on either side of a junction start
        close_curve(first == 0, false);
        open_curve(B);
        curve.points.push_back(B.point);
      } else if (locate_between(A, B, false, J, other)) {
        Traced E;
        if (short_of(J, A, E)) curve.points.push_back(E.point);
        close_curve(first == 0, false);
        add_junction_seed(other, J);
        open_curve(B);
        if (short_of(J, B, E)) curve.points.push_back(E.point);
        curve.points.push_back(B.point);
      } else {
        curve.points.push_back(B.point);
        close_curve(first == 0, false);
        open_curve(B);
        curve.points.push_back(B.point);
      }
      first = k;
    }
    if (closed && !split) {
      curve.closed = true;
      curve.ends = {BoundaryEnd::closed, BoundaryEnd::closed};
      if (curve.points.size() >= 2 && curve.from != curve.to) res.curves.push_back(std::move(curve));
    } else {
      close_curve(first == 0, true);
    }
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
