#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <functional>
#include <thread>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include "vfbeam/continuation/engine.hpp"

using namespace vfbeam::continuation;

namespace {

/// A small dense problem defined by F(x, λ), F_x and F_λ.
class DenseProblem : public Problem {
public:
  using Fn = std::function<Eigen::VectorXd(const Eigen::VectorXd&, double)>;
  using Jn = std::function<Eigen::MatrixXd(const Eigen::VectorXd&, double)>;
  DenseProblem(int n, Fn f, Jn fx, Fn fl) : n_(n), f_(std::move(f)), fx_(std::move(fx)), fl_(std::move(fl)) {}
  int size() const override { return n_; }
  void residual(const Eigen::VectorXd& x, double l, Eigen::VectorXd& F) override { F = f_(x, l); }
  bool linearize(const Eigen::VectorXd& x, double l) override {
    J_ = fx_(x, l);
    Fl_ = fl_(x, l);
    lu_.compute(J_);
    ++linearizations;
    return lu_.isInvertible();  // a singular F_x sends the engine to its fallback
  }
  void parameter_derivative(Eigen::VectorXd& Fl) override { Fl = Fl_; }
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& y) override { y = lu_.solve(b); }
  bool jacobian(Eigen::SparseMatrix<double>& J) override {
    J = J_.sparseView();
    return true;
  }
  int linearizations = 0;

private:
  int n_;
  Fn f_;
  Jn fx_;
  Fn fl_;
  Eigen::MatrixXd J_;
  Eigen::VectorXd Fl_;
  Eigen::FullPivLU<Eigen::MatrixXd> lu_;
};

Eigen::VectorXd v1(double a) { return Eigen::VectorXd::Constant(1, a); }
Eigen::MatrixXd m1(double a) { return Eigen::MatrixXd::Constant(1, 1, a); }

DenseProblem cubic() {  // x³ − 3x − λ = 0: folds at (x, λ) = (−1, 2) and (1, −2)
  return DenseProblem(
      1, [](const Eigen::VectorXd& x, double l) { return v1(x[0] * x[0] * x[0] - 3 * x[0] - l); },
      [](const Eigen::VectorXd& x, double) { return m1(3 * x[0] * x[0] - 3); },
      [](const Eigen::VectorXd&, double) { return v1(-1.0); });
}

}  // namespace

TEST_CASE("circle x^2 + lambda^2 = 1: the fold at lambda = 1 is found and located", "[continuation]") {
  DenseProblem p(
      1, [](const Eigen::VectorXd& x, double l) { return v1(x[0] * x[0] + l * l - 1); },
      [](const Eigen::VectorXd& x, double) { return m1(2 * x[0]); },
      [](const Eigen::VectorXd&, double l) { return v1(2 * l); });
  Options o;
  o.lambda_min = -0.5;
  o.lambda_max = 2.0;
  o.max_step = 0.1;
  o.predictor = GENERATE(Predictor::tangent, Predictor::secant, Predictor::cubic);
  o.chord_newton = GENERATE(false, true);
  INFO("predictor " << static_cast<int>(o.predictor) << " chord " << o.chord_newton);
  Engine e(o);
  const Result r = e.run(p, v1(1.02), 0.0);  // an approximate start: corrected first
  REQUIRE(r.status == Status::finished);    // leaves through λ = −0.5 on the lower half
  int folds = 0;
  for (const Point& pt : r.points) {
    CHECK(std::abs(pt.x[0] * pt.x[0] + pt.lambda * pt.lambda - 1) < 1e-8);
    if (pt.kind == PointKind::fold) {
      ++folds;
      CHECK(pt.lambda == Approx(1.0).margin(1e-6));
      CHECK(std::abs(pt.x[0]) < 2e-3);
      CHECK(std::abs(pt.tangent_lambda) < 2e-3);
    }
  }
  CHECK(folds == 1);
  CHECK(r.points.back().lambda == Approx(-0.5));
  CHECK(r.points.back().x[0] < 0);  // came back along the other half
}

