#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "reference_csv.hpp"
#include "vfbeam/solvers/posture/posture_fixed_step.hpp"
#include "vfbeam/solvers/posture/posture_relaxation.hpp"
#include "vfbeam/solvers/posture/posture_static_solver.hpp"

using namespace vfbeam;

namespace {

Activations activations_of(const test::CsvRow& r) {
  return {r.num("a_lca"), r.num("a_ia"), r.num("a_pca"), r.num("a_ct"), r.num("a_ta")};
}

// The acceptance tolerances against the original authors' steady states.
constexpr double kStrainTol = 1e-6, kThetaTol = 1e-6, kXiTol = 1e-8;

void check_against_row(const PostureOutputs& o, const test::CsvRow& r) {
  CHECK(std::abs(o.strain - r.num("strain")) <= kStrainTol);
  CHECK(std::abs(o.theta_g - r.num("theta_g_rad")) <= kThetaTol);
  CHECK(std::abs(o.xi02 - r.num("xi02_m")) <= kXiTol);
  CHECK(std::abs(o.strain_t - r.num("strain_t")) <= kStrainTol);
  CHECK(std::abs(o.strain_r - r.num("strain_r")) <= kStrainTol);
  CHECK(std::abs(o.strain_a - r.num("strain_a")) <= kStrainTol);
  CHECK(std::abs(o.psi02 - r.num("psi02_m")) <= kXiTol);
  CHECK(std::abs(o.theta_a - r.num("theta_a_rad")) <= kThetaTol);
  CHECK(std::abs(o.xi_a - r.num("xi_a_m")) <= kXiTol);
  CHECK(std::abs(o.psi_a - r.num("psi_a_m")) <= kXiTol);
  CHECK(std::abs(o.glottic_angle_deg - r.num("glottic_angle_deg")) <= 1e-4);
  CHECK(std::abs(o.pgo_area - r.num("pgo_area_m2")) <= 1e-12);
}


/// Each column of the static residual's Jacobian J at q against central differences of the
/// residual (steps 1e-9 in ξ_a and ψ_a, 1e-7 in the others).
void check_jacobian_by_central_differences(const PostureModel& model, const JointState<double>& q, const Activations& a,
                                           const Eigen::Matrix<double, 5, 5>& J) {
  const double h[5] = {1e-9, 1e-9, 1e-7, 1e-7, 1e-7};
  for (int j = 0; j < 5; ++j) {
    auto qp = q, qm = q;
    double* vp[5] = {&qp.xi_a, &qp.psi_a, &qp.theta_a, &qp.eps_t, &qp.eps_r};
    double* vm[5] = {&qm.xi_a, &qm.psi_a, &qm.theta_a, &qm.eps_t, &qm.eps_r};
    *vp[j] += h[j];
    *vm[j] -= h[j];
    const auto rp = model.static_residual(qp, a), rm = model.static_residual(qm, a);
    for (int i = 0; i < 5; ++i) {
      const double fd = (rp[i] - rm[i]) / (2 * h[j]);
      INFO("row " << i << " column " << j);
      CHECK(fd == Approx(J(i, j)).epsilon(1e-5).margin(1e-6 * J.row(i).cwiseAbs().maxCoeff()));
    }
  }
}

}  // namespace

/// Run `solve` on every row of the reference file and compare (the two methods share this).
template <class Solve>
void check_all_reference_rows(Solve&& solve) {
  const auto rows = test::read_reference_csv("posture_steady_states.csv");
  REQUIRE(rows.size() == 44);
  for (const auto& r : rows) {
    INFO(r.str("set") << " a = " << r.str("a_lca") << "," << r.str("a_ia") << "," << r.str("a_pca") << ","
                      << r.str("a_ct") << "," << r.str("a_ta"));
    const PostureModel model(posture_parameter_set(r.str("set")));
    const auto res = solve(model, activations_of(r));
    REQUIRE(res.status == SolverStatus::converged);
    check_against_row(res.outputs, r);
  }
}

TEST_CASE("every reference steady state is reproduced by the static solve", "[solvers][reference]") {
  check_all_reference_rows([](const PostureModel& m, const Activations& a) { return solve_posture_static(m, a); });
}

