#include "vfbeam/solvers/boundary_tracing.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "vfbeam/continuation/engine.hpp"
#include "vfbeam/continuation/level_set.hpp"
#include "vfbeam/core/invalid_input.hpp"
#include "vfbeam/solvers/coupled_branch.hpp"

namespace vfbeam {

void BoundaryOptions::validate() const {
  auto check_muscles = [](const char* field, const std::vector<int>& m) {
    if (m.empty()) throw InvalidInput(field, "must name at least one muscle (lca, ia, pca, ct, ta)");
    for (std::size_t i = 0; i < m.size(); ++i) {
      require_in_closed(field, m[i], 0, 4);
      for (std::size_t j = 0; j < i; ++j)
        if (m[i] == m[j]) throw InvalidInput(field, "names a muscle twice");
    }
  };
  check_muscles("x_muscles", x_muscles);
  check_muscles("y_muscles", y_muscles);
  for (int a : x_muscles)
    for (int b : y_muscles)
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
  for (int m : o.x_muscles) a.muscle(m) = a_x;
  for (int m : o.y_muscles) a.muscle(m) = a_y;
  return a;
}

namespace {

Activations direction_of(const std::vector<int>& muscles) {
  Activations d;
  for (int m : muscles) d.muscle(m) = 1.0;
  return d;
}

/// The coupled problem in the activation plane with one pattern indicator: the parameters
/// (μ1, μ2) are (a_x, a_y), or (a_y, a_x) when `swapped`.
class PlaneProblem : public continuation::TwoParameterProblem {
public:
  PlaneProblem(CoupledProblem& p, const BoundaryOptions& o, const PatternOptions& po, PatternIndicator indicator,
               bool swapped)
      : p_(p), o_(o), po_(po), indicator_(indicator), swapped_(swapped),
        d1_(direction_of(swapped ? o.y_muscles : o.x_muscles)), d2_(direction_of(swapped ? o.x_muscles : o.y_muscles)) {}

  /// (a_x, a_y) of (μ1, μ2).
  std::pair<double, double> plane(double m1, double m2) const { return swapped_ ? std::pair{m2, m1} : std::pair{m1, m2}; }

  int size() const override { return p_.size(); }
  void residual(const Eigen::VectorXd& x, double m1, double m2, Eigen::VectorXd& F) override {
    set(m1, m2);
    p_.residual(x, 0.0, F);
  }
  double residual_norm(const Eigen::VectorXd& F) const override { return p_.residual_norm(F); }
  double indicator(const Eigen::VectorXd& x, double m1, double m2) override {
    try {
      return indicators(x, m1, m2)[indicator_].value_m;
    } catch (const InvalidInput&) {
      return NAN;  // a trial state without a beam section (a wild predictor): a failed step
    }
  }
  double indicator_scale() const override { return 1e-4; }  // the closure threshold's size
  bool linearize(const Eigen::VectorXd& x, double m1, double m2) override {
    set(m1, m2);
    const bool ok = p_.linearize(x, 0.0);
    p_.activation_derivative(d1_, F1_);
    p_.activation_derivative(d2_, F2_);
    // The samples attaining the indicator at x, frozen: their gradient (semi-smooth Newton).
    gx_.setZero(size());
    try {
      const IndicatorValue v = indicators(x, m1, m2)[indicator_];
      Eigen::VectorXd g;
      for (int t = 0; t < 2; ++t)
        if (v.sample[t] >= 0) {
          p_.sample_gap_gradient(x, 0.0, v.sample[t], g);
          gx_ += v.coefficient[t] * g;
        }
    } catch (const InvalidInput&) {
      gx_.setConstant(NAN);
    }
    return ok && gx_.allFinite();
  }
  void parameter_derivatives(Eigen::VectorXd& F1, Eigen::VectorXd& F2) override {
    F1 = F1_;
    F2 = F2_;
  }
  void indicator_gradient(Eigen::VectorXd& gx, double& g1, double& g2) override {
    gx = gx_;
    g1 = g2 = 0.0;  // the gap samples depend on the activations only through the state
  }
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& y) override { p_.solve(b, y); }
  bool jacobian(Eigen::SparseMatrix<double>& J) override { return p_.jacobian(J); }
  /// The state counts 100 times less than in a sweep, so that steps are measured in activation.
  Eigen::VectorXd weights() const override { return 0.01 * p_.weights(); }

