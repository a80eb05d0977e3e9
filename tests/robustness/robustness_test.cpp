// Robustness sweeps (issue 5): every input either solves or says why. Prints the counts.
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "vfbeam/core/invalid_input.hpp"
#include "vfbeam/solvers/beam/beam_solution.hpp"
#include "vfbeam/solvers/coupled/coupled_model.hpp"
#include "vfbeam/solvers/posture/posture_relaxation.hpp"
#include "vfbeam/solvers/posture/posture_static_solver.hpp"

using namespace vfbeam;

namespace {

// Physical bounds of the outputs over all activations in [0, 1]⁵ (documented in the README).
constexpr double kStrainMin = -0.6, kStrainMax = 0.6, kThetaMin = -0.3, kThetaMax = 0.8;

/// The number of random vectors: 1000 (the test command's both passes, the sanitizer one
/// included), or VFBEAM_ROBUSTNESS_RANDOM for a quicker local run.
int random_vectors() {
  const char* env = std::getenv("VFBEAM_ROBUSTNESS_RANDOM");
  const int n = env ? std::atoi(env) : 1000;
  return n > 0 ? n : 1000;
}

std::vector<Activations> activation_vectors() {
  std::vector<Activations> v;
  const double g[3] = {0.0, 0.5, 1.0};
  for (int i = 0; i < 243; ++i) {
    int k = i;
    double a[5];
    for (double& x : a) { x = g[k % 3]; k /= 3; }
    v.push_back({a[0], a[1], a[2], a[3], a[4]});
  }
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int i = 0, n = random_vectors(); i < n; ++i) v.push_back({U(rng), U(rng), U(rng), U(rng), U(rng)});
  return v;
}

struct Tally {
  int tried = 0, converged = 0, sliding = 0, reported = 0;
  double slowest_s = 0;
  std::string slowest;
};

bool outputs_in_bounds(const PostureOutputs& o) {
  for (double v : {o.strain, o.strain_t, o.strain_r, o.strain_a, o.theta_g, o.xi02, o.psi02, o.theta_a, o.xi_a,
                   o.psi_a, o.glottic_angle_deg, o.pgo_area, o.length})
    if (!std::isfinite(v)) return false;
  return o.strain > kStrainMin && o.strain < kStrainMax && o.theta_g > kThetaMin && o.theta_g < kThetaMax;
}

std::string describe(const std::string& set, const Activations& a) {
  char b[160];
  std::snprintf(b, sizeof b, "%s [%.3f %.3f %.3f %.3f %.3f]", set.c_str(), a.lca, a.ia, a.pca, a.ct, a.ta);
  return b;
}

void tally(Tally& t, SolverStatus s, const std::string& message, double seconds, const std::string& what) {
  ++t.tried;
  if (s == SolverStatus::converged || s == SolverStatus::precision_limited) ++t.converged;
  else if (s == SolverStatus::sliding_equilibrium) ++t.sliding;
  else {
    ++t.reported;
    CHECK_FALSE(message.empty());
  }
  if (seconds > t.slowest_s) { t.slowest_s = seconds; t.slowest = what; }
}

void print(const char* name, const Tally& t) {
  std::printf("robustness %-18s tried %5d  converged %5d  sliding %4d  reported %4d  slowest %.1f ms (%s)\n", name,
              t.tried, t.converged, t.sliding, t.reported, 1e3 * t.slowest_s, t.slowest.c_str());
}

}  // namespace

TEST_CASE("robustness: posture (static and dynamic) and shape over 243 grid + random vectors per set",
          "[robustness][slow]") {
  const auto vectors = activation_vectors();
  Tally st, dy, sh;
  using Clock = std::chrono::steady_clock;
  for (const std::string& set : posture_set_names()) {
    const PostureModel model(posture_parameter_set(set));
    CoupledSettings cs;
    cs.set = set;
    CoupledModel coupled(cs);
    for (const Activations& a : vectors) {
      const std::string what = describe(set, a);
      INFO(what);
      auto t0 = Clock::now();
      const PostureStaticResult s = solve_posture_equilibrium(model, a);
      tally(st, s.status, s.message, std::chrono::duration<double>(Clock::now() - t0).count(), what);
      if (succeeded(s.status)) {
        CHECK(outputs_in_bounds(s.outputs));
        if (s.status == SolverStatus::converged) CHECK(s.residual_norm_N <= PostureStaticOptions{}.force_tol_N);
        if (s.status == SolverStatus::sliding_equilibrium) CHECK(std::abs(s.outputs.xi02) < 1e-5);
      }
      t0 = Clock::now();
      const PostureRelaxationResult d = relax_posture(model, a);
      tally(dy, d.status, d.message, std::chrono::duration<double>(Clock::now() - t0).count(), what);
      if (d.status == SolverStatus::converged) {
        // A steady state of the dynamics is a root of the static joint balance: checked with
        // the static residual, which the relaxation never evaluates (away from the collision
        // switch, where the balance has no root).
        if (std::abs(d.outputs.xi02) > 2e-5) CHECK(posture_residual_norm(model, d.q, a) < 1e-6);
      }
      if (succeeded(d.status)) {
        CHECK(outputs_in_bounds(d.outputs));
        // Both methods find the same equilibrium (away from the collision switch).
        if (s.status == SolverStatus::converged && d.status == SolverStatus::converged && std::abs(s.outputs.xi02) > 2e-5) {
          CHECK(std::abs(s.outputs.strain - d.outputs.strain) < 1e-6);
          CHECK(std::abs(s.outputs.theta_g - d.outputs.theta_g) < 1e-6);
        }
      }
      t0 = Clock::now();
      const CoupledSolution c = coupled.solve(a);
      tally(sh, c.status, c.message, std::chrono::duration<double>(Clock::now() - t0).count(), what);
      if (succeeded(c.status)) {
        CHECK(c.beam.u.allFinite());
        CHECK(std::isfinite(c.shape.gap_area_m2));
        // The beam answer satisfies its equations, checked on a beam set up anew from the
        // reported load: the residual is below the tolerance (converged) or the round-off
        // floor the solver reported (precision_limited).
        HermiteBeam check(cs.elements, cs.anterior);
        check.set_problem(cs.beam, c.load);
        Eigen::VectorXd r(check.unknowns());
        check.residual(c.beam.u, r);
        const double bound = c.beam.status == SolverStatus::converged
                                 ? BeamSolverOptions{}.relative_residual_tol * BeamSolver::scaled_norm(check, check.load())
                                 : c.beam.residual_floor;
        CHECK(BeamSolver::scaled_norm(check, r) <= bound * (1 + 1e-9));
      }
    }
  }
  print("posture static", st);
  print("posture dynamic", dy);
  print("shape", sh);
  // Everything converges (or is the relaxation's steady state on the collision switch), by
  // both posture methods and through the coupled shape: a failure here is a regression.
  CHECK(st.converged + st.sliding == st.tried);
  CHECK(dy.converged + dy.sliding == dy.tried);
  CHECK(sh.converged + sh.sliding == sh.tried);
}

