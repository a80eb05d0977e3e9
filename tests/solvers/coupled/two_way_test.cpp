// Two-way coupling (docs/variants.md §2, docs/coupling.md §5): the fold's posterior reaction acts on the arytenoid
// and posture and beam are solved together. Checked by the balances at the solution (computed
// independently of the joint solver), the dynamics with the same load, finite differences of
// the joint Jacobian and of the homotopy derivative, the sign of the posterior moment, and the
// limit of a very soft fold, which recovers the one-way model.
#include <catch2/catch.hpp>
#include <cmath>

#include <Eigen/Dense>

#include "vfbeam/core/vocal_process_load.hpp"
#include "vfbeam/solvers/beam/beam_solver.hpp"
#include "vfbeam/solvers/coupled/coupled_branch.hpp"
#include "vfbeam/solvers/coupled/coupled_model.hpp"
#include "vfbeam/solvers/posture/posture_relaxation.hpp"

using namespace vfbeam;

namespace {

CoupledSettings two_way(double K_p = 0.0) {
  CoupledSettings s;
  s.coupling = Coupling::two_way;
  s.elements = 40;
  s.beam.K_p_N_m_per_rad = K_p;
  return s;
}

/// The fold's load on the vocal process recomputed from the solution alone: a fresh beam set
/// up from the solution's posture, its posterior reaction, F = R_L (cos θ_G, sin θ_G) and the
/// moment −K_p φ(L).
VocalProcessLoad load_from_solution(const CoupledSettings& st, const CoupledSolution& s, double* beam_residual) {
  const BeamLoad load{s.posture.outputs.strain, s.posture.outputs.theta_g, s.load.a_ta};
  HermiteBeam beam(st.elements, st.anterior);
  beam.set_problem(st.beam, load);
  Eigen::VectorXd r;
  beam.residual(s.beam.u, r);
  *beam_residual = BeamSolver::scaled_norm(beam, r) / BeamSolver::scaled_norm(beam, beam.load());
  const double R = beam.support_reactions(s.beam.u).posterior_N;
  const double th = load.theta_g_rad;
  return {R * std::cos(th), R * std::sin(th), -st.beam.K_p_N_m_per_rad * s.beam.u[beam.unknowns() - 1]};
}

}  // namespace

TEST_CASE("two-way solutions satisfy the joint balance with the fold's load, and the dynamics agree",
          "[solvers][two-way]") {
  // Newton from the one-way solution (rest, LCA = IA = 1) and the condensed Newton (TA = 1 with
  // contact in the one-way solution; a posterior spring; LCA = TA = 1, where θ_G moves by 0.6 rad
  // and the homotopy in the coupling strength does not reach full coupling).
  struct Case { Activations a; double K_p; TwoWayMethod method; };
  for (const Case& c : {Case{{0, 0, 0, 0, 0}, 0.0, TwoWayMethod::newton}, Case{{1, 1, 0, 0, 0}, 0.0, TwoWayMethod::newton},
                        Case{{0, 0, 0, 0, 1}, 0.0, TwoWayMethod::condensed_newton},
                        Case{{0.3, 0.3, 0, 0, 0.3}, 0.01, TwoWayMethod::condensed_newton},
                        Case{{1, 0, 0, 0, 1}, 0.0, TwoWayMethod::condensed_newton}}) {
    const CoupledSettings st = two_way(c.K_p);
    CoupledModel model(st);
    const CoupledSolution s = model.solve(c.a);
    INFO("a = (" << c.a.lca << ", " << c.a.ia << ", " << c.a.pca << ", " << c.a.ct << ", " << c.a.ta << "): " << s.message);
    REQUIRE(s.status == SolverStatus::converged);
    REQUIRE(s.two_way);
    CHECK(s.two_way->method == c.method);
    double beam_rel = 0;
    const VocalProcessLoad F = load_from_solution(st, s, &beam_rel);
    CHECK(beam_rel < 1e-8);
    CHECK(F.fx_N == Approx(s.two_way->load.fx_N).epsilon(1e-9));
    PostureModel posture(posture_parameters(st.set, {}), st.posture);
    posture.set_vocal_process_load(F);
    const double rp = posture_residual_norm(posture, s.posture.q, c.a);
    INFO("posture residual with the load " << rp << " N, without " << [&] {
      PostureModel free_model(posture_parameters(st.set, {}), st.posture);
      return posture_residual_norm(free_model, s.posture.q, c.a);
    }() << " N; load (" << F.fx_N << ", " << F.fy_N << ") N, " << F.moment_N_m << " N m");
    CHECK(rp < 1e-10);
    if (c.K_p > 0) CHECK(F.moment_N_m != 0.0);
    // The dynamics with the same (now constant) load settle at the same joint state.
    const PostureRelaxationResult d = relax_posture(posture, c.a);
    REQUIRE(succeeded(d.status));
    CHECK(std::abs(d.q.xi_a - s.posture.q.xi_a) < 1e-9);
    CHECK(std::abs(d.q.psi_a - s.posture.q.psi_a) < 1e-9);
    CHECK(std::abs(d.q.theta_a - s.posture.q.theta_a) < 1e-7);
    CHECK(std::abs(d.outputs.xi02 - s.posture.outputs.xi02) < 1e-9);
    // Both solutions are reported: the one-way one is the paper's.
    const CoupledSolution one = run_shape([&] { CoupledSettings o = st; o.coupling = Coupling::one_way; return o; }(), c.a);
    CHECK(s.two_way->one_way_posture.xi02 == one.posture.outputs.xi02);
    CHECK(s.two_way->one_way_shape.posterior_gap_m == one.shape.posterior_gap_m);
  }
}

