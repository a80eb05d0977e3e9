// Derivatives the boundary tracing needs from the coupled problem: the gradient of a pattern
// sample's half-gap with respect to the state, and the residual's derivative along a change of
// the activations, both against central differences.
#include <catch2/catch.hpp>
#include <cmath>

#include "vfbeam/solvers/coupled/coupled_model.hpp"
#include "vfbeam/solvers/coupled/coupled_problem.hpp"
#include "vfbeam/solvers/coupled/glottal_frame.hpp"

using namespace vfbeam;

TEST_CASE("the gradient of a pattern sample's half-gap matches finite differences", "[solvers][boundaries]") {
  for (BeamTheory theory : {BeamTheory::euler_bernoulli, BeamTheory::timoshenko}) {
    CoupledSettings st;
    st.elements = 12;
    st.beam.theory = theory;
    const Activations a{0.6, 0.6, 0, 0, 0.1};  // the hourglass: contact inside the fold
    const CoupledSolution s = run_shape(st, a);
    REQUIRE(succeeded(s.status));
    CoupledProblem p(st, {a, a});
    const Eigen::VectorXd x = p.pack(s.posture.q, s.beam.u);
    const Eigen::VectorXd w = p.weights();
    const int samples = 2 * st.elements + 1;
    for (int k : {0, 1, 7, 12, 13, samples - 2, samples - 1}) {
      Eigen::VectorXd g;
      GlottalFrame(p).sample_gap_gradient(x, 0.0, k, g);
      double worst = 0, scale = 0;
      for (int j = 0; j < p.size(); ++j) {
        const double h = 1e-7 / w[j];
        Eigen::VectorXd xp = x, xm = x;
        xp[j] += h;
        xm[j] -= h;
        const double fd = (p.shape(xp, 0.0).pattern_gap_m[k] - p.shape(xm, 0.0).pattern_gap_m[k]) / (2 * h);
        worst = std::max(worst, std::abs(fd - g[j]) / w[j]);
        scale = std::max(scale, std::abs(g[j]) / w[j]);
      }
      INFO(to_string(theory) << ", sample " << k << ": largest weighted |FD - grad| " << worst << " of " << scale);
      CHECK(worst <= 1e-6 * scale);
    }
  }
}

TEST_CASE("the residual's derivative along the activations matches finite differences", "[solvers][boundaries]") {
  CoupledSettings st;
  st.elements = 12;
  const Activations a{0.4, 0.4, 0.1, 0.2, 0.5};
  const CoupledSolution s = run_shape(st, a);
  REQUIRE(succeeded(s.status));
  CoupledProblem p(st, {a, a});
  const Eigen::VectorXd x = p.pack(s.posture.q, s.beam.u);
  REQUIRE(p.linearize(x, 0.0));
  for (const Activations& d : {Activations{1, 1, 0, 0, 0}, Activations{0, 0, 0, 0, 1}, Activations{0, 0, 1, 0.5, 0}}) {
    Eigen::VectorXd Fa;
    p.activation_derivative(d, Fa);
    auto shifted = [&](double e) {
      return Activations{a.lca + e * d.lca, a.ia + e * d.ia, a.pca + e * d.pca, a.ct + e * d.ct, a.ta + e * d.ta};
    };
    Eigen::VectorXd Fp, Fm;
    p.set_path({shifted(1e-6), shifted(1e-6)});
    p.residual(x, 0.0, Fp);
    p.set_path({shifted(-1e-6), shifted(-1e-6)});
    p.residual(x, 0.0, Fm);
    p.set_path({a, a});
    const Eigen::VectorXd fd = (Fp - Fm) / 2e-6;
    CHECK((fd - Fa).cwiseAbs().maxCoeff() <= 1e-7 * Fa.cwiseAbs().maxCoeff());
  }
}

TEST_CASE("CoupledProblem's deprecated glottal-frame members give what GlottalFrame gives", "[solvers]") {
  CoupledSettings st;
  st.elements = 12;
  const Activations a{0.6, 0.6, 0, 0.3, 0};  // bowed
  const CoupledSolution s = run_shape(st, a);
  REQUIRE(succeeded(s.status));
  CoupledProblem p(st, {a, a});
  const Eigen::VectorXd x = p.pack(s.posture.q, s.beam.u);
  const std::vector<double> x1{0.0, 2e-3, 7e-3, 0.02};  // the last posterior to the fold's end
  Eigen::VectorXd g_new, g_old, s_new, s_old;
  Eigen::MatrixXd G_new, G_old;
  int beyond_new = 0, beyond_old = 0;
  GlottalFramePoint p_new, p_old;
  GlottalFrame(p).half_gaps_at(x, 0.0, x1, g_new, &G_new, &beyond_new);
  GlottalFrame(p).sample_gap_gradient(x, 0.0, 5, s_new);
  GlottalFrame(p).point(x, 0.0, 4, 0.25, p_new, true);
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
  p.half_gaps_at(x, 0.0, x1, g_old, &G_old, &beyond_old);
  p.sample_gap_gradient(x, 0.0, 5, s_old);
  p.frame_point(x, 0.0, 4, 0.25, p_old, true);
#pragma GCC diagnostic pop
  CHECK(beyond_new == 1);
  CHECK(beyond_old == beyond_new);
  CHECK(g_old == g_new);
  CHECK(G_old == G_new);
  CHECK(s_old == s_new);
  CHECK(p_old.x1_m == p_new.x1_m);
  CHECK(p_old.x2_m == p_new.x2_m);
  CHECK(p_old.grad_x2 == p_new.grad_x2);
  // The point is the half-gap's: x2 at the point's own x1.
  Eigen::VectorXd at;
  GlottalFrame(p).half_gaps_at(x, 0.0, {p_new.x1_m}, at);
  CHECK(at[0] == Approx(p_new.x2_m).margin(1e-12));
}
