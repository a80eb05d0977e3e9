#include "boundary_seed_trace.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "vfbeam/core/invalid_input.hpp"

#include "boundary_stitching.hpp"

namespace vfbeam::maps_detail {

SeedTrace::SeedTrace(CoupledProblem& problem, const BoundaryOptions& o, const PatternOptions& po, const Seed& seed,
                     BoundaryResult& res)
    : o_(o), res_(res), seed_(seed), from_grid_(seed.a >= 0),
      swapped_(from_grid_ && seed.vertical),  // μ1 runs along the pair
      pp_(problem, o, po, seed.indicator, swapped_), ls_(pp_), m1_lo_(swapped_ ? o.y_min : o.x_min),
      m1_hi_(swapped_ ? o.y_max : o.x_max), m2_lo_(swapped_ ? o.x_min : o.y_min), m2_hi_(swapped_ ? o.x_max : o.y_max) {}

bool SeedTrace::start_on_grid_line(const CoarseGrid& grid) {
  const Cell& A = grid.cell(seed_.a);
  const Cell& B = grid.cell(seed_.b);
  const double ax = grid.x_of(seed_.a), ay = grid.y_of(seed_.a), bx = grid.x_of(seed_.b), by = grid.y_of(seed_.b);
  const double va = A.indicators[seed_.indicator].value_m, vb = B.indicators[seed_.indicator].value_m;
  const double t = std::clamp(va / (va - vb), 0.0, 1.0);
  m1_ = swapped_ ? ay + t * (by - ay) : ax + t * (bx - ax);
  m2_ = swapped_ ? ax : ay;
  x0_ = t < 0.5 ? A.x : B.x;
  SecondCondition on_line{SecondCondition::Kind::mu2, seed_.indicator, m2_};
  if (!point_on_level_set(pp_, on_line, x0_, m1_, m2_, kCorrectorTol, res_.linearizations, res_.residual_evaluations))
    return false;
  // On the pair's segment of the grid line (not another crossing of the same line).
  const double s_lo = std::min(swapped_ ? ay : ax, swapped_ ? by : bx), s_hi = std::max(swapped_ ? ay : ax, swapped_ ? by : bx);
  const double margin = 0.1 * (s_hi - s_lo);
  if (m1_ < std::max(m1_lo_, s_lo - margin) - kTolBox || m1_ > std::min(m1_hi_, s_hi + margin) + kTolBox) return false;
  return true;
}

void SeedTrace::start_at_seed() {
  x0_ = seed_.x;
  m1_ = seed_.ax;
  m2_ = seed_.ay;
}

void SeedTrace::trace() {
  const Eigen::VectorXd X0 = ls_.pack(x0_, m1_);
  double start_x = NAN, start_y = NAN;
  for (int half = 0; half < 2 && !closed_; ++half) {
    int overlapping = 0;  // consecutive points on a traced curve
    continuation::Options eo;
    eo.lambda_min = m2_lo_;
    eo.lambda_max = m2_hi_;
    eo.initial_step = 0.5 * o_.resolution;
    eo.max_step = o_.resolution;
    // A step below 1/20 of the resolution fails the curve there: that is where a level set
    // turns sharply, at a junction with another indicator, which is then located by a point
    // solve (the end's point is within the smallest step of it).
    eo.min_step = 0.05 * o_.resolution;
    eo.corrector_tol = kCorrectorTol;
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
    const continuation::Result r = engine.run(ls_, X0, m2_, [&](const continuation::Point& pt) {
      const double q1 = continuation::LevelSetProblem::mu1(pt.x), q2 = pt.lambda;
      const auto [px, py] = pp_.plane(q1, q2);
      Traced tr;
      tr.point = {px, py, 0.0};
      tr.x = pt.x.head(pp_.size());
      try {
        tr.ind = pp_.indicators(tr.x, q1, q2);
      } catch (const InvalidInput&) {
        why = {BoundaryEnd::no_beam_section};
        ended = true;
        return false;
      }
      tr.point.indicator_m = tr.ind[seed_.indicator].value_m;
      if (q1 < m1_lo_ - kTolBox || q1 > m1_hi_ + kTolBox || q2 < m2_lo_ - kTolBox || q2 > m2_hi_ + kTolBox) {
        why = {BoundaryEnd::box};
        ended = true;
        beyond_[half] = std::move(tr);
        return false;
      }
      const bool start = pt.kind == continuation::PointKind::start;
      if (start && half == 1) return true;  // the first half has it
      if (start && !from_grid_ && !seed_.past_kink) {
        tr.junction = true;
      } else {
        if (!side_patterns(pp_, tr.x, q1, q2, tr.ind, tr.from, tr.to)) {
          why = {BoundaryEnd::no_beam_section};
          ended = true;
          return false;
        }
        if (tr.from == tr.to) {
          why = {BoundaryEnd::another_boundary};
          ended = true;
          beyond_[half] = std::move(tr);
          return false;
        }
        const int on = on_traced(res_.curves, px, py, tr.from, tr.to, tr.ind, seed_.indicator);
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
      } else if (pt.s > 3.0 * o_.resolution && std::hypot(px - start_x, py - start_y) < 0.6 * o_.resolution) {
        closed_ = true;
        why = {BoundaryEnd::closed};
        ended = true;
        return false;
      }
      halves_[half].push_back(std::move(tr));
      return true;
    });
    res_.linearizations += r.work.linearizations;
    res_.residual_evaluations += r.work.residual_evaluations;
    if (!ended)
      why = r.status == continuation::Status::finished ? End{BoundaryEnd::box} : End{BoundaryEnd::stopped, r.status};
    ends_[half] = why;
  }
}

bool SeedTrace::solve_point(const SecondCondition& second, Eigen::VectorXd x, double a1, double a2, const Traced& P,
                            double reach, Traced& out) {
  if (!point_on_level_set(pp_, second, x, a1, a2, kCorrectorTol, res_.linearizations, res_.residual_evaluations))
    return false;
  const auto [p1, p2] = pp_.params(P.point.a_x, P.point.a_y);
  if (std::hypot(a1 - p1, a2 - p2) > reach + 1e-9) return false;
  if (a1 < m1_lo_ - kTolBox || a1 > m1_hi_ + kTolBox || a2 < m2_lo_ - kTolBox || a2 > m2_hi_ + kTolBox) return false;
  const auto [ax, ay] = pp_.plane(a1, a2);
  out.x = x;
  try {
    out.ind = pp_.indicators(x, a1, a2);
  } catch (const InvalidInput&) {
    return false;
  }
  out.point = {ax, ay, out.ind[seed_.indicator].value_m};
  out.from = P.from;
  out.to = P.to;
  return true;
}

bool SeedTrace::changes_sides(const Traced& P, PatternIndicator other) const {
  PatternIndicators flipped = P.ind;
  flipped[other].value_m = P.ind[other].value_m > 0 ? -1e-12 : 1e-12;
  return pattern_with(flipped, seed_.indicator, -1e-12) != P.from ||
         pattern_with(flipped, seed_.indicator, 1e-12) != P.to;
}

bool SeedTrace::locate_between(const Traced& P, const Traced& Q, bool to_box, Traced& out, PatternIndicator& other) {
  const auto [p1, p2] = pp_.params(P.point.a_x, P.point.a_y);
  const auto [q1, q2] = pp_.params(Q.point.a_x, Q.point.a_y);
  SecondCondition second;
  double tau = 0.5;
  if (to_box) {
    const double edge = q1 > m1_hi_ ? m1_hi_ : m1_lo_;
    if (!(std::abs(q1 - p1) > 0)) return false;
    tau = (edge - p1) / (q1 - p1);
    second = {SecondCondition::Kind::mu1, seed_.indicator, edge};
  } else {
    double best = INFINITY;
    for (PatternIndicator j : kPatternIndicators) {
      if (j == seed_.indicator) continue;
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
}

void SeedTrace::add_junction_seed(std::vector<Seed>& seeds, PatternIndicator other, const Traced& J) {
  seeds.push_back({other, -1, -1, false, J.x, J.point.a_x, J.point.a_y, false});
}

bool SeedTrace::short_of(const Traced& J, const Traced& P, Traced& out) {
  const auto [j1, j2] = pp_.params(J.point.a_x, J.point.a_y);
  const auto [p1, p2] = pp_.params(P.point.a_x, P.point.a_y);
  const double len = std::hypot(p1 - j1, p2 - j2);
  const bool along1 = std::abs(p1 - j1) >= std::abs(p2 - j2);
  for (double back : {5e-5, 2e-4, 8e-4}) {
    if (!(len > 2 * back)) break;
    const double tau = back / len;
    const SecondCondition at{along1 ? SecondCondition::Kind::mu1 : SecondCondition::Kind::mu2, seed_.indicator,
                             along1 ? j1 + tau * (p1 - j1) : j2 + tau * (p2 - j2)};
    Traced E;
    if (!solve_point(at, J.x + tau * (P.x - J.x), j1 + tau * (p1 - j1), j2 + tau * (p2 - j2), P, len, E)) break;
    const auto [e1, e2] = pp_.params(E.point.a_x, E.point.a_y);
    Pattern from = E.from, to = E.to;
    if (side_patterns(pp_, E.x, e1, e2, E.ind, from, to) && from == P.from && to == P.to) {
      out = E;
      return true;
    }
  }
  return false;  // no point near J with the curve's sides: the curve ends at P
}

void SeedTrace::locate_ends(std::vector<Seed>& seeds) {
  for (int half = 0; half < 2; ++half) {
    if (halves_[half].empty()) continue;
    const Traced& P = halves_[half].back();
    Traced J;
    PatternIndicator other = seed_.indicator;
    if (beyond_[half]) {
      const bool to_box = ends_[half].reason == BoundaryEnd::box;
      if (!locate_between(P, *beyond_[half], to_box, J, other)) continue;
      if (to_box) {
        halves_[half].push_back(J);
        continue;
      }
      add_junction_seed(seeds, other, J);
      Traced E;
      if (short_of(J, P, E)) halves_[half].push_back(E);
    } else if (ends_[half].reason == BoundaryEnd::stopped && ends_[half].status == continuation::Status::step_too_small) {
      // The level set turns sharply here, typically at a junction with another indicator
      // whose level set passes within the smallest step: locate it from the last point.
      double smallest = INFINITY;
      for (PatternIndicator j : kPatternIndicators)
        if (j != seed_.indicator && std::abs(P.ind[j].value_m) < smallest) {
          smallest = std::abs(P.ind[j].value_m);
          other = j;
        }
      const Traced last = P;
      const auto [p1, p2] = pp_.params(last.point.a_x, last.point.a_y);
      if (smallest < 1e-5 && changes_sides(last, other) &&
          solve_point({SecondCondition::Kind::indicator, other, 0.0}, last.x, p1, p2, last, 0.5 * o_.resolution, J)) {
        add_junction_seed(seeds, other, J);
        ends_[half] = {BoundaryEnd::another_boundary};
        Traced E;
        if (short_of(J, last, E)) halves_[half].push_back(E);
        continue;
      }
      if (seed_.past_kink) continue;  // one restart per kink: no cascade of them
      // Not a junction: the level set may go on past a kink (where its attaining samples
      // change). Its points at a fixed μ1 or μ2 a fifth of the resolution away, on either
      // side, start traces of their own (those on a traced curve are skipped).
      const double delta = 0.2 * o_.resolution;
      for (int c = 0; c < 4; ++c) {
        const bool along1 = c < 2;
        const double sg = c % 2 == 0 ? 1.0 : -1.0, s1 = p1 + (along1 ? sg * delta : 0.0),
                     s2 = p2 + (along1 ? 0.0 : sg * delta);
        Traced S;
        if (!solve_point({along1 ? SecondCondition::Kind::mu1 : SecondCondition::Kind::mu2, seed_.indicator,
                          along1 ? s1 : s2},
                         last.x, s1, s2, last, 2.0 * delta, S))
          continue;
        const auto [q1, q2] = pp_.params(S.point.a_x, S.point.a_y);
        // The same boundary on past the kink (as the V-shaped bottom of a region): the same sides.
        if (!side_patterns(pp_, S.x, q1, q2, S.ind, S.from, S.to) || S.from != last.from || S.to != last.to) continue;
        seeds.push_back({seed_.indicator, -1, -1, false, S.x, S.point.a_x, S.point.a_y, true});
      }
    }
  }
}

std::vector<Traced> SeedTrace::polyline() {
  if (closed_) ends_[0] = ends_[1] = {BoundaryEnd::closed};
  std::vector<Traced> pts(halves_[1].rbegin(), halves_[1].rend());
  pts.insert(pts.end(), halves_[0].begin(), halves_[0].end());
  if (pts.size() < 2) return {};  // the start did not converge onto the boundary
  if (closed_) pts.push_back(pts.front());
  // A junction start is replaced by the points short of it toward its neighbours, which have
  // their sides.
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
  return kept;
}

}  // namespace vfbeam::maps_detail