TEST_CASE("cubic with two folds: both are located and the branch is followed through", "[continuation]") {
  DenseProblem p = cubic();
  Options o;
  o.lambda_min = -10;
  o.lambda_max = 10;
  o.max_step = 0.2;
  o.event_tol = 1e-8;
  o.predictor = GENERATE(Predictor::tangent, Predictor::secant, Predictor::cubic);
  o.chord_newton = GENERATE(false, true);
  INFO("predictor " << static_cast<int>(o.predictor) << " chord " << o.chord_newton);
  Engine e(o);
  const Result r = e.run(p, v1(-2.5), -8.125);
  REQUIRE(r.status == Status::finished);
  std::vector<double> fold_lambdas;
  for (const Point& pt : r.points) {
    CHECK(std::abs(pt.x[0] * pt.x[0] * pt.x[0] - 3 * pt.x[0] - pt.lambda) < 1e-8);
    if (pt.kind == PointKind::fold) fold_lambdas.push_back(pt.lambda);
  }
  REQUIRE(fold_lambdas.size() == 2);
  CHECK(fold_lambdas[0] == Approx(2.0).margin(1e-7));
  CHECK(fold_lambdas[1] == Approx(-2.0).margin(1e-7));
  CHECK(r.points.back().lambda == Approx(10.0));
  CHECK(r.points.back().x[0] > 1.0);
}

TEST_CASE("tangent matches finite differences of the branch", "[continuation]") {
  DenseProblem p = cubic();
  Engine e(Options{});
  for (double x : {-2.0, -1.3, 0.2, 0.9, 1.7}) {
    const double l = x * x * x - 3 * x;
    Eigen::VectorXd tx;
    double tl = 0;
    REQUIRE(e.tangent(p, v1(x), l, v1(0.0), 1.0, tx, tl));
    // Parameterise the branch by x: (x, λ(x)); the tangent is ∝ (1, λ'(x)), oriented with +λ.
    const double h = 1e-6;
    const double dl = ((x + h) * (x + h) * (x + h) - 3 * (x + h) - ((x - h) * (x - h) * (x - h) - 3 * (x - h))) / (2 * h);
    double fx = 1.0, fl = dl;
    const double nrm = std::hypot(fx, fl);
    fx /= nrm;
    fl /= nrm;
    if (fl < 0) { fx = -fx; fl = -fl; }
    CHECK(tx[0] == Approx(fx).margin(1e-8));
    CHECK(tl == Approx(fl).margin(1e-8));
  }
}

TEST_CASE("linear problem: exact points, requested outputs and events located to tolerance", "[continuation]") {
  Eigen::MatrixXd A(3, 3);
  A << 4, 1, 0, 1, 3, 1, 0, 1, 2;
  const Eigen::Vector3d b(1, 2, 3);
  const Eigen::VectorXd sol = A.ldlt().solve(b);  // x(λ) = λ A⁻¹ b
  DenseProblem p(
      3, [&](const Eigen::VectorXd& x, double l) { return Eigen::VectorXd(A * x - l * b); },
      [&](const Eigen::VectorXd&, double) { return A; },
      [&](const Eigen::VectorXd&, double) { return Eigen::VectorXd(-b); });
  Options o;
  o.output_at = {0.0, 0.25, 0.5, 0.8, 1.0};
  o.event_tol = 1e-10;
  o.max_step = 0.3;
  Engine e(o);
  const double threshold = 0.37 * sol[2];  // x_2 crosses it at λ = 0.37
  e.add_event(ContinuousEvent{"x2", [&](const Eigen::VectorXd& x, double) { return x[2] - threshold; }});
  e.add_event(LabelEvent{"half", [](const Eigen::VectorXd&, double l) { return l > 0.6 ? 1 : 0; }});
  const Result r = e.run(p, Eigen::VectorXd::Zero(3), 0.0);
  REQUIRE(r.status == Status::finished);
  std::vector<double> requested;
  int events = 0;
  double last_s = -1;
  for (const Point& pt : r.points) {
    CHECK((pt.x - pt.lambda * sol).norm() < 1e-12);
    CHECK(pt.s >= last_s);  // points are in branch order
    last_s = pt.s;
    if (pt.requested) requested.push_back(pt.lambda);
    CHECK(pt.requested == (pt.kind == PointKind::requested || std::abs(pt.lambda) < 1e-14 ||
                           (pt.kind == PointKind::end && std::abs(pt.lambda - 1.0) < 1e-14)));
    CHECK(pt.event.has_value() == (pt.kind == PointKind::event));
    if (pt.kind == PointKind::event) {
      ++events;
      const Event& ev = *pt.event;
      CHECK(ev.lambda == pt.lambda);
      CHECK(!ev.in_jump);
      CHECK(std::abs(ev.lambda - ev.lambda_before) <= o.event_tol);
      if (ev.kind == EventKind::sign_change) {
        CHECK(ev.detector == 0);
        CHECK(pt.lambda == Approx(0.37).margin(1e-9));
        CHECK(ev.from == -1);
        CHECK(ev.to == 1);
      } else {
        REQUIRE(ev.kind == EventKind::label_change);
        CHECK(ev.detector == 0);
        CHECK(pt.lambda == Approx(0.6).margin(1e-9));
        CHECK(pt.lambda > 0.6);  // reported on the side of the new label
        CHECK(ev.from == 0);
        CHECK(ev.to == 1);
      }
    }
  }
  CHECK(events == 2);
  REQUIRE(requested.size() == 5);
  for (std::size_t i = 0; i < requested.size(); ++i) CHECK(requested[i] == o.output_at[i]);
}