TEST_CASE("the condensed Newton and the homotopy in the coupling strength reach the same two-way solution",
          "[solvers][two-way]") {
  // Where plain Newton from the one-way solution diverges, the condensed Newton (the default)
  // and the homotopy (two_way_condensed_newton = false) are independent routes to full
  // coupling: they must meet at one solution.
  struct Case { Activations a; double K_p; };
  for (const Case& c : {Case{{0, 0, 0, 0, 1}, 0.0}, Case{{0.3, 0.3, 0, 0, 0.3}, 0.01}, Case{{0.5, 0.5, 0.3, 0, 1}, 0.0},
                        Case{{1, 1, 0.3, 0.5, 0.8}, 0.0}}) {
    INFO("a = (" << c.a.lca << ", " << c.a.ia << ", " << c.a.pca << ", " << c.a.ct << ", " << c.a.ta << ")");
    CoupledSettings st = two_way(c.K_p);
    const CoupledSolution condensed = CoupledModel(st).solve(c.a);
    st.two_way_condensed_newton = false;
    const CoupledSolution homotopy = CoupledModel(st).solve(c.a);
    REQUIRE(condensed.status == SolverStatus::converged);
    REQUIRE(homotopy.status == SolverStatus::converged);
    CHECK(condensed.two_way->method == TwoWayMethod::condensed_newton);
    CHECK(condensed.two_way->condensed_beam_solves > 0);
    CHECK(homotopy.two_way->method == TwoWayMethod::homotopy);
    CHECK(homotopy.two_way->homotopy_points > 0);
    const JointState<double>& q1 = condensed.posture.q;
    const JointState<double>& q2 = homotopy.posture.q;
    CHECK(std::abs(q1.xi_a - q2.xi_a) < 1e-10);    // m
    CHECK(std::abs(q1.psi_a - q2.psi_a) < 1e-10);  // m
    CHECK(std::abs(q1.theta_a - q2.theta_a) < 1e-8);  // rad
    CHECK(std::abs(q1.eps_t - q2.eps_t) < 1e-8);      // strain, -
    CHECK(std::abs(q1.eps_r - q2.eps_r) < 1e-8);
    for (std::size_t k = 0; k < condensed.shape.profile_gap_m.size(); ++k)
      CHECK(std::abs(condensed.shape.profile_gap_m[k] - homotopy.shape.profile_gap_m[k]) < 1e-9);
  }
}

TEST_CASE("a two-way solve that reaches no solution says so and reports the one-way solution", "[solvers][two-way]") {
  // Near full TA with the adductors and CT (a random activation vector of the README's batch
  // check) the one-way posture settles on the collision switch: a sliding equilibrium, no root
  // of the joint balance, so every route from it fails.
  const Activations a{0.7027, 0.8057, 0.2612, 0.5464, 0.9694};
  const CoupledSettings st = two_way();
  const CoupledSolution s = CoupledModel(st).solve(a);
  CoupledSettings one_way_settings = st;
  one_way_settings.coupling = Coupling::one_way;
  const CoupledSolution one = run_shape(one_way_settings, a);
  REQUIRE(one.posture.status == SolverStatus::sliding_equilibrium);
  CHECK(s.status == SolverStatus::homotopy_failed);
  CHECK_FALSE(succeeded(s.status));
  CHECK(s.beam.status == SolverStatus::homotopy_failed);
  CHECK(s.message.find("sliding equilibrium") != std::string::npos);
  REQUIRE(s.two_way);
  CHECK(std::isnan(s.two_way->load.fx_N));
  CHECK(s.posture.outputs.xi02 == one.posture.outputs.xi02);
  CHECK(s.shape.posterior_gap_m == one.shape.posterior_gap_m);
}