TEST_CASE("every reference steady state is reproduced by the odeint relaxation", "[solvers][reference][slow]") {
  check_all_reference_rows([](const PostureModel& m, const Activations& a) { return relax_posture(m, a); });
}

TEST_CASE("rest state of Alzamendi2020: theta_G = 0.247890 rad", "[solvers]") {
  const PostureModel model(posture_parameter_set("Alzamendi2020"));
  const auto s = solve_posture_static(model, Activations{});
  REQUIRE(s.status == SolverStatus::converged);
  CHECK(s.outputs.theta_g == Approx(0.247890).margin(5e-7));
  // The half-angle, not the full glottic angle: the two differ by a factor 2 (docs/posture.md §13).
  CHECK(s.outputs.glottic_angle_deg == Approx(2 * s.outputs.theta_g * 180 / M_PI));
}

TEST_CASE("the fixed-step scheme reproduces the original transients (spec 12.1)", "[solvers][reference]") {
  // docs/posture.md §12.1 (Octave run of the original code, fs = 8820 Hz): n, ε_VF, ξ02 [m], θ_a, σ_y,TA, σ_y,LCA.
  struct Row { int n; double eps, xi02, theta, s_ta, s_lca; };
  struct Case { Activations a; std::vector<Row> rows; };
  const std::vector<Case> cases{
      {{0, 0, 0, 0, 0},
       {{1, 2.4001970236e-08, 3.9999994822e-03, -7.7043745464e-09, 2.0569651719, 9.1528720124},
        {10, 2.9718248740e-06, 3.9998545073e-03, -2.8657916206e-06, 20.395715279, 90.754479392},
        {100, -9.6350598687e-04, 3.9844340229e-03, -1.7764161705e-03, 187.35299224, 835.87510820},
        {1000, -6.5388250870e-02, 4.2826858163e-03, -9.8367227872e-02, 785.03936571, 4999.6841100},
        {8820, -6.2678337310e-02, 4.1041091330e-03, -9.6479003595e-02, 874.64328749, 6336.5863199}}},
      {{0.7, 0.7, 0, 0.5, 0.5},
       {{2, 9.1626791905e-08, 3.9999974250e-03, -3.8079430464e-08, 5.6481116570, 19.219473510},
        {100, -6.8450716364e-03, 3.8805304955e-03, -1.9946275040e-04, 5262.3508055, 3909.5307582},
        {500, 1.1769179780e-02, 5.8934869634e-04, 9.3936789306e-02, 38516.716529, 25644.660281},
        {1000, 4.1490194251e-02, -1.8292501989e-04, 1.0601816317e-01, 60325.969528, 36881.656532},
        {8820, 4.4445288186e-02, -1.4394478585e-04, 8.2443267538e-02, 74497.628748, 45222.620077}}},
      {{0, 0, 0, 0, 0.5},
       {{100, -1.2244298144e-02, 3.9806183518e-03, -7.7587897022e-04, 5259.7819467, 835.35190938},
        {1000, -3.2193646509e-01, 2.7805408497e-03, 7.7701891574e-02, 47607.465288, 3575.9415741},
        {8820, -3.3539553321e-01, 2.8024067364e-03, 5.5358924600e-02, 52325.670163, 4171.7347126}}}};
  const PostureModel model(posture_parameter_set("Alzamendi2020"));
  for (const Case& c : cases) {
    PostureState y = PostureState::Zero();
    int n = 0;
    for (const Row& row : c.rows) {
      while (n < row.n) { posture_fixed_step(model, c.a, 1.0 / 8820.0, y); ++n; }
      INFO("a_ta = " << c.a.ta << ", a_lca = " << c.a.lca << ", step " << n);
      const PostureOutputs o = model.outputs(PostureModel::joints_of(y));
      // The table prints 11 significant digits.
      CHECK(o.strain == Approx(row.eps).epsilon(2e-9));
      CHECK(o.xi02 == Approx(row.xi02).epsilon(2e-9));
      CHECK(o.theta_a == Approx(row.theta).epsilon(2e-9));
      CHECK(y[10 + 4] == Approx(row.s_ta).epsilon(2e-9));
      CHECK(y[10 + 0] == Approx(row.s_lca).epsilon(2e-9));
    }
  }
}

