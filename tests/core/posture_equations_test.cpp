#include <catch2/catch.hpp>
#include <array>
#include <cctype>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <unsupported/Eigen/AutoDiff>

#include "vfbeam/core/posture_model.hpp"

using namespace vfbeam;

TEST_CASE("passive law: zero below eps1, linear, then exponential with a C1 join", "[core]") {
  const PostureParameters p = posture_parameter_set("Alzamendi2020");
  const TissueParameters& ta = p[Tissue::ta];
  CHECK(posture::passive_stress(ta, ta.eps1 - 0.01) == 0.0);
  CHECK(posture::passive_stress(ta, 0.0) == Approx(-(ta.sigma0_Pa / ta.eps1) * (0.0 - ta.eps1) +
                                                    ta.sigma2_Pa * (std::exp(ta.B * 0.05) - 1 - ta.B * 0.05)));
  const double h = 1e-7;
  const double left = (posture::passive_stress(ta, ta.eps2) - posture::passive_stress(ta, ta.eps2 - h)) / h;
  const double right = (posture::passive_stress(ta, ta.eps2 + h) - posture::passive_stress(ta, ta.eps2)) / h;
  CHECK(left == Approx(right).epsilon(1e-4));
}

TEST_CASE("active law vanishes outside its parabola and for passive tissues", "[core]") {
  const PostureParameters p = posture_parameter_set("Alzamendi2020");
  const TissueParameters& lca = p[Tissue::lca];
  CHECK(posture::active_stress(lca, 1.0, lca.eps_m) == Approx(lca.sigma_m_Pa));
  CHECK(posture::active_stress(lca, 1.0, lca.eps_m + 1.0) == 0.0);
  CHECK(posture::active_stress(p[Tissue::lig], 1.0, 0.0) == 0.0);
}

TEST_CASE("geometry: rest vocal process, R_CAJ and the fold length identity", "[core]") {
  const PostureModel m(posture_parameter_set("Alzamendi2020"));
  const JointState<double> zero{0, 0, 0, 0, 0};
  const PostureOutputs o = m.outputs(zero);
  CHECK(o.xi02 == Approx(4.0e-3));
  CHECK(m.params().R_caj_m() == Approx(0.011799153).epsilon(1e-7));
  const JointState<double> q{-1e-3, 2e-4, 0.08, 0.02, 0.05};
  const PostureOutputs oq = m.outputs(q);
  // Lg0 − ψ02 = Lg0 (1 + ε_VF) (docs/posture.md §9.2).
  CHECK(m.params().Lg0_m - oq.psi02 == Approx(oq.length).epsilon(1e-12));
  // The LCA/IA/PCA strains are −0.7 γ/L0 θ_a (docs/posture.md §4 numbers).
  const auto e = posture::tissue_strains(m.params(), q);
  CHECK(e[0] == Approx(-0.190313 * 0.08).epsilon(1e-5));
  CHECK(e[1] == Approx(0.248387 * 0.08).epsilon(1e-5));
  CHECK(e[2] == Approx(0.2562 * 0.08).epsilon(1e-5));
}

TEST_CASE("PGO area: trapezoid and the documented negative-product quirk", "[core]") {
  const PostureModel m(posture_parameter_set("Alzamendi2020"));
  // Open posture: width and length positive.
  const PostureOutputs open = m.outputs({0, 0, -0.1, 0, 0});
  CHECK(open.pgo_area > 0);
  CHECK(open.pgo_area == Approx((open.xi02 + 3e-3) * (open.psi02 + 2e-3)).epsilon(1e-3));
  // Width negative and ψ02 behind the posterior wall: the original's max(0, ·) of a positive
  // product of two negative factors (docs/posture.md §9.4 edge case, reproduced).
  const PostureOutputs quirk = m.outputs({-8e-3, -5e-3, 0.0, 0.0, 0.0});
  CHECK(quirk.xi02 + 3e-3 + quirk.xi_a < 0);
  CHECK(quirk.psi02 < -2e-3);
  CHECK(quirk.pgo_area > 0);
}

