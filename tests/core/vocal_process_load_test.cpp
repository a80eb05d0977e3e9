// The vocal-process load of two-way coupling (docs/variants.md §2): its generalised
// forces against the virtual work of the force on the vocal process, its validation, and how it
// enters the static balance and the dynamics of the posture model.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "vfbeam/core/invalid_input.hpp"
#include "vfbeam/core/posture_model.hpp"
#include "vfbeam/core/vocal_process_load.hpp"

using namespace vfbeam;

namespace {

/// Joint states around the physiological range, the collision side included (ξ02 < 0).
std::vector<JointState<double>> sample_states() {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  std::vector<JointState<double>> qs{{0, 0, 0, 0, 0}, {-3.8e-3, 0, 0.05, 0, 0}};
  for (int k = 0; k < 8; ++k)
    qs.push_back({-2e-3 + 2e-3 * U(rng), 1e-3 * U(rng), 0.3 * U(rng), 0.05 * U(rng), 0.1 * U(rng)});
  return qs;
}

double* coordinate(JointState<double>& q, int j) {
  double* v[5] = {&q.xi_a, &q.psi_a, &q.theta_a, &q.eps_t, &q.eps_r};
  return v[j];
}

/// Q written out from the formulas of docs/variants.md §2, independently of the header.
std::array<double, 3> spec_Q(const PostureParameters& p, double theta, const VocalProcessLoad& F) {
  const double c = p.x_caj_m - p.x02_rest_m, y = p.y_caj_m;
  const double dxi_dth = c * std::sin(theta) + y * std::cos(theta);
  const double dpsi_dth = y * std::sin(theta) - c * std::cos(theta);
  return {F.fx_N, F.fy_N, F.fx_N * dxi_dth + F.fy_N * dpsi_dth + F.moment_N_m};
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

TEST_CASE("vocal-process Jacobian: central differences of xi02 and psi02 (spec 9.2)", "[core][two-way]") {
  const PostureParameters p = posture_parameter_set("Alzamendi2020");
  const PostureModel m(p);
  for (const JointState<double>& q : sample_states()) {
    const auto J = posture::vocal_process_jacobian(p, q.theta_a);
    const double h[3] = {1e-7, 1e-7, 1e-6};
    for (int j = 0; j < 3; ++j) {
      JointState<double> qp = q, qm = q;
      *coordinate(qp, j) += h[j];
      *coordinate(qm, j) -= h[j];
      const PostureOutputs op = m.outputs(qp), om = m.outputs(qm);
      const double dxi = (op.xi02 - om.xi02) / (2 * h[j]);
      const double dpsi = (op.psi02 - om.psi02) / (2 * h[j]);
      INFO("theta_a = " << q.theta_a << ", column " << j);
      CHECK(dxi == Approx(J[0][j]).margin(1e-9));
      CHECK(dpsi == Approx(J[1][j]).margin(1e-9));
    }
  }
}

TEST_CASE("vocal-process load: Q . dq is the virtual work F . d(xi02, psi02)", "[core][two-way]") {
  const PostureParameters p = posture_parameter_set("Alzamendi2020");
  const PostureModel m(p);
  const VocalProcessLoad F{0.5 * std::cos(0.1), 0.5 * std::sin(0.1), 0.0};
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (const JointState<double>& q : sample_states()) {
    const auto Q = posture::vocal_process_generalized_forces(p, q, F);
    // Along each coordinate and along random directions δq = (δξ_a, δψ_a, δθ_a).
    for (int k = 0; k < 6; ++k) {
      double dq[3] = {0, 0, 0};
      if (k < 3) dq[k] = 1.0;
      else dq[0] = 1e-2 * U(rng), dq[1] = 1e-2 * U(rng), dq[2] = U(rng);
      const double h = 1e-6;
      JointState<double> qp = q, qm = q;
      for (int j = 0; j < 3; ++j) {
        *coordinate(qp, j) += h * dq[j];
        *coordinate(qm, j) -= h * dq[j];
      }
      const double dxi = (posture::xi02_at(p, qp.xi_a, qp.theta_a) - posture::xi02_at(p, qm.xi_a, qm.theta_a)) / (2 * h);
      const double dpsi = (posture::psi02(p, qp) - posture::psi02(p, qm)) / (2 * h);
      const double work = F.fx_N * dxi + F.fy_N * dpsi;
      const double Qdq = Q[0] * dq[0] + Q[1] * dq[1] + Q[2] * dq[2];
      INFO("theta_a = " << q.theta_a << ", direction " << k);
      CHECK(Qdq == Approx(work).epsilon(1e-7).margin(1e-11));
    }
    // The moment enters the third entry as is; the CTJ strains do no work in Q (docs/variants.md §2 uses
    // ∂/∂(ξ_a, ψ_a, θ_a) only).
    const auto QM = posture::vocal_process_generalized_forces(p, q, VocalProcessLoad{F.fx_N, F.fy_N, 2e-4});
    CHECK(QM[0] == Q[0]);
    CHECK(QM[1] == Q[1]);
    CHECK(QM[2] - Q[2] == Approx(2e-4).epsilon(1e-12));
    const auto S = spec_Q(p, q.theta_a, F);
    for (int i = 0; i < 3; ++i) CHECK(Q[i] == Approx(S[i]).epsilon(1e-14).margin(1e-18));
  }
}

TEST_CASE("a lateral force abducts: at rest Q_theta has the sign of -fx (y_CAJ < 0)", "[core][two-way]") {
  const PostureParameters p = posture_parameter_set("Alzamendi2020");
  const auto Q = posture::vocal_process_generalized_forces(p, JointState<double>{0, 0, 0, 0, 0},
                                                           VocalProcessLoad{1.0, 0.0, 0.0});
  CHECK(Q[0] == 1.0);
  CHECK(Q[2] == Approx(p.y_caj_m));  // ∂ξ02/∂θ_a at θ_a = 0 is y_CAJ = −10.1 mm
  CHECK(Q[2] < 0.0);                 // a negative (abductory) moment
}

TEST_CASE("a non-finite vocal-process load is rejected, naming its component", "[core][two-way]") {
  PostureModel m(posture_parameter_set("Alzamendi2020"));
  CHECK_THROWS_AS(m.set_vocal_process_load({NAN, 0, 0}), InvalidInput);
  CHECK_THROWS_WITH(m.set_vocal_process_load({NAN, 0, 0}), Catch::Contains("vocal_process_load.fx_N"));
  CHECK_THROWS_WITH(m.set_vocal_process_load({0, INFINITY, 0}), Catch::Contains("vocal_process_load.fy_N"));
  CHECK_THROWS_WITH(m.set_vocal_process_load({0, 0, -INFINITY}), Catch::Contains("vocal_process_load.moment_N_m"));
  try {
    m.set_vocal_process_load({0, NAN, 0});
  } catch (const InvalidInput& e) {
    CHECK(e.parameter() == "vocal_process_load.fy_N");
  }
  // A rejected load leaves the model's load as it was.
  CHECK(m.vocal_process_load().is_zero());
  m.set_vocal_process_load({0.1, -0.2, 1e-3});
  CHECK(m.vocal_process_load().fy_N == -0.2);
  CHECK_THROWS(m.set_vocal_process_load({0.1, -0.2, NAN}));
  CHECK(m.vocal_process_load().moment_N_m == 1e-3);
}

TEST_CASE("a zero vocal-process load leaves static_residual and dynamics bit-identical", "[core][two-way]") {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (const std::string& set : posture_set_names())
    for (bool collision : {true, false}) {
      PostureModelOptions o;
      o.collision = collision;
      const PostureModel plain(posture_parameter_set(set), o);
      PostureModel zero(posture_parameter_set(set), o);
      zero.set_vocal_process_load({0.0, -0.0, 0.0});
      for (const JointState<double>& q : sample_states()) {
        const Activations a{U(rng), U(rng), U(rng), U(rng), U(rng)};
        // The static residual against the balance template without any load.
        const auto r0 = posture::static_residual(plain.params(), q, a, o);
        const auto r1 = plain.static_residual(q, a), r2 = zero.static_residual(q, a);
        for (int i = 0; i < 5; ++i) {
          CHECK(same_bits(r1[i], r0[i]));
          CHECK(same_bits(r2[i], r0[i]));
        }
        PostureState y = plain.steady_state_of(q, a);
        y[PostureStateIndex::xi_a_dot] = 1e-3 * U(rng);
        y[PostureStateIndex::theta_a_dot] = 0.1 * U(rng);
        PostureState d1, d2;
        plain.dynamics(y, a, d1);
        zero.dynamics(y, a, d2);
        for (int i = 0; i < kPostureStateSize; ++i) CHECK(same_bits(d1[i], d2[i]));
      }
    }
}

TEST_CASE("the load enters the static balance and the dynamics as +Q in the CAJ rows only", "[core][two-way]") {
  const PostureParameters p = posture_parameter_set("Alzamendi2020");
  const PostureModel plain(p);
  PostureModel loaded(p);
  const VocalProcessLoad F{0.5 * std::cos(0.1), 0.5 * std::sin(0.1), 3e-4};
  loaded.set_vocal_process_load(F);
  const Activations a{0.6, 0.5, 0.1, 0.3, 0.4};
  for (const JointState<double>& q : sample_states()) {
    const auto Q = spec_Q(p, q.theta_a, F);
    const auto r0 = plain.static_residual(q, a), r1 = loaded.static_residual(q, a);
    INFO("theta_a = " << q.theta_a);
    for (int i = 0; i < 3; ++i) CHECK(r1[i] - r0[i] == Approx(Q[i]).epsilon(1e-12).margin(1e-12 * std::abs(r0[i])));
    CHECK(r1[3] == r0[3]);
    CHECK(r1[4] == r0[4]);
    // The dynamics: the accelerations of ξ_a, ψ_a, θ_a change by Q / (M_a, M_a, I_a), nothing else.
    PostureState y = plain.steady_state_of(q, a);
    y[PostureStateIndex::theta_a_dot] = 0.05;
    PostureState d0, d1;
    plain.dynamics(y, a, d0);
    loaded.dynamics(y, a, d1);
    using I = PostureStateIndex;
    CHECK(d1[I::xi_a_dot] - d0[I::xi_a_dot] == Approx(Q[0] / p.M_a_kg).epsilon(1e-9));
    CHECK(d1[I::psi_a_dot] - d0[I::psi_a_dot] == Approx(Q[1] / p.M_a_kg).epsilon(1e-9));
    CHECK(d1[I::theta_a_dot] - d0[I::theta_a_dot] == Approx(Q[2] / p.I_a_kg_m2).epsilon(1e-9));
    for (int i : {0, 2, 4, 6, 7, 8, 9}) CHECK(d1[i] == d0[i]);
    for (int i = 10; i < kPostureStateSize; ++i) CHECK(d1[i] == d0[i]);
  }
}
