// LevelSetProblem: a level set of an indicator traced as a curve in two parameters, on problems
// whose level sets are known (the unit circle; a curve leaving the box).
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include <Eigen/Dense>

#include "vfbeam/continuation/engine.hpp"
#include "vfbeam/continuation/level_set.hpp"

using namespace vfbeam::continuation;

namespace {

/// F(x; μ1, μ2) = x − (μ1² + μ2²) (one unknown), g = x − r²: the level set is the circle of
/// radius r. F_x = 1, so every turning point of the curve in μ2 makes the bordered matrix singular
/// (its Schur complement −(−2μ1) · … vanishes at μ1 = 0).
class CircleProblem : public TwoParameterProblem {
public:
  explicit CircleProblem(double r) : r2_(r * r) {}
  int size() const override { return 1; }
  void residual(const Eigen::VectorXd& x, double m1, double m2, Eigen::VectorXd& F) override {
    F.resize(1);
    F[0] = x[0] - (m1 * m1 + m2 * m2);
  }
  double indicator(const Eigen::VectorXd& x, double, double) override { return x[0] - r2_; }
  bool linearize(const Eigen::VectorXd&, double m1, double m2) override {
    m1_ = m1;
    m2_ = m2;
    ++linearizations;
    return true;
  }
  void parameter_derivatives(Eigen::VectorXd& F1, Eigen::VectorXd& F2) override {
    F1 = Eigen::VectorXd::Constant(1, -2 * m1_);
    F2 = Eigen::VectorXd::Constant(1, -2 * m2_);
  }
  void indicator_gradient(Eigen::VectorXd& gx, double& g1, double& g2) override {
    gx = Eigen::VectorXd::Ones(1);
    g1 = g2 = 0.0;
  }
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& y) override { y = b; }
  bool jacobian(Eigen::SparseMatrix<double>& J) override {
    J.resize(1, 1);
    J.insert(0, 0) = 1.0;
    return true;
  }
  int linearizations = 0;

private:
  double r2_, m1_ = 0, m2_ = 0;
};

Options circle_options(double lo, double hi) {
  Options o;
  o.lambda_min = lo;
  o.lambda_max = hi;
  o.initial_step = 0.05;
  o.max_step = 0.1;
  o.corrector_tol = 1e-12;
  o.event_tol = 1e-9;
  return o;
}

}  // namespace

TEST_CASE("a closed level set is traced around, through its turning points, and closes", "[continuation][level-set]") {
  const double r = 0.7;
  CircleProblem circle(r);
  LevelSetProblem p(circle);
  Engine engine(circle_options(-2.0, 2.0));
  const Eigen::VectorXd X0 = p.pack(Eigen::VectorXd::Constant(1, r * r), r);
  // Stop when the curve comes back to its start (after more than half of it).
  const Result res = engine.run(p, X0, 0.0, [&](const Point& pt) {
    const double m1 = LevelSetProblem::mu1(pt.x), m2 = pt.lambda;
    return !(pt.s > M_PI * r && std::hypot(m1 - r, m2) < 0.1);
  });
  CHECK(res.status == Status::stopped_by_callback);
  REQUIRE(res.points.size() > 20);
  bool quadrant[4] = {false, false, false, false};
  double worst = 0;
  for (const Point& pt : res.points) {
    const double m1 = LevelSetProblem::mu1(pt.x), m2 = pt.lambda;
    worst = std::max(worst, std::abs(std::hypot(m1, m2) - r));
    quadrant[(m1 >= 0 ? 0 : 1) + (m2 >= 0 ? 0 : 2)] = true;
  }
  INFO("largest distance from the circle " << worst);
  CHECK(worst < 1e-10);
  for (bool q : quadrant) CHECK(q);
  // The turning points in μ2 are the engine's folds, located at μ2 = ±r.
  std::vector<double> folds;
  for (const Point& pt : res.points)
    if (pt.kind == PointKind::fold) folds.push_back(pt.lambda);
  REQUIRE(folds.size() == 2);
  CHECK(std::abs(std::abs(folds[0]) - r) < 1e-8);
  CHECK(std::abs(std::abs(folds[1]) - r) < 1e-8);
  CHECK(folds[0] * folds[1] < 0);
  // The arclength of a full turn is the circumference (in the (μ1, μ2) plane, plus x = r²
  // constant): the curve closes after about 2πr.
  CHECK(res.points.back().s == Approx(2 * M_PI * r).margin(0.1));
}

TEST_CASE("a level set that leaves the parameter box ends there", "[continuation][level-set]") {
  CircleProblem circle(1.0);
  LevelSetProblem p(circle);
  Engine engine(circle_options(-0.5, 0.5));
  const Result res = engine.run(p, p.pack(Eigen::VectorXd::Ones(1), 1.0), 0.0);
  CHECK(res.status == Status::finished);
  const Point& end = res.points.back();
  CHECK(end.lambda == Approx(0.5).margin(1e-12));
  CHECK(LevelSetProblem::mu1(end.x) == Approx(std::sqrt(0.75)).epsilon(1e-9));
  // The augmented residual: F and g both vanish on every point.
  Eigen::VectorXd R;
  for (const Point& pt : res.points) {
    p.residual(pt.x, pt.lambda, R);
    CHECK(p.residual_norm(pt.x, pt.lambda, R) < 1e-10);
  }
}

TEST_CASE("the bordered solve inverts the augmented Jacobian", "[continuation][level-set]") {
  CircleProblem circle(1.0);
  LevelSetProblem p(circle);
  const Eigen::VectorXd X = p.pack(Eigen::VectorXd::Constant(1, 1.0), 0.6);
  REQUIRE(p.linearize(X, 0.8));
  Eigen::SparseMatrix<double> J;
  REQUIRE(p.jacobian(J));
  const Eigen::MatrixXd Jd(J);
  const Eigen::Vector2d b(0.3, -1.1);
  Eigen::VectorXd y;
  p.solve(b, y);
  CHECK((Jd * y - b).norm() < 1e-14);
  // At the turning point (μ1 = 0) the Schur complement vanishes: linearize says so.
  CHECK_FALSE(p.linearize(p.pack(Eigen::VectorXd::Ones(1), 0.0), 1.0));
  Eigen::VectorXd Rl;
  p.parameter_derivative(Rl);
  CHECK(Rl[0] == -2.0);  // F_μ2 = −2 μ2 still available
}