TEST_CASE("collision search: the original loop stops on its cap, the closed form is converged", "[core]") {
  const PostureParameters p = posture_parameter_set("Alzamendi2020");
  const double xi_a = -3.33e-3, theta_a = 0.08;
  const double th_orig = posture::collision_angle(p, xi_a, theta_a, CollisionSearch::original);
  const double th_exact = posture::collision_angle(p, xi_a, theta_a, CollisionSearch::closed_form);
  CHECK(posture::xi02_at(p, xi_a, th_exact) == Approx(1e-6).epsilon(1e-9));
  CHECK(th_exact == Approx(0.068).margin(2e-3));  // docs/posture.md §7.4
  // The capped descent moves toward the root but does not reach it.
  CHECK(std::abs(th_orig - th_exact) < std::abs(theta_a - th_exact));
  CHECK(std::abs(th_orig - th_exact) > 1e-6);
  // At ξ_a = 0 the closed form lands on the root of the other start as well.
  const double th0 = posture::collision_angle(p, 0.0, 0.2, CollisionSearch::closed_form);
  CHECK(posture::xi02_at(p, 0.0, th0) == Approx(1e-6).epsilon(1e-9));
  CHECK(th0 == Approx(0.484).margin(1e-3));
}

TEST_CASE("collision search: the rotating loop is the original loop to rounding, on the cap and where it stops early",
          "[core]") {
  const PostureParameters p = posture_parameter_set("Alzamendi2020");
  int early = 0, capped = 0;
  for (double xi = -5e-3; xi <= 1e-3; xi += 2.5e-4)
    for (double th = -0.3; th <= 0.6; th += 0.05) {
      if (!(posture::xi02_at(p, xi, th) <= 0.0)) continue;  // where the reaction asks for it
      const double fast = posture::detail::collision_search(p, xi, th);
      const double original = posture::detail::original_collision_search(p, xi, th);
      CHECK(std::abs(fast - original) < 1e-12);
      const double x = posture::xi02_at(p, xi, original);
      (x > 0.0 && x < 1e-6 ? early : capped) += 1;
    }
  // Penetrations below about 6.4 µm: the update removes 2 % of the way to 1 µm per step, so the
  // loop ends early, inside (0, 1 µm).
  for (double th = -0.3; th <= 0.6; th += 0.1)
    for (double depth : {0.0, 1e-8, 1e-7, 5e-7, 1e-6, 2e-6, 4e-6, 6e-6, 8e-6}) {
      const double xi = -depth - posture::xi02_at(p, 0.0, th);
      const double fast = posture::detail::collision_search(p, xi, th);
      const double original = posture::detail::original_collision_search(p, xi, th);
      CHECK(std::abs(fast - original) < 1e-12);
      const double x = posture::xi02_at(p, xi, original);
      (x > 0.0 && x < 1e-6 ? early : capped) += 1;
    }
  INFO("early " << early << ", capped " << capped);
  CHECK(early > 30);  // both kinds of end are covered
  CHECK(capped > 100);
}

TEST_CASE("collision search under automatic differentiation: two partials, the chain rule, the loop's own derivative",
          "[core]") {
  using AD5 = Eigen::AutoDiffScalar<Eigen::Matrix<double, 5, 1>>;
  const PostureParameters p = posture_parameter_set("Alzamendi2020");
  for (const auto& [xi, th] : {std::pair{-3.33e-3, 0.08}, std::pair{-1e-4, 0.3}, std::pair{-2e-3, -0.05}}) {
    // Unit seeds as in the posture Jacobian (ξ_a is component 0, θ_a component 2): the result is
    // the rotating loop's, run on the five-partial scalar itself, to the bit, and the original
    // loop's (sin and cos at every iterate) to rounding.
    const AD5 xa(xi, 5, 0), ta(th, 5, 2);
    const AD5 fast = posture::collision_angle(p, xa, ta, CollisionSearch::original);
    const AD5 loop = posture::detail::collision_search(p, xa, ta);
    const AD5 original = posture::detail::original_collision_search(p, xa, ta);
    CHECK(fast.value() == loop.value());
    CHECK(fast.value() == posture::collision_angle(p, xi, th, CollisionSearch::original));
    for (int k = 0; k < 5; ++k) CHECK(fast.derivatives()[k] == loop.derivatives()[k]);
    CHECK(std::abs(fast.value() - original.value()) < 1e-12);
    for (int k = 0; k < 5; ++k) CHECK(fast.derivatives()[k] == Approx(original.derivatives()[k]).epsilon(1e-9).margin(1e-12));
    // The derivative is the search's: central differences of the double search.
    const double h = 1e-9;
    auto f = [&](double x, double t) { return posture::collision_angle(p, x, t, CollisionSearch::original); };
    CHECK(fast.derivatives()[0] == Approx((f(xi + h, th) - f(xi - h, th)) / (2 * h)).epsilon(1e-5));
    CHECK(fast.derivatives()[2] == Approx((f(xi, th + h) - f(xi, th - h)) / (2 * h)).epsilon(1e-5));
    CHECK(fast.derivatives()[1] == 0.0);
    // General seeds: the chain rule on the two partials.
    AD5 xg(xi, Eigen::Matrix<double, 5, 1>(0.3, -1.0, 2.0, 0.0, 0.5));
    AD5 tg(th, Eigen::Matrix<double, 5, 1>(1.5, 0.25, -0.7, 3.0, 0.0));
    const AD5 g = posture::collision_angle(p, xg, tg, CollisionSearch::original);
    const AD5 gl = posture::detail::original_collision_search(p, xg, tg);
    for (int k = 0; k < 5; ++k) {
      CHECK(g.derivatives()[k] == Approx(fast.derivatives()[0] * xg.derivatives()[k] + fast.derivatives()[2] * tg.derivatives()[k]));
      CHECK(g.derivatives()[k] == Approx(gl.derivatives()[k]).epsilon(1e-12).margin(1e-14));
    }
  }
}