TEST_CASE("the fallback solves the bordered system exactly at a fold", "[continuation]") {
  DenseProblem p(
      1, [](const Eigen::VectorXd& x, double l) { return v1(x[0] * x[0] + l * l - 1); },
      [](const Eigen::VectorXd& x, double) { return m1(2 * x[0]); },
      [](const Eigen::VectorXd&, double l) { return v1(2 * l); });
  Engine e(Options{});
  Eigen::VectorXd tx;
  double tl = 0;
  // At the fold F_x = 0: block elimination is impossible, the bordered matrix is regular.
  REQUIRE(e.tangent(p, v1(0.0), 1.0, v1(-1.0), 0.0, tx, tl));
  CHECK(std::abs(tl) < 1e-14);
  CHECK(tx[0] == Approx(-1.0));
}

TEST_CASE("invalid options are rejected, a failing start is a status", "[continuation]") {
  Options bad;
  bad.lambda_min = 1;
  bad.lambda_max = 0;
  CHECK_THROWS_AS(Engine(bad), std::invalid_argument);
  DenseProblem p(
      1, [](const Eigen::VectorXd& x, double) { return v1(x[0] * x[0] + 1); },  // no real root
      [](const Eigen::VectorXd& x, double) { return m1(2 * x[0]); },
      [](const Eigen::VectorXd&, double) { return v1(0.0); });
  Engine e(Options{});
  CHECK(e.run(p, v1(0.5), 0.0).status == Status::start_failed);
}

TEST_CASE("the cubic predictor needs fewer corrector iterations than the tangent predictor", "[continuation]") {
  // x³ − 3x − λ = 0 on its upper sheet, away from the folds: a curved, smooth branch.
  DenseProblem p = cubic();
  auto work = [&](Predictor pred) {
    Options o;
    o.lambda_min = -10;
    o.lambda_max = 50;
    o.max_step = 0.5;
    o.initial_step = 0.5;
    o.predictor = pred;
    Engine e(o);
    const Result r = e.run(p, v1(2.2), 2.2 * 2.2 * 2.2 - 3 * 2.2);
    REQUIRE(r.status == Status::finished);
    for (const Point& pt : r.points) CHECK(std::abs(pt.x[0] * pt.x[0] * pt.x[0] - 3 * pt.x[0] - pt.lambda) < 1e-8);
    return static_cast<double>(r.work.residual_evaluations) / static_cast<double>(r.points.size());
  };
  const double tangent = work(Predictor::tangent), cubic_work = work(Predictor::cubic);
  INFO("residuals per point: tangent " << tangent << ", cubic " << cubic_work);
  CHECK(cubic_work < tangent);
}