TEST_CASE("the relaxation's steady state does not depend on the integration tolerances", "[solvers]") {
  const PostureModel model(posture_parameter_set("Alzamendi2020"));
  for (const Activations& a : {Activations{0, 0, 0, 0, 0.5}, Activations{0.7, 0.7, 0, 0.5, 0.5}}) {
    PostureRelaxationOptions loose, tight;
    loose.abs_tol = 1e-8;
    loose.rel_tol = 1e-6;
    tight.abs_tol = 1e-12;
    tight.rel_tol = 1e-10;
    const auto r1 = relax_posture(model, a, loose), r2 = relax_posture(model, a, tight);
    REQUIRE(r1.status == SolverStatus::converged);
    REQUIRE(r2.status == SolverStatus::converged);
    CHECK(std::abs(r1.outputs.strain - r2.outputs.strain) < 1e-8);
    CHECK(std::abs(r1.outputs.xi02 - r2.outputs.xi02) < 1e-10);
  }
}

TEST_CASE("static and dynamic agree for random activation vectors, all sets, collision on and off",
          "[solvers][slow]") {
  std::mt19937 rng(20261212);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  int collision_cases = 0;
  for (const std::string& set : posture_set_names())
    for (bool collision : {true, false})
      for (int k = 0; k < 6; ++k) {
        // Half the vectors are adductor-heavy so that the vocal processes collide.
        Activations a{U(rng), U(rng), 0.3 * U(rng), U(rng), U(rng)};
        if (k % 2 == 0) { a.lca = 0.5 + 0.5 * U(rng); a.ia = 0.5 + 0.5 * U(rng); a.pca = 0; }
        PostureModelOptions o;
        o.collision = collision;
        const PostureModel model(posture_parameter_set(set), o);
        const auto s = solve_posture_static(model, a);
        const auto d = relax_posture(model, a);
        INFO(set << " collision " << collision << " a = " << a.lca << " " << a.ia << " " << a.pca << " "
                 << a.ct << " " << a.ta);
        REQUIRE(s.status == SolverStatus::converged);
        REQUIRE(d.status == SolverStatus::converged);
        if (s.outputs.xi02 <= 0) ++collision_cases;
        CHECK(std::abs(s.outputs.strain - d.outputs.strain) < 1e-7);
        CHECK(std::abs(s.outputs.theta_g - d.outputs.theta_g) < 1e-7);
        CHECK(std::abs(s.outputs.xi02 - d.outputs.xi02) < 1e-9);
      }
  CHECK(collision_cases >= 6);
}

TEST_CASE("the static Jacobian (automatic differentiation) matches finite differences", "[solvers]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (bool collision_state : {false, true}) {
    const PostureModel model(posture_parameter_set("Alzamendi2020"));
    const Activations a{0.6, 0.5, 0.1, 0.3, 0.4};
    for (int k = 0; k < 5; ++k) {
      JointState<double> q{-2e-3 + 5e-4 * U(rng), 1e-3 * U(rng), 0.1 + 0.05 * U(rng), 0.05 * U(rng), 0.1 * U(rng)};
      if (collision_state) q.xi_a = -3.5e-3 + 2e-4 * U(rng);  // vocal process past the midline
      INFO("xi02 = " << posture::xi02_at(model.params(), q.xi_a, q.theta_a));
      REQUIRE((posture::xi02_at(model.params(), q.xi_a, q.theta_a) <= 0) == collision_state);
      Eigen::Matrix<double, 5, 1> r;
      Eigen::Matrix<double, 5, 5> J;
      posture_residual_jacobian(model, q, a, r, J);
      check_jacobian_by_central_differences(model, q, a, J);
    }
  }
}