  PatternIndicators indicators(const Eigen::VectorXd& x, double m1, double m2) {
    set(m1, m2);
    const BeamSolution shape = p_.shape(x, 0.0);
    return pattern_indicators(shape.pattern_s, shape.pattern_gap_m, po_);
  }

private:
  CoupledProblem& p_;
  const BoundaryOptions& o_;
  PatternOptions po_;
  PatternIndicator indicator_;
  bool swapped_;
  Activations d1_, d2_;
  Eigen::VectorXd F1_, F2_, gx_;
  double m1_ = NAN, m2_ = NAN;
  void set(double m1, double m2) {
    if (m1 == m1_ && m2 == m2_) return;
    m1_ = m1;
    m2_ = m2;
    const auto [ax, ay] = plane(m1, m2);
    const Activations a = plane_activations(o_, ax, ay);
    p_.set_path({a, a});
  }
};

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

struct Cell {
  bool ok = false;
  Pattern pattern = Pattern::open;
  PatternIndicators indicators;
  Eigen::VectorXd x;
};

}  // namespace

BoundaryResult trace_boundaries(const CoupledSettings& settings, const BoundaryOptions& o,
                                const std::function<bool(const std::string&)>& progress) {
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
    res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return res;
  };
  auto stopped = [&](const std::string& line) {
    if (progress && !progress(line)) {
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
  // between them changes the pattern.
  struct Seed {
    int a, b;
    PatternIndicator indicator;
    bool vertical;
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
          if (matters) seeds.push_back({j * n + i, jj * n + ii, k, vertical});
        }
      }

  auto covered = [&](const Seed& s) {
    const double ax = res.grid_x[s.a % n], ay = res.grid_y[s.a / n], bx = res.grid_x[s.b % n], by = res.grid_y[s.b / n];
    for (const BoundaryCurve& c : res.curves) {
      if (c.indicator != s.indicator) continue;
      for (std::size_t k = 1; k < c.points.size(); ++k)
        if (segments_cross(c.points[k - 1].a_x, c.points[k - 1].a_y, c.points[k].a_x, c.points[k].a_y, ax, ay, bx, by))
          return true;
    }
    return false;
  };

  const double tol_box = 1e-12;
  for (const Seed& seed : seeds) {
    if (covered(seed)) continue;
    const Cell& A = cells[static_cast<std::size_t>(seed.a)];
    const Cell& B = cells[static_cast<std::size_t>(seed.b)];
    const bool swapped = seed.vertical;  // μ1 runs along the pair
    PlaneProblem pp(problem, o, settings.pattern, seed.indicator, swapped);
    continuation::LevelSetProblem ls(pp);
    const double ax = res.grid_x[seed.a % n], ay = res.grid_y[seed.a / n], bx = res.grid_x[seed.b % n],
                 by = res.grid_y[seed.b / n];
    const double va = A.indicators[seed.indicator].value_m, vb = B.indicators[seed.indicator].value_m;
    const double t = std::clamp(va / (va - vb), 0.0, 1.0);
    const double m1 = swapped ? ay + t * (by - ay) : ax + t * (bx - ax);
    const double m2 = swapped ? ax : ay;
    const double m1_lo = swapped ? o.y_min : o.x_min, m1_hi = swapped ? o.y_max : o.x_max;
    const Eigen::VectorXd X0 = ls.pack(t < 0.5 ? A.x : B.x, m1);

    struct Traced {
      BoundaryPoint point;
      Pattern from, to;
      Eigen::VectorXd X;  // the augmented state (x, μ1) at μ2 = lambda
      double lambda;
    };
    std::vector<Traced> halves[2];
    std::string ends[2];
    bool closed = false;
    double start_x = NAN, start_y = NAN;
    for (int half = 0; half < 2 && !closed; ++half) {
      continuation::Options eo;
      eo.lambda_min = swapped ? o.x_min : o.y_min;
      eo.lambda_max = swapped ? o.x_max : o.y_max;
      eo.initial_step = 0.5 * o.resolution;
      eo.max_step = o.resolution;
      eo.min_step = 1e-6;
      eo.corrector_tol = 1e-9;
      eo.max_corrector_iterations = 15;
      eo.target_corrector_iterations = 5;
      eo.event_tol = 1e-7;
      eo.max_points = 100000;
      eo.direction = half == 0 ? +1 : -1;
      continuation::Engine engine(eo);
      std::string why;
      const continuation::Result r = engine.run(ls, X0, m2, [&](const continuation::Point& pt) {
        const double q1 = continuation::LevelSetProblem::mu1(pt.x), q2 = pt.lambda;
        const auto [px, py] = pp.plane(q1, q2);
        if (q1 < m1_lo - tol_box || q1 > m1_hi + tol_box || q2 < eo.lambda_min - tol_box || q2 > eo.lambda_max + tol_box) {
          why = "box";
          return false;
        }
        PatternIndicators ind;
        try {
          ind = pp.indicators(pt.x.head(pp.size()), q1, q2);
        } catch (const InvalidInput&) {
          why = "no beam section";
          return false;
        }
        const Pattern from = pattern_with(ind, seed.indicator, -1e-12), to = pattern_with(ind, seed.indicator, 1e-12);
        if (from == to) {
          why = "another boundary";
          return false;
        }
        if (pt.kind == continuation::PointKind::start) {
          start_x = px;
          start_y = py;
          if (half == 1) return true;  // the first half has it
        } else if (pt.s > 3.0 * o.resolution && std::hypot(px - start_x, py - start_y) < 0.6 * o.resolution) {
          closed = true;
          why = "closed";
          return false;
        }
        halves[half].push_back({{px, py, ind[seed.indicator].value_m}, from, to, pt.x, q2});
        return true;
      });
      res.linearizations += r.work.linearizations;
      res.residual_evaluations += r.work.residual_evaluations;
      if (why.empty()) why = r.status == continuation::Status::finished ? "box" : std::string(continuation::to_string(r.status));
      ends[half] = why;
    }
    std::vector<Traced> pts(halves[1].rbegin(), halves[1].rend());
    pts.insert(pts.end(), halves[0].begin(), halves[0].end());
    if (pts.size() < 2) continue;  // the start did not converge onto the boundary
    if (closed) pts.push_back(pts.front());
    // The patterns on the two sides, from the solution a small step η off the curve along the
    // normal of the level set: n ∝ ∇_μ g with dg/dμ_i = g_x · dx/dμ_i, dx/dμ_i = −F_x⁻¹ F_μi
    // (one linearisation and two solves per point), the state at μ ± η n predicted to first
    // order (error O(η²)). This is what point solves at ±η give, also where a second indicator
    // is near zero and the signs at the point itself are ambiguous.
    constexpr double eta = 1e-5;
    std::vector<Traced> labelled;
    for (Traced& t : pts) {
      ++res.linearizations;
      if (!ls.linearize(t.X, t.lambda)) {
        labelled.push_back(t);
        continue;
      }
      Eigen::VectorXd F1, F2, gx, d1, d2;
      double g1 = 0, g2 = 0;
      pp.parameter_derivatives(F1, F2);
      pp.indicator_gradient(gx, g1, g2);
      pp.solve(-F1, d1);
      pp.solve(-F2, d2);
      const double n1 = gx.dot(d1) + g1, n2 = gx.dot(d2) + g2, nn = std::hypot(n1, n2);
      if (!(nn > 0) || !std::isfinite(nn)) {
        labelled.push_back(t);
        continue;
      }
      const int ns = pp.size();
      const double q1 = continuation::LevelSetProblem::mu1(t.X);
      Pattern side[2] = {t.from, t.to};
      bool ok = true;
      for (int k = 0; k < 2 && ok; ++k) {
        const double sg = k == 0 ? -1.0 : 1.0;
        const double e1 = sg * eta * n1 / nn, e2 = sg * eta * n2 / nn;
        const Eigen::VectorXd xs = t.X.head(ns) + e1 * d1 + e2 * d2;
        try {
          side[k] = pattern_of(pp.indicators(xs, q1 + e1, t.lambda + e2));
        } catch (const InvalidInput&) {
          ok = false;
        }
      }
      if (ok) {
        t.from = side[0];
        t.to = side[1];
      }
      if (t.from != t.to) labelled.push_back(t);  // a point whose sides agree is on no boundary
    }
    pts = std::move(labelled);
    if (pts.size() < 2) continue;
    // One curve per stretch with the same patterns on its two sides: where they change, the
    // level set goes on but the boundary there is another one (another pair of patterns).
    std::size_t first = 0;
    const std::size_t before = res.curves.size();
    for (std::size_t k = 1; k <= pts.size(); ++k) {
      if (k < pts.size() && pts[k].from == pts[first].from && pts[k].to == pts[first].to) continue;
      BoundaryCurve curve;
      curve.indicator = seed.indicator;
      curve.from = pts[first].from;
      curve.to = pts[first].to;
      // The stretch ends at the first point with other sides, which the next stretch starts
      // from: no segment of the traced level set is dropped.
      for (std::size_t m = first; m < std::min(k + 1, pts.size()); ++m) curve.points.push_back(pts[m].point);
      const bool whole = first == 0 && k == pts.size();
      curve.closed = closed && whole;
      curve.end = curve.closed ? "closed"
                               : (first == 0 ? ends[1] : std::string("another boundary")) + " / " +
                                     (k == pts.size() ? ends[0] : std::string("another boundary"));
      first = k;
      if (curve.points.size() >= 2) res.curves.push_back(std::move(curve));
    }
    if (res.curves.size() == before) continue;
    if (stopped("curve " + std::to_string(res.curves.size()) + " (" + to_string(seed.indicator) + "): " +
                std::to_string(res.curves.back().points.size()) + " points"))
      return finish();
  }
  res.status = SolverStatus::converged;
  res.message = std::to_string(res.curves.size()) + " boundary curves from " + std::to_string(seeds.size()) +
                " pattern changes between neighbouring cells of the " + std::to_string(n) + " x " + std::to_string(n) +
                " grid";
  return finish();
}

}  // namespace vfbeam