TEST_CASE("a cycling corrector gives up after max_stalled_iterations", "[continuation]") {
  // f(x) = sign(x) sqrt|x|: Newton maps x to −x, the residual never falls.
  DenseProblem p(
      1, [](const Eigen::VectorXd& x, double) { return v1(std::copysign(std::sqrt(std::abs(x[0])), x[0])); },
      [](const Eigen::VectorXd& x, double) { return m1(0.5 / std::sqrt(std::abs(x[0]))); },
      [](const Eigen::VectorXd&, double) { return v1(0.0); });
  for (int stalled : {1, 3, 6}) {
    Options o;
    o.max_corrector_iterations = 40;
    o.max_stalled_iterations = stalled;
    Engine e(o);
    const Result r = e.run(p, v1(0.25), 0.0);
    CHECK(r.status == Status::start_failed);
    CHECK(r.work.residual_evaluations == stalled + 1);  // the first residual, then `stalled` without progress
  }
  // f(x) = sign(x)|x|^0.51: Newton maps x to −0.96 x, the residual creeps down by 2 % per
  // iteration (it would take some 1000 to converge); that is no progress either.
  DenseProblem creep(
      1, [](const Eigen::VectorXd& x, double) { return v1(std::copysign(std::pow(std::abs(x[0]), 0.51), x[0])); },
      [](const Eigen::VectorXd& x, double) { return m1(0.51 * std::pow(std::abs(x[0]), -0.49)); },
      [](const Eigen::VectorXd&, double) { return v1(0.0); });
  Options o;
  o.max_corrector_iterations = 40;
  o.max_stalled_iterations = 3;
  Engine e(o);
  const Result r = e.run(creep, v1(0.25), 0.0);
  CHECK(r.status == Status::start_failed);
  CHECK(r.work.residual_evaluations == 4);
  Options bad;
  bad.max_stalled_iterations = 0;
  CHECK_THROWS_WITH(Engine(bad), Catch::Contains("max_stalled_iterations"));
}

namespace {

/// x + k·H(x) = λ − λ0 (H(x) = 1 for x > 0, else 0): the branch x = λ − λ0 ends at (0, λ0),
/// there is no root for λ0 < λ ≤ λ0 + k, and the branch x = λ − λ0 − k starts there: a
/// discontinuity of F. With k > √2 max_step Newton cycles between the two pieces on every
/// step across it, so the engine has to jump.
DenseProblem switch_problem(double lambda0, double k) {
  return DenseProblem(
      1, [=](const Eigen::VectorXd& x, double l) { return v1(x[0] + (x[0] > 0 ? k : 0.0) - (l - lambda0)); },
      [](const Eigen::VectorXd&, double) { return m1(1.0); }, [](const Eigen::VectorXd&, double) { return v1(-1.0); });
}

/// Options for it: jumps of up to 0.1, events to 1e-6.
Options switch_options() {
  Options o;
  o.max_step = 0.05;
  o.min_step = 1e-6;
  o.max_jump = 0.1;
  o.event_tol = 1e-6;
  return o;
}

/// The events of the switch problem, each a function of x alone (thresholds on the far branch
/// x = λ − λ0 − k, all passed over by the jump): a sign change at x = 0.0003, labels changing
/// at x = 0.0008, at x = 0 (the discontinuity itself) and twice, at x = 0.0005 and 0.0012.
void add_switch_events(Engine& e) {
  e.add_event(ContinuousEvent{"x>0.0003", [](const Eigen::VectorXd& x, double) { return x[0] - 0.0003; }});
  e.add_event(LabelEvent{"x>0.0008", [](const Eigen::VectorXd& x, double) { return x[0] > 0.0008 ? 1 : 0; }});
  e.add_event(LabelEvent{"x>0", [](const Eigen::VectorXd& x, double) { return x[0] > 0 ? 1 : 0; }});
  e.add_event(LabelEvent{"0.0005<x<0.0012", [](const Eigen::VectorXd& x, double) {
                           return x[0] > 0.0005 && x[0] < 0.0012 ? 1 : 0;
                         }});
}

}  // namespace