TEST_CASE("the two-way Jacobian and the homotopy derivative match finite differences", "[solvers][two-way]") {
  for (double K_p : {0.0, 0.02}) {
    CoupledSettings st = two_way(K_p);
    st.elements = 10;
    st.beam.theory = BeamTheory::timoshenko;
    // At the closing adductors, where the contact reaches the posterior element (so the
    // reaction's contact part enters the new block), at full and at an intermediate strength.
    const ActivationPath path{{0.45, 0.45, 0, 0, 0.7}, {0.45, 0.45, 0, 0, 0.7}};
    CoupledSettings one = st;
    one.coupling = Coupling::one_way;
    const CoupledSolution s = run_shape(one, path.start);
    REQUIRE(succeeded(s.status));
    REQUIRE(s.shape.nodes.q_N_per_m[s.shape.nodes.q_N_per_m.size() - 1] > 0.0);  // at x = L
    CoupledProblem problem(st, path);
    for (double strength : {1.0, 0.4}) {
      problem.set_coupling_strength(strength);
      Eigen::VectorXd x = problem.pack(s.posture.q, s.beam.u);
      REQUIRE(problem.linearize(x, 0.0));
      Eigen::SparseMatrix<double> J;
      REQUIRE(problem.jacobian(J));
      const Eigen::MatrixXd Jd(J);
      const Eigen::VectorXd w = problem.weights();
      const int n = problem.size();
      Eigen::VectorXd Fp, Fm;
      double worst = 0;
      for (int j = 0; j < n; ++j) {
        const double h = 1e-7 / w[j];
        Eigen::VectorXd xp = x, xm = x;
        xp[j] += h;
        xm[j] -= h;
        problem.residual(xp, 0.0, Fp);
        problem.residual(xm, 0.0, Fm);
        const Eigen::VectorXd col = (Fp - Fm) / (2 * h);
        for (int i = 0; i < n; ++i) {
          const double scale = Jd.row(i).cwiseAbs().maxCoeff();
          worst = std::max(worst, std::abs(col[i] - Jd(i, j)) / scale);
        }
      }
      INFO("K_p " << K_p << ", s " << strength << ": largest |FD - J| / row max " << worst);
      CHECK(worst < 1e-6);
      // The posture rows really depend on the beam unknowns (the new block is there).
      CHECK(Jd.block(0, n - 6, 3, 6).cwiseAbs().maxCoeff() > 0.0);
      // The linear solve inverts J, row by row to the size of the row's terms; also after the
      // strength has moved on (a chord iteration solves with the last linearisation).
      const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, 1.0, 2.0);
      problem.set_coupling_strength(0.5 * strength);
      Eigen::VectorXd y;
      problem.solve(b, y);
      problem.set_coupling_strength(strength);
      const Eigen::VectorXd terms = Jd.cwiseAbs() * y.cwiseAbs();
      for (int i = 0; i < n; ++i) {
        INFO("row " << i);
        CHECK(std::abs((Jd.row(i) * y)(0) - b[i]) <= 1e-10 * terms[i] + 1e-12 * std::abs(b[i]));
      }
      // ∂F/∂s.
      Eigen::VectorXd Fs;
      problem.coupling_derivative(Fs);
      problem.set_coupling_strength(strength + 1e-6);
      problem.residual(x, 0.0, Fp);
      problem.set_coupling_strength(strength - 1e-6);
      problem.residual(x, 0.0, Fm);
      problem.set_coupling_strength(strength);
      const Eigen::VectorXd fd = (Fp - Fm) / 2e-6;
      CHECK((fd - Fs).cwiseAbs().maxCoeff() <= 1e-7 * Fs.cwiseAbs().maxCoeff());
      CHECK(Fs.tail(n - 5).cwiseAbs().maxCoeff() == 0.0);
    }
  }
}