TEST_CASE("muscles by name: model order, names in any case with or without a_, activations indexed by muscle", "[core]") {
  using vfbeam::Muscle;
  CHECK(vfbeam::kMuscles.size() == 5);
  CHECK(vfbeam::muscles_at({4, 0, 2}) == std::vector<Muscle>{Muscle::ta, Muscle::lca, Muscle::pca});
  CHECK_THROWS_AS(vfbeam::muscles_at({5}), std::out_of_range);
  CHECK_THROWS_AS(vfbeam::muscles_at({-1}), std::out_of_range);
  for (std::size_t k = 0; k < vfbeam::kMuscles.size(); ++k) {
    const Muscle m = vfbeam::kMuscles[k];
    CHECK(vfbeam::index_of(m) == k);
    CHECK(std::string(vfbeam::to_string(m)) == vfbeam::kMuscleNames[k]);  // one table (muscle.hpp)
    CHECK(vfbeam::muscle_named(vfbeam::to_string(m)) == m);
    std::string upper = std::string("A_") + vfbeam::to_string(m);
    for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    CHECK(vfbeam::muscle_named(upper) == m);
  }
  CHECK_FALSE(vfbeam::muscle_named("tongue"));
  CHECK_FALSE(vfbeam::muscle_named("a_"));
  CHECK_FALSE(vfbeam::muscle_named(""));
  vfbeam::Activations a{0.1, 0.2, 0.3, 0.4, 0.5};
  CHECK(a[Muscle::lca] == 0.1);
  CHECK(a[Muscle::ct] == 0.4);
  a[Muscle::ta] = 0.9;
  CHECK(a.ta == 0.9);
  CHECK(a.muscle(static_cast<int>(vfbeam::index_of(Muscle::ia))) == a[Muscle::ia]);
  vfbeam::PerMuscle<bool> seen;
  seen[Muscle::pca] = true;
  CHECK(seen.values == std::array<bool, 5>{false, false, true, false, false});
}

TEST_CASE("a value per muscle: by Muscle or by position, to and from the std::array of model order", "[core]") {
  using vfbeam::Muscle;
  using vfbeam::PerMuscle;
  PerMuscle<double> v{0.1, 0.2, 0.3, 0.4, 0.5};
  CHECK(v[Muscle::pca] == 0.3);
  CHECK(v[std::size_t{3}] == 0.4);
  const std::array<double, 5>& a = v;  // the model-order view
  CHECK(a[4] == 0.5);
  CHECK(a.data() == v.data());
  PerMuscle<double> w = std::array<double, 5>{0.1, 0.2, 0.3, 0.4, 0.5};
  CHECK(w == v);
  w[Muscle::lca] = 1.0;
  CHECK(w != v);
  double sum = 0;
  for (double x : w) sum += x;
  CHECK(sum == Approx(2.4));
  CHECK(PerMuscle<bool>{}.size() == 5);
}
