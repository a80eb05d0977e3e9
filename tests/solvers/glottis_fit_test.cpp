// The inverse problem (glottis_fit.hpp): the misfit's sensitivities against finite differences
// of whole point solves, round trips from known activations with added noise, identifiability
// and coverage of the intervals, partial observations, features, and bad input.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "vfbeam/core/invalid_input.hpp"
#include "vfbeam/solvers/glottis_fit.hpp"

using namespace vfbeam;

namespace {

CoupledSettings settings40() {
  CoupledSettings s;
  s.elements = 40;
  return s;
}

/// 25 points of the model's half-gap at activations a over x1 ∈ [from, to] × the fold's x1
/// extent, with Gaussian noise σ (seeded).
GlottisObservation observe(const CoupledSettings& st, const Activations& a, double from, double to, int n,
                           double sigma, unsigned seed) {
  FitParameters fp;
  fp.free = {false, false, false, false, false};
  fp.free[0] = true;
  fp.fixed = a;
  GlottisObservation probe;
  probe.posterior_gap_m = MeasuredValue{0, 1e-3};
  GlottisMisfit m(st, probe, fp);
  Eigen::VectorXd r;
  const double p = a.lca;
  REQUIRE(m.evaluate(&p, r, nullptr));
  const double end = m.fold_end_x1_m();
  GlottisObservation o;
  for (int i = 0; i < n; ++i) o.x1_m.push_back(end * (from + (to - from) * i / (n - 1)));
  Eigen::VectorXd gap;
  Eigen::MatrixXd d;
  m.half_gaps(o.x1_m, gap, d);
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  for (int i = 0; i < n; ++i) o.x2_m.push_back(gap[i] + (sigma > 0 ? noise(rng) : 0.0));
  o.noise_m = sigma > 0 ? sigma : 20e-6;
  return o;
}

}  // namespace

TEST_CASE("explore", "[.explore]") {
  const CoupledSettings st = settings40();
  const char* env = std::getenv("TRUTH");
  Activations truth{0.45, 0.45, 0.0, 0.0, 0.7};
  if (env) std::sscanf(env, "%lf,%lf,%lf,%lf,%lf", &truth.lca, &truth.ia, &truth.pca, &truth.ct, &truth.ta);
  const GlottisObservation o = observe(st, truth, 0.0, 1.0, 25, 20e-6, 1);
  FitOptions fo;
  const FitResult r = fit_activations(st, o, fo, [](const std::string& s) { WARN(s); return true; });
  WARN(r.message << " evals " << r.evaluations << " jac " << r.sensitivity_evaluations << " s " << r.seconds
                 << " solve_s " << r.solve_seconds << " sens_s " << r.sensitivity_seconds);
  for (const FitSolution& s : r.solutions) {
    WARN("pattern " << to_string(s.pattern));
    WARN("a = " << s.activations.lca << " " << s.activations.ia << " " << s.activations.pca << " " << s.activations.ct
                << " " << s.activations.ta << " cost " << s.cost << " rms " << s.rms_m << " starts " << s.starts << " "
                << s.identifiability.summary);
    for (int k = 0; k < 5; ++k) WARN(kMuscleNames[k] << " [" << s.intervals[k].lower << ", " << s.intervals[k].upper << "] family [" << s.family[k].lower << ", " << s.family[k].upper << "]");
    for (auto& d : s.identifiability.directions) WARN(d.combination << " sv " << d.singular_value << " " << d.determination);
  }
}

TEST_CASE("explore fd", "[.explorefd]") {
  const CoupledSettings st = settings40();
  const char* env = std::getenv("TRUTH");
  Activations truth{0.3, 0.3, 0.0, 0.2, 0.0};
  if (env) std::sscanf(env, "%lf,%lf,%lf,%lf,%lf", &truth.lca, &truth.ia, &truth.pca, &truth.ct, &truth.ta);
  const GlottisObservation o = observe(st, truth, 0.0, 1.0, 25, 20e-6, 1);
  FitParameters fp;
  GlottisMisfit m(st, o, fp);
  double p[5] = {0.62, 0.71, 0.13, 0.15, 0.05};
  Eigen::VectorXd r, rp, rm;
  Eigen::MatrixXd J;
  REQUIRE(m.evaluate(p, r, &J));
  for (int j = 0; j < 5; ++j) {
    const double h = 1e-6;
    double q[5];
    std::copy(p, p + 5, q);
    q[j] += h;
    REQUIRE(m.evaluate(q, rp, nullptr));
    q[j] -= 2 * h;
    REQUIRE(m.evaluate(q, rm, nullptr));
    const Eigen::VectorXd fd = (rp - rm) / (2 * h);
    WARN(kMuscleNames[j] << " |J| " << J.col(j).norm() << " |fd-J| " << (fd - J.col(j)).norm());
  }
}