TEST_CASE("the posterior moment's sign: +w is the fold's tangent turned clockwise, the arytenoid's theta_a counterclockwise",
          "[solvers][two-way]") {
  // The fold runs from the commissure (0, Lg0) to the vocal process (ξ02, ψ02): its tangent is
  // t = (sin θ_G, −cos θ_G) and +w is n = (−cos θ_G, −sin θ_G) (docs/variants.md §2).
  for (double th : {0.05, 0.3}) {
    const Eigen::Vector2d t(std::sin(th), -std::cos(th)), n(-std::cos(th), -std::sin(th));
    // A small rotation φ of the tangent toward +w is clockwise: its cross product with t is < 0.
    const double phi = 1e-3;
    const Eigen::Vector2d tp = (t + phi * n).normalized();
    CHECK(t.x() * tp.y() - t.y() * tp.x() == Approx(-phi).epsilon(1e-6));
  }
  // θ_a is counterclockwise: ∂(ξ02, ψ02)/∂θ_a is the offset from the joint turned by +90°.
  const PostureParameters p = posture_parameters("Alzamendi2020", {});
  const double theta = 0.1;
  const auto J = posture::vocal_process_jacobian(p, theta);
  const JointState<double> q{0, 0, theta, 0, 0};
  const double ox = posture::xi02_at(p, 0.0, theta) - p.x_caj_m;  // offset of the vocal process from the joint
  const double oy = posture::psi02(p, q) - p.y_caj_m;
  CHECK(J[0][2] == Approx(-oy).margin(1e-12));
  CHECK(J[1][2] == Approx(ox).margin(1e-12));
  // The problem's moment is the virtual work of the posterior spring ½ K_p (φ(L) − φ_vp)², with
  // the vocal process's rotation φ_vp measured in the fold's (clockwise) sense from the geometry:
  // the counterclockwise angle of its offset from the joint, atan2, at θ_a ± δ.
  CoupledSettings st = two_way(0.05);
  st.elements = 20;
  const ActivationPath here{{0.2, 0.2, 0, 0, 0.1}, {0.2, 0.2, 0, 0, 0.1}};
  CoupledSettings one = st;
  one.coupling = Coupling::one_way;
  const CoupledSolution s = run_shape(one, here.start);
  CoupledProblem problem(st, here);
  const Eigen::VectorXd x = problem.pack(s.posture.q, s.beam.u);
  const VocalProcessLoad F = problem.fold_load(x, 0.0);
  const double phi_L = s.beam.u[s.beam.u.size() - 1];
  const JointState<double> q0 = s.posture.q;
  auto ccw_angle = [&](double dtheta) {
    JointState<double> q = q0;
    q.theta_a += dtheta;
    const double vx = posture::xi02_at(p, q.xi_a, q.theta_a) - (p.x_caj_m + q.xi_a);
    const double vy = posture::psi02(p, q) - (p.y_caj_m + q.psi_a - p.Lg0_m * (q.eps_r + q.eps_t));
    return std::atan2(vy, vx);
  };
  auto spring = [&](double dtheta) {
    const double phi_vp = -(ccw_angle(dtheta) - ccw_angle(0.0));  // clockwise
    return 0.5 * st.beam.K_p_N_m_per_rad * (phi_L - phi_vp) * (phi_L - phi_vp);
  };
  CHECK(phi_L != 0.0);
  CHECK(F.moment_N_m == Approx(-(spring(1e-6) - spring(-1e-6)) / 2e-6).epsilon(1e-6));
}

TEST_CASE("a very soft fold recovers the one-way model: the change falls with the fold's stiffness", "[solvers][two-way]") {
  // Moduli and active stress scaled by f: the moments and the contact forces scale with f, so
  // the fold's load on the arytenoid vanishes and the two-way posture tends to the one-way one.
  const Activations a{0.3, 0.3, 0, 0, 0.4};
  std::vector<double> change;
  for (double f : {1e-2, 1e-3, 1e-4}) {
    CoupledSettings st = two_way();
    for (LayerParameters& l : st.beam.layers) {
      l.law.m_Pa *= f;
      l.law.sigma_a_max_Pa *= f;
    }
    st.beam.K_r_N_m_per_rad *= f;
    st.beam.K_col_N_per_m2 *= f;
    const CoupledSolution s = run_shape(st, a);
    REQUIRE(s.status == SolverStatus::converged);
    change.push_back(std::abs(s.posture.outputs.xi02 - s.two_way->one_way_posture.xi02));
    INFO("f " << f << ": |xi02 two-way - one-way| " << change.back() << " m, R_L " << s.shape.posterior_reaction_N << " N");
    CHECK(std::abs(s.shape.posterior_reaction_N) < 20.0 * f);
  }
  CHECK(change[0] / change[1] == Approx(10).epsilon(0.1));
  CHECK(change[1] / change[2] == Approx(10).epsilon(0.1));
  CHECK(change[2] < 2e-6);  // 1 µm of vocal-process travel at f = 1e-4
}