TEST_CASE("events inside a jump over a discontinuity are located by corrections at fixed lambda", "[continuation]") {
  const double lambda0 = 0.5, k = 0.08;
  DenseProblem p = switch_problem(lambda0, k);
  Engine e(switch_options());
  add_switch_events(e);
  std::vector<Point> seen;
  const Result r = e.run(p, v1(-0.2), 0.3, [&](const Point& pt) {
    seen.push_back(pt);
    return true;
  });
  REQUIRE(r.status == Status::finished);
  // Every point solves F = 0 (the event points inside the jump too), in branch order.
  for (std::size_t i = 0; i < r.points.size(); ++i) {
    const Point& pt = r.points[i];
    const double x_exact = pt.lambda <= lambda0 ? pt.lambda - lambda0 : pt.lambda - lambda0 - k;
    CHECK(std::abs(pt.x[0] - x_exact) < 1e-9);
    if (i > 0) CHECK(pt.lambda >= r.points[i - 1].lambda);
  }
  // The jump, from the end of the first branch to beyond every threshold.
  const auto jump = std::find_if(r.points.begin(), r.points.end(),
                                 [](const Point& pt) { return pt.event && pt.event->kind == EventKind::jump; });
  REQUIRE(jump != r.points.end());
  CHECK(jump->event->jump_from_lambda == Approx(lambda0).margin(1e-5));
  REQUIRE(jump->lambda > lambda0 + k + 0.0012);
  // The events inside it: where the far branch crosses each threshold, the label-at-the-switch
  // at the discontinuity, the twice-changing label both times.
  struct Expected {
    EventKind kind;
    std::size_t detector;
    int from, to;
    double lambda;
  };
  const std::vector<Expected> expected{{EventKind::sign_change, 0, -1, 1, lambda0 + k + 0.0003},
                                       {EventKind::label_change, 0, 0, 1, lambda0 + k + 0.0008},
                                       {EventKind::label_change, 1, 0, 1, lambda0 + k},
                                       {EventKind::label_change, 2, 0, 1, lambda0 + k + 0.0005},
                                       {EventKind::label_change, 2, 1, 0, lambda0 + k + 0.0012}};
  std::vector<Event> inside;
  for (const Point& pt : r.points)
    if (pt.event && pt.event->in_jump) {
      CHECK(pt.kind == PointKind::event);
      CHECK(pt.event->jump_from_lambda == jump->event->jump_from_lambda);
      CHECK(pt.lambda < jump->lambda);
      inside.push_back(*pt.event);
    }
  REQUIRE(inside.size() == expected.size());
  for (const Expected& x : expected) {
    INFO("detector " << x.detector << " kind " << to_string(x.kind) << " at " << x.lambda);
    const auto it = std::find_if(inside.begin(), inside.end(), [&](const Event& ev) {
      return ev.kind == x.kind && ev.detector == x.detector && ev.from == x.from && ev.to == x.to;
    });
    REQUIRE(it != inside.end());
    CHECK(it->lambda == Approx(x.lambda).margin(2e-6));
    CHECK(it->lambda >= x.lambda - 1e-12);  // the first point with the new value
    if (x.lambda == lambda0 + k) {
      // At the discontinuity: the last old value is at the end of the first branch.
      CHECK(it->lambda_before == Approx(lambda0).margin(1e-5));
    } else {
      CHECK(it->lambda - it->lambda_before <= 1e-6);
    }
  }
  // The callback saw every point, the events inside the jump included.
  REQUIRE(seen.size() == r.points.size());
  for (std::size_t i = 0; i < seen.size(); ++i) {
    CHECK(seen[i].lambda == r.points[i].lambda);
    CHECK(seen[i].event.has_value() == r.points[i].event.has_value());
  }
}

TEST_CASE("one Engine runs two problems from two threads as it runs them one after the other", "[continuation]") {
  Engine e(switch_options());
  add_switch_events(e);
  DenseProblem p1 = switch_problem(0.5, 0.08), p2 = switch_problem(0.4, 0.075);
  DenseProblem q1 = switch_problem(0.5, 0.08), q2 = switch_problem(0.4, 0.075);
  const Result s1 = e.run(p1, v1(-0.2), 0.3);
  const Result s2 = e.run(p2, v1(-0.1), 0.3);
  Result t1, t2;
  std::thread a([&] { t1 = e.run(q1, v1(-0.2), 0.3); });
  std::thread b([&] { t2 = e.run(q2, v1(-0.1), 0.3); });
  a.join();
  b.join();
  for (const auto& [s, t] : {std::pair<const Result*, const Result*>{&s1, &t1}, {&s2, &t2}}) {
    REQUIRE(s->status == Status::finished);
    CHECK(t->status == s->status);
    REQUIRE(t->points.size() == s->points.size());
    for (std::size_t i = 0; i < s->points.size(); ++i) {
      CHECK(t->points[i].lambda == s->points[i].lambda);
      CHECK(t->points[i].x == s->points[i].x);
      CHECK(t->points[i].kind == s->points[i].kind);
      CHECK(t->points[i].event.has_value() == s->points[i].event.has_value());
    }
    CHECK(t->work.residual_evaluations == s->work.residual_evaluations);
    CHECK(t->work.linearizations == s->work.linearizations);
    CHECK(t->work.event_corrections == s->work.event_corrections);
  }
  CHECK(s1.points.back().x[0] != s2.points.back().x[0]);  // two different problems
}