TEST_CASE("robustness: beam extremes converge or report, never NaN, never an unbounded loop", "[robustness]") {
  int tried = 0, converged = 0, limited = 0, reported = 0;
  double slowest = 0;
  std::string slowest_case;
  for (int n : {1, 2, 10, 100, 1000, 10000})
    for (double kcol : {1e4, 1e8, 1e12})
      for (double eps : {-0.6, 0.0, 0.6})
        for (double th : {-0.2, 0.0, 0.6})
          for (double ata : {0.0, 1.0}) {
            if (n == 10000 && kcol != 1e8) continue;  // keep the suite quick: one stiffness at 10⁴ elements
            BeamParameters p;
            p.K_col_N_per_m2 = kcol;
            const BeamLoad load{eps, th, ata};
            const SectionProperties s = compute_section(p, load);
            HermiteBeam beam(n, AnteriorCondition::full);
            beam.set_problem_with_section(p, s, load);
            BeamSolver solver;
            const auto t0 = std::chrono::steady_clock::now();
            const BeamSolverResult r = solver.solve(beam);
            const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            ++tried;
            INFO("N " << n << " K_col " << kcol << " strain " << eps << " theta_g " << th << " a_ta " << ata << ": "
                      << to_string(r.status) << " " << r.message);
            CHECK(r.u.allFinite());
            Eigen::VectorXd res(beam.unknowns());
            beam.residual(r.u, res);
            const double rnorm = BeamSolver::scaled_norm(beam, res);
            if (r.status == SolverStatus::converged) {
              ++converged;
              CHECK(rnorm <= BeamSolverOptions{}.relative_residual_tol * BeamSolver::scaled_norm(beam, beam.load()));
            } else if (r.status == SolverStatus::precision_limited) {
              ++limited;
              // What precision_limited promises: the deflection to accuracy_bound_m, checked
              // against a coarser mesh (its discretisation error is far below; it may itself be at
              // its floor, with its own promise).
              HermiteBeam coarse(500, AnteriorCondition::full);
              coarse.set_problem_with_section(p, s, load);
              BeamSolver coarse_solver;
              const BeamSolverResult rc = coarse_solver.solve(coarse);
              REQUIRE(succeeded(rc.status));
              double worst = 0.0;
              for (int k = 1; k < 20; ++k) {
                const double x = s.length_m * k / 20.0;
                worst = std::max(worst, std::abs(evaluate_at(beam, s, r.u, x).w_m - evaluate_at(coarse, s, rc.u, x).w_m));
              }
              INFO("largest deflection difference to 500 elements " << worst << " m, promised " << r.accuracy_bound_m
                                                                        << " m and " << rc.accuracy_bound_m << " m");
              CHECK(worst <= r.accuracy_bound_m + rc.accuracy_bound_m + 1e-9);
            } else {
              ++reported;
              CHECK_FALSE(r.message.empty());
              CHECK(kcol == 1e12);  // only the extreme penalty fails to converge
            }
            if (sec > slowest) { slowest = sec; slowest_case = "N " + std::to_string(n) + " K_col " + std::to_string(kcol); }
          }
  std::printf("robustness beam extremes  tried %d  converged %d  precision_limited %d  reported %d  slowest %.1f ms (%s)\n",
              tried, converged, limited, reported, 1e3 * slowest, slowest_case.c_str());
  // What does not converge is reported, and only with the extreme penalty K_col = 1e12 (checked
  // case by case above).
}

TEST_CASE("robustness: invalid beam inputs are rejected before any solve", "[robustness]") {
  CHECK_THROWS_AS((BeamLoad{-1.0, 0.1, 0.5}).validate(), InvalidInput);
  CHECK_THROWS_AS((BeamLoad{0.1, NAN, 0.5}).validate(), InvalidInput);
  CHECK_THROWS_AS(HermiteBeam(0, AnteriorCondition::full), InvalidInput);
  BeamParameters p;
  p.layer(Layer::muc).law.n = -1;
  CHECK_THROWS_AS(p.validate(), InvalidInput);
}