TEST_CASE("the beam-drive gradients (strain, theta_G) match finite differences of the outputs", "[solvers]") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const PostureModel model(posture_parameter_set("Alzamendi2020"));
  for (int k = 0; k < 8; ++k) {
    const JointState<double> q{-2e-3 + 2e-3 * U(rng), 1e-3 * U(rng), 0.1 + 0.1 * U(rng), 0.1 * U(rng), 0.1 * U(rng)};
    Eigen::Matrix<double, 1, 5> de, dth;
    posture_drive_gradients(model, q, de, dth);
    const double h[5] = {1e-9, 1e-9, 1e-7, 1e-7, 1e-7};
    for (int j = 0; j < 5; ++j) {
      auto qp = q, qm = q;
      double* vp[5] = {&qp.xi_a, &qp.psi_a, &qp.theta_a, &qp.eps_t, &qp.eps_r};
      double* vm[5] = {&qm.xi_a, &qm.psi_a, &qm.theta_a, &qm.eps_t, &qm.eps_r};
      *vp[j] += h[j];
      *vm[j] -= h[j];
      const PostureOutputs op = model.outputs(qp), om = model.outputs(qm);
      INFO("k " << k << " j " << j);
      CHECK((op.strain - om.strain) / (2 * h[j]) == Approx(de[j]).epsilon(1e-6).margin(1e-9 * de.cwiseAbs().maxCoeff()));
      CHECK((op.theta_g - om.theta_g) / (2 * h[j]) == Approx(dth[j]).epsilon(1e-6).margin(1e-9 * dth.cwiseAbs().maxCoeff()));
    }
  }
}

TEST_CASE("bad posture input is rejected", "[solvers]") {
  const PostureModel model(posture_parameter_set("Alzamendi2020"));
  CHECK_THROWS_WITH(solve_posture_static(model, Activations{1.2, 0, 0, 0, 0}), Catch::Contains("a_lca"));
  CHECK_THROWS_WITH(solve_posture_static(model, Activations{0, 0, NAN, 0, 0}), Catch::Contains("a_pca"));
  CHECK_THROWS_WITH(posture_parameter_set("Titze2007"), Catch::Contains("set"));
  PostureRelaxationOptions o;
  o.t_max_s = 0.05;
  o.t_min_s = 0.0;
  const auto r = relax_posture(model, Activations{0.5, 0.5, 0, 0, 0.5}, o);
  CHECK(r.status == SolverStatus::time_limit);  // reported, never silent
}

TEST_CASE("a steady state on the collision switch whose residual is small but not a root is a sliding equilibrium",
          "[solvers][posture]") {
  // Found by a 100 x 100 study of a_lca = a_ia against a_ta: Newton from rest fails, and the
  // relaxation stands still on the switch with a residual of 3e-8 N, below the 1e-7 N that
  // ends it early, until its time limit.
  const PostureModel model(posture_parameter_set("Alzamendi2020"));
  const Activations a{10.0 / 11.0, 10.0 / 11.0, 0.0, 0.0, 1.0 / 33.0};
  const PostureRelaxationResult rel = relax_posture(model, a);
  CHECK(rel.status == SolverStatus::sliding_equilibrium);
  const PostureStaticResult s = solve_posture_equilibrium(model, a);
  REQUIRE(succeeded(s.status));
  CHECK(s.relaxations == 1);  // counted, as the fit's posture_relaxations read it
  CHECK(solve_posture_equilibrium(model, Activations{0.5, 0.5, 0, 0, 0.3}).relaxations == 0);  // Newton from rest
  CHECK(std::abs(s.outputs.xi02) < 1e-5);
  CHECK(s.residual_norm_N < 1e-6);
  CHECK(posture_residual_norm(model, s.q, a) == s.residual_norm_N);
}