TEST_CASE("a label that changes twice within one step, through a third value, gives both events", "[continuation]") {
  DenseProblem p(
      1, [](const Eigen::VectorXd& x, double l) { return v1(x[0] - l); }, [](const Eigen::VectorXd&, double) { return m1(1.0); },
      [](const Eigen::VectorXd&, double) { return v1(-1.0); });
  Options o;
  o.initial_step = o.max_step = 0.5;  // steps of about 0.35 in λ
  Engine e(o);
  e.add_event(LabelEvent{"x>0.4, x>0.45", [](const Eigen::VectorXd& x, double) { return x[0] > 0.45 ? 2 : x[0] > 0.4 ? 1 : 0; }});
  const Result r = e.run(p, v1(0.0), 0.0);
  REQUIRE(r.status == Status::finished);
  std::vector<Event> events;
  int regular_between = 0;
  for (const Point& pt : r.points) {
    if (pt.event) events.push_back(*pt.event);
    if (pt.kind == PointKind::regular && pt.lambda > 0.4 && pt.lambda < 0.45) ++regular_between;
  }
  CHECK(regular_between == 0);  // both changes lie on one step
  REQUIRE(events.size() == 2);
  CHECK(events[0].lambda == Approx(0.4).margin(1e-6));
  CHECK(events[0].from == 0);
  CHECK(events[0].to == 1);
  CHECK(events[1].lambda == Approx(0.45).margin(1e-6));
  CHECK(events[1].from == 1);
  CHECK(events[1].to == 2);
}

TEST_CASE("the corrector stops only at an iterate the problem accepts, and hands it the correction that led there", "[continuation]") {
  // x - λ = 0 from an exact start: every predicted point is exact (residual 0), so without
  // the problem's say the corrector stops there at once. A problem that accepts no predicted
  // point (dx empty) gets one Newton correction, of size zero, before each point is accepted.
  class Promise : public DenseProblem {
  public:
    Promise(bool strict)
        : DenseProblem(
              1, [](const Eigen::VectorXd& x, double l) { return v1(x[0] - l); },
              [](const Eigen::VectorXd&, double) { return m1(1.0); }, [](const Eigen::VectorXd&, double) { return v1(-1.0); }),
          strict_(strict) {}
    bool accept(const Eigen::VectorXd& x, double, const Eigen::VectorXd& F, double tol, const Eigen::VectorXd& dx) override {
      ++calls;
      CHECK(std::abs(F[0]) <= tol);  // asked only within the tolerance
      CHECK(x.size() == 1);
      if (dx.size() == 0) {
        ++without_step;
        return !strict_;
      }
      CHECK(dx.size() == 1);
      max_step = std::max(max_step, std::abs(dx[0]));
      return true;
    }
    int calls = 0, without_step = 0;
    double max_step = 0.0;

  private:
    bool strict_;
  };
  Options o;
  o.lambda_min = 0.0;
  o.lambda_max = 1.0;
  o.max_step = 0.25;
  o.predictor = Predictor::tangent;
  for (bool strict : {false, true}) {
    INFO("strict " << strict);
    Promise p(strict);
    const Result r = Engine(o).run(p, v1(0.0), 0.0);
    REQUIRE(r.status == Status::finished);
    REQUIRE(r.points.size() >= 4);
    CHECK(p.without_step > 0);
    REQUIRE(std::count_if(r.points.begin(), r.points.end(), [](const Point& pt) { return pt.kind == PointKind::regular; }) >= 2);
    int min_its = 100;
    for (const Point& pt : r.points) {
      CHECK(std::abs(pt.x[0] - pt.lambda) < 1e-12);
      // (the start and end points are corrected at fixed λ, their iterations not kept)
      if (pt.kind == PointKind::regular) min_its = std::min(min_its, pt.corrector_iterations);
    }
    if (strict) {
      CHECK(min_its >= 1);  // every point took a correction
      CHECK(p.calls > p.without_step);
      CHECK(p.max_step < 1e-12);
    } else {
      CHECK(min_its == 0);  // exact predictions accepted as they are
    }
  }
}