TEST_CASE("a budget of stalled steps ends a Newton on the collision switch early and leaves converging solves alone",
          "[solvers][posture]") {
  const PostureModel model(posture_parameter_set("Alzamendi2020"));
  // On the switch (the sliding equilibrium above): Newton from rest has no root to find.
  const Activations on_switch{10.0 / 11.0, 10.0 / 11.0, 0.0, 0.0, 1.0 / 33.0};
  const PostureStaticResult unlimited = solve_posture_static(model, on_switch);
  REQUIRE_FALSE(succeeded(unlimited.status));
  PostureStaticOptions o;
  o.max_stalled_steps = 4;
  const PostureStaticResult limited = solve_posture_static(model, on_switch, o);
  CHECK(limited.status == SolverStatus::line_search_failed);
  CHECK(limited.message.find("stalled 4 times (max_stalled_steps)") != std::string::npos);
  CHECK(limited.residual_evaluations < unlimited.residual_evaluations / 2);
  // Elsewhere the budget changes nothing: the same iterates, to the bit.
  o.max_stalled_steps = 1;
  for (const Activations& a : {Activations{0.5, 0.5, 0.0, 0.3, 0.2}, Activations{0.0, 0.0, 1.0, 0.0, 0.0},
                               Activations{1.0, 1.0, 0.0, 1.0, 1.0}}) {
    const PostureStaticResult free = solve_posture_static(model, a), budget = solve_posture_static(model, a, o);
    REQUIRE(free.status == SolverStatus::converged);
    CHECK(budget.status == SolverStatus::converged);
    CHECK(budget.residual_evaluations == free.residual_evaluations);
    CHECK(budget.q.theta_a == free.q.theta_a);
    CHECK(budget.q.xi_a == free.q.xi_a);
  }
}

// ---- The vocal-process load of two-way coupling (docs/variants.md §2) ----

namespace {

/// The test load: F = R (cos θ, sin θ) with R = 0.5 N, θ = 0.1 rad (lateral and slightly
/// anterior, the direction of the fold's push at a glottal half-angle of 0.1 rad).
VocalProcessLoad test_load(double R_N = 0.5) { return {R_N * std::cos(0.1), R_N * std::sin(0.1), 0.0}; }

/// Q of docs/variants.md §2 written out, independently of vocal_process_load.hpp.
std::array<double, 3> spec_Q(const PostureParameters& p, double theta, const VocalProcessLoad& F) {
  const double c = p.x_caj_m - p.x02_rest_m, y = p.y_caj_m;
  return {F.fx_N, F.fy_N,
          F.fx_N * (c * std::sin(theta) + y * std::cos(theta)) + F.fy_N * (y * std::sin(theta) - c * std::cos(theta)) +
              F.moment_N_m};
}

}  // namespace

TEST_CASE("the static Jacobian with a vocal-process load matches finite differences", "[solvers][two-way]") {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const PostureParameters params = posture_parameter_set("Alzamendi2020");
  const PostureModel plain(params);
  PostureModel model(params);
  const VocalProcessLoad F{0.5 * std::cos(0.1), 0.5 * std::sin(0.1), 2e-4};
  model.set_vocal_process_load(F);
  const Activations a{0.6, 0.5, 0.1, 0.3, 0.4};
  for (bool collision_state : {false, true})
    for (int k = 0; k < 5; ++k) {
      JointState<double> q{-5e-4 + 5e-4 * U(rng), 1e-3 * U(rng), 0.1 + 0.2 * U(rng), 0.05 * U(rng), 0.1 * U(rng)};
      if (collision_state) { q.xi_a = -3.5e-3 + 2e-4 * U(rng); q.theta_a = 0.1 + 0.05 * U(rng); }
      REQUIRE((posture::xi02_at(params, q.xi_a, q.theta_a) <= 0) == collision_state);
      Eigen::Matrix<double, 5, 1> r, r0;
      Eigen::Matrix<double, 5, 5> J, J0;
      posture_residual_jacobian(model, q, a, r, J);
      posture_residual_jacobian(plain, q, a, r0, J0);
      {
        INFO("collision " << collision_state << " k " << k);
        check_jacobian_by_central_differences(model, q, a, J);
      }
      // The load changes the Jacobian by ∂Q/∂θ_a alone, in the θ_a row: the second derivative
      // of the vocal-process position, d/dθ of the ∂(ξ02, ψ02)/∂θ_a of docs/variants.md §2.
      const double c = params.x_caj_m - params.x02_rest_m, y = params.y_caj_m, th = q.theta_a;
      const double dQth = F.fx_N * (c * std::cos(th) - y * std::sin(th)) + F.fy_N * (y * std::cos(th) + c * std::sin(th));
      const Eigen::Matrix<double, 5, 5> dJ = J - J0;
      CHECK(dJ(2, 2) == Approx(dQth).epsilon(1e-8).margin(1e-12 * std::abs(J0(2, 2))));
      for (int i = 0; i < 5; ++i)
        for (int j = 0; j < 5; ++j)
          if (i != 2 || j != 2) CHECK(dJ(i, j) == 0.0);
    }
}

TEST_CASE("with a vocal-process load the static solve and the relaxation agree, and a lateral force abducts",
          "[solvers][two-way]") {
  const PostureParameters params = posture_parameter_set("Alzamendi2020");
  const PostureModel plain(params);
  PostureModel model(params);
  model.set_vocal_process_load(test_load());
  // Rest, an hourglass-like adduction, and full LCA = IA whose unloaded vocal processes touch.
  for (const Activations& a : {Activations{}, Activations{0.5, 0.5, 0, 0, 0.3}, Activations{1, 1, 0, 0, 0}}) {
    INFO("a = " << a.lca << " " << a.ia << " " << a.pca << " " << a.ct << " " << a.ta);
    const auto s = solve_posture_static(model, a);
    const auto e = solve_posture_equilibrium(model, a);
    const auto d = relax_posture(model, a);
    const auto s0 = solve_posture_static(plain, a);
    REQUIRE(s.status == SolverStatus::converged);
    REQUIRE(e.status == SolverStatus::converged);
    REQUIRE(d.status == SolverStatus::converged);
    REQUIRE(s0.status == SolverStatus::converged);
    // The static-versus-dynamic tolerances of the unloaded test above, and the joint states.
    CHECK(std::abs(s.outputs.strain - d.outputs.strain) < 1e-7);
    CHECK(std::abs(s.outputs.theta_g - d.outputs.theta_g) < 1e-7);
    CHECK(std::abs(s.outputs.xi02 - d.outputs.xi02) < 1e-9);
    CHECK(std::abs(s.q.xi_a - d.q.xi_a) < 1e-9);
    CHECK(std::abs(s.q.psi_a - d.q.psi_a) < 1e-9);
    CHECK(std::abs(s.q.theta_a - d.q.theta_a) < 1e-7);
    CHECK(std::abs(s.q.eps_t - d.q.eps_t) < 1e-7);
    CHECK(std::abs(s.q.eps_r - d.q.eps_r) < 1e-7);
    CHECK(std::abs(e.outputs.xi02 - s.outputs.xi02) < 1e-12);
    // A lateral push abducts: the vocal process moves laterally by millimetres, the arytenoid
    // rotates abductorily (θ_a decreases).
    CHECK(s.outputs.xi02 - s0.outputs.xi02 > 1e-3);
    CHECK(s.q.theta_a < s0.q.theta_a);
    // The residual at the loaded solution is within the solver's tolerance, and there the
    // unloaded balance is −Q: the load enters rows 0–2 exactly as Q, and nothing else.
    const PostureStaticOptions o;
    CHECK(s.residual_norm_N <= o.force_tol_N);
    CHECK(posture_residual_norm(model, s.q, a) <= o.force_tol_N);
    const auto Q = spec_Q(params, s.q.theta_a, test_load());
    const auto r0 = plain.static_residual(s.q, a);
    const Eigen::Matrix<double, 5, 1> D = posture_residual_scale(params);
    for (int i = 0; i < 3; ++i) CHECK(std::abs(D[i] * (r0[i] + Q[i])) <= 2 * o.force_tol_N);
    CHECK(std::abs(D[3] * r0[3]) <= o.force_tol_N);
    CHECK(std::abs(D[4] * r0[4]) <= o.force_tol_N);
    CHECK(std::abs(r0[0]) > 0.4);  // the unloaded balance there is far from zero
  }
  // A larger lateral push abducts further.
  PostureModel light(params);
  light.set_vocal_process_load(test_load(0.1));
  const auto s_light = solve_posture_static(light, Activations{});
  const auto s_full = solve_posture_static(model, Activations{});
  const auto s_none = solve_posture_static(plain, Activations{});
  REQUIRE(s_light.status == SolverStatus::converged);
  CHECK(s_none.outputs.xi02 < s_light.outputs.xi02);
  CHECK(s_light.outputs.xi02 < s_full.outputs.xi02);
}
