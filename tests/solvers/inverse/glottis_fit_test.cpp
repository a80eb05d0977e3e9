// The inverse problem (glottis_fit.hpp): the observed half-gap's state gradient and the
// misfit's sensitivities against finite differences (of the state, and of whole point solves),
// the pattern penalties against the classifier, the identifiability analysis on matrices with a
// known null space, round trips from known activations with added noise, the coverage of the
// intervals over many noise draws, partial observations, features, and bad input.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <string>

#include <Eigen/Dense>

#include "vfbeam/core/invalid_input.hpp"
#include "vfbeam/solvers/inverse/glottis_fit.hpp"

using namespace vfbeam;

namespace {

CoupledSettings settings40() {
  CoupledSettings s;
  s.elements = 40;
  return s;
}

/// The identifiable hourglass case: CT and TA fitted with LCA = IA = 0.3 held (and PCA = 0).
constexpr Activations kHourglassTruth{0.3, 0.3, 0.0, 0.3, 0.1};
FitOptions ct_ta_fit(int starts) {
  FitOptions fo;
  fo.parameters.free = {false, false, false, true, true};
  fo.parameters.fixed = kHourglassTruth;
  fo.starts = starts;
  return fo;
}

/// The model's half-gap at activations a at n points evenly over [from, to] × the fold's x1
/// extent, plus Gaussian noise σ (seeded; σ = 0: none). The observation's noise_m is σ (or
/// 20 µm without noise).
GlottisObservation observe(const CoupledSettings& st, const Activations& a, double from, double to, int n,
                           double sigma, unsigned seed) {
  GlottisObservation o = observe_model(st, a, from, to, n, sigma > 0 ? sigma : 20e-6);
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma > 0 ? sigma : 1.0);
  for (double& x2 : o.x2_m) x2 += sigma > 0 ? noise(rng) : 0.0;
  return o;
}

std::vector<double> free_values(const FitParameters& fp, const Activations& a) {
  std::vector<double> p;
  for (Muscle m : fp.free_muscles()) p.push_back(a[m]);
  return p;
}

/// RMS of the model's half-gap against the observation at activations a [m].
double rms_at(const CoupledSettings& st, const GlottisObservation& o, const FitParameters& fp, const Activations& a) {
  GlottisMisfit m(st, o, fp);
  Eigen::VectorXd r;
  const std::vector<double> p = free_values(fp, a);
  REQUIRE(m.evaluate(p.data(), r, nullptr));
  return m.rms_m(r);
}

bool inside(const ActivationInterval& iv, double v) { return iv.lower - 1e-9 <= v && v <= iv.upper + 1e-9; }

/// Central differences of whole point solves against the misfit's Jacobian, column by column.
void check_sensitivities(const CoupledSettings& st, const GlottisObservation& o, const FitParameters& fp,
                         const Activations& a, double rel_tol) {
  GlottisMisfit m(st, o, fp);
  std::vector<double> p = free_values(fp, a);
  Eigen::VectorXd r, rp, rm;
  Eigen::MatrixXd J;
  REQUIRE(m.evaluate(p.data(), r, &J));
  for (int j = 0; j < m.parameters(); ++j) {
    const double h = 1e-6;
    std::vector<double> q = p;
    q[static_cast<std::size_t>(j)] += h;
    REQUIRE(m.evaluate(q.data(), rp, nullptr));
    q[static_cast<std::size_t>(j)] -= 2 * h;
    REQUIRE(m.evaluate(q.data(), rm, nullptr));
    const Eigen::VectorXd fd = (rp - rm) / (2 * h);
    INFO("column " << j << " (" << to_string(fp.free_muscles()[static_cast<std::size_t>(j)]) << "): |J| = "
                   << J.col(j).norm() << ", |fd - J| = " << (fd - J.col(j)).norm());
    CHECK((fd - J.col(j)).norm() <= rel_tol * J.col(j).norm() + 1e-6);
  }
}

}  // namespace

TEST_CASE("the half-gap at given x1 interpolates the profile, and its state gradient matches differences",
          "[solvers][fit]") {
  const CoupledSettings st = settings40();
  const Activations a{0.6, 0.6, 0.0, 0.3, 0.1};
  CoupledModel model(st);
  const CoupledSolution s = model.solve(a);
  REQUIRE(succeeded(s.status));
  CoupledProblem p(st, ActivationPath{a, a});
  const Eigen::VectorXd x = p.pack(s.posture.q, s.beam.u);
  // At the nodes' own x1 the half-gap is the node's x2; beyond the fold's end, the posterior gap.
  std::vector<double> x1;
  for (Eigen::Index k = 0; k < s.shape.nodes.size(); k += 5) x1.push_back(s.shape.nodes.x1_m[k]);
  x1.push_back(s.shape.nodes.x1_m[s.shape.nodes.size() - 1] * 1.05);
  Eigen::VectorXd g;
  Eigen::MatrixXd G;
  int beyond = 0;
  GlottalFrame(p).half_gaps_at(x, 0.0, x1, g, &G, &beyond);
  CHECK(beyond == 1);
  for (std::size_t i = 0; i + 1 < x1.size(); ++i)
    CHECK(g[static_cast<Eigen::Index>(i)] == Approx(s.shape.nodes.x2_m[static_cast<Eigen::Index>(5 * i)]).margin(1e-12));
  // Beyond the end: along the end's tangent, of slope tan(θ_G − atan w'(L)).
  const Eigen::Index last = s.shape.nodes.size() - 1;
  const double slope = std::tan(s.posture.outputs.theta_g - std::atan(s.shape.nodes.dw[last]));
  CHECK(g[g.size() - 1] == Approx(s.shape.posterior_gap_m + slope * 0.05 * s.shape.nodes.x1_m[last]).margin(1e-12));
  // Mid-element positions too, for the gradient.
  std::vector<double> mid;
  for (int i = 0; i < 18; ++i) mid.push_back(s.shape.nodes.x1_m[s.shape.nodes.size() - 1] * (0.013 + 0.06 * i));  // the last beyond the end
  GlottalFrame(p).half_gaps_at(x, 0.0, mid, g, &G);
  std::mt19937 rng(3);
  std::normal_distribution<double> n01;
  Eigen::VectorXd d(x.size());
  for (Eigen::Index i = 0; i < d.size(); ++i) d[i] = n01(rng) * (i < 5 ? 1e-3 : std::abs(x[i]) + 1e-6);
  const double h = 1e-4;
  Eigen::VectorXd gp, gm;
  GlottalFrame(p).half_gaps_at(x + h * d, 0.0, mid, gp);
  GlottalFrame(p).half_gaps_at(x - h * d, 0.0, mid, gm);
  const Eigen::VectorXd fd = (gp - gm) / (2 * h), an = G * d;
  INFO("|G d| = " << an.norm() << ", |fd - G d| = " << (fd - an).norm());
  CHECK((fd - an).norm() <= 1e-6 * an.norm());
}

TEST_CASE("the misfit's sensitivities match finite differences of whole point solves", "[solvers][fit]") {
  const Activations a{0.55, 0.5, 0.1, 0.25, 0.2};
  FitParameters fp;
  fp.priors[1] = ActivationPrior{0.4, 0.1};
  SECTION("profile, numeric features and priors (Euler-Bernoulli, one-way)") {
    const CoupledSettings st = settings40();
    GlottisObservation o = observe(st, a, 0.0, 0.97, 25, 0.0, 1);
    o.posterior_gap_m = MeasuredValue{3e-4, 5e-5};
    o.max_gap_m = MeasuredValue{6e-4, 5e-5};
    o.gap_area_m2 = MeasuredValue{1e-5, 1e-6};
    o.glottic_angle_deg = MeasuredValue{5.0, 1.0};
    // The gap-area row agrees to 1e-2 only (the others to 1e-8): 1e-3 of the column.
    check_sensitivities(st, o, fp, a, 1e-3);
  }
  SECTION("the whole fold observed and its length given") {
    const CoupledSettings st = settings40();
    GlottisObservation o = observe(st, a, 0.0, 1.0, 25, 0.0, 1);
    o.extent = ObservationExtent::whole;
    o.fold_length_m = MeasuredValue{0.0145, 2e-4};
    // The end's row is differenced along the state tangent, as the numeric features are.
    check_sensitivities(st, o, fp, a, 1e-3);
  }
  SECTION("Timoshenko beam") {
    CoupledSettings st = settings40();
    st.beam.theory = BeamTheory::timoshenko;
    check_sensitivities(st, observe(st, a, 0.0, 0.97, 25, 0.0, 1), fp, a, 1e-5);
  }
  SECTION("two-way coupling") {
    CoupledSettings st = settings40();
    st.coupling = Coupling::two_way;
    check_sensitivities(st, observe(st, a, 0.2, 0.9, 25, 0.0, 1), fp, a, 1e-3);  // the joint solve's tolerance
  }
  SECTION("a partial observation and some muscles fixed") {
    const CoupledSettings st = settings40();
    FitParameters part;
    part.free = {false, false, true, true, true};
    part.fixed = a;
    check_sensitivities(st, observe(st, a, 0.6, 0.97, 9, 0.0, 1), part, a, 1e-5);
  }
}

TEST_CASE("Halton points fill the box and do not repeat", "[solvers][fit]") {
  // The first points in base 2 are the van der Corput sequence 1/2, 1/4, 3/4, 1/8, …
  CHECK(halton_point(0, 1)[0] == 0.5);
  CHECK(halton_point(1, 1)[0] == 0.25);
  CHECK(halton_point(2, 1)[0] == 0.75);
  CHECK(halton_point(0, 2)[1] == Approx(1.0 / 3));
  // Any axis-aligned half of the unit cube holds about half of 64 points.
  for (int d = 0; d < 5; ++d) {
    int low = 0;
    for (int i = 0; i < 64; ++i) {
      const double v = halton_point(i, 5)[static_cast<std::size_t>(d)];
      CHECK(v > 0.0);
      CHECK(v < 1.0);
      low += v < 0.5 ? 1 : 0;
    }
    CHECK(std::abs(low - 32) <= 4);
  }
}

TEST_CASE("identifiability names the determined combinations of a matrix with a known null space",
          "[solvers][fit]") {
  // Columns (lca, ia, ta): the data see a_lca + a_ia and a_ta, not a_lca − a_ia.
  Eigen::MatrixXd S(3, 3);
  S << 100, 100, 0, 50, 50, 0, 0, 0, 40;
  const Identifiability id = analyse_identifiability(S, {Muscle::lca, Muscle::ia, Muscle::ta});
  REQUIRE(id.directions.size() == 3);
  CHECK(id.directions[0].combination == "a_lca + a_ia");
  CHECK(id.directions[0].singular_value == Approx(std::sqrt(2.0 * 12500)));
  CHECK(id.directions[1].combination == "a_ta");
  CHECK(id.directions[2].singular_value == Approx(0.0).margin(1e-12));
  CHECK(id.directions[2].determination == Determination::not_determined);
  CHECK(id.summary.rfind("only a_lca + a_ia and a_ta are determined", 0) == 0);
  const Eigen::MatrixXd C = linearised_covariance(S);
  CHECK(std::isinf(C(0, 0)));
  CHECK(std::isinf(C(1, 1)));
  CHECK(C(2, 2) == Approx(1.0 / 1600));
  // Full rank: the covariance is (SᵀS)⁻¹.
  Eigen::MatrixXd F(4, 2);
  F << 1, 2, 3, 4, 5, 6, 7, 9;
  const Eigen::MatrixXd Cf = linearised_covariance(F), ref = (F.transpose() * F).inverse();
  CHECK((Cf - ref).norm() <= 1e-12 * ref.norm());
}

TEST_CASE("the shape determines at most three combinations of the five activations", "[solvers][fit]") {
  // The beam sees the activations only through ε̄, θ_G and a_ta: two directions are null.
  const CoupledSettings st = settings40();
  const Activations a{0.3, 0.4, 0.1, 0.2, 0.1};
  const GlottisObservation o = observe(st, a, 0.0, 1.0, 25, 0.0, 1);
  GlottisMisfit m(st, o, FitParameters{});
  const std::vector<double> p = free_values(FitParameters{}, a);
  Eigen::VectorXd r;
  Eigen::MatrixXd J;
  REQUIRE(m.evaluate(p.data(), r, &J));
  const Identifiability id = analyse_identifiability(J, m.free_muscles());
  const std::vector<double> sv = id.singular_values();
  CHECK(sv[2] > 1e-3 * sv[0]);
  CHECK(sv[3] <= 1e-9 * sv[0]);
  CHECK(sv[4] <= 1e-9 * sv[0]);
  CHECK(id.directions[3].determination == Determination::not_determined);
  CHECK(id.summary.rfind("only ", 0) == 0);
}

TEST_CASE("round trips: noisy shapes of known activations are fitted at least as well as the truth explains them",
          "[solvers][fit]") {
  const CoupledSettings st = settings40();
  std::vector<Activations> truths{{1, 1, 0, 0, 0}, {0, 0, 0, 0, 1}, {0.6, 0.6, 0, 0, 0.3}, {0.45, 0.45, 0, 0, 0.7},
                                  {0.45, 0.45, 0.6, 0, 0.7}};
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 3; ++i) truths.push_back({u(rng), u(rng), 0.3 * u(rng), u(rng), 0.5 * u(rng)});
  // Linearised intervals here, for speed (the profile intervals' coverage is the next test's):
  // with all five free, two combinations are undetermined, so the truth is recovered only up to
  // a shape that explains the points as well.
  FitOptions fo;
  fo.starts = 8;
  fo.profile_intervals = false;
  for (std::size_t t = 0; t < truths.size(); ++t) {
    const Activations& a = truths[t];
    const GlottisObservation o = observe(st, a, 0.0, 1.0, 25, 20e-6, static_cast<unsigned>(100 + t));
    const FitResult r = run_fit(st, o, fo);
    INFO("truth " << t << ": (" << a.lca << ", " << a.ia << ", " << a.pca << ", " << a.ct << ", " << a.ta << "): " << r.message);
    REQUIRE(r.status == SolverStatus::converged);
    REQUIRE(!r.solutions.empty());
    const FitSolution& best = r.solutions.front();
    const double truth_rms = rms_at(st, o, fo.parameters, a);
    CHECK(best.rms_m <= truth_rms * (1 + 1e-6));
    // What the data determine is recovered: the fitted shape is the true one to within the
    // noise. At the observed positions its half-gap differs from the noiseless truth's by an RMS
    // of about σ √(ν/m) (ν ≈ 3 determined combinations, m = 25 points: ≈ 7 µm), below σ.
    const GlottisObservation clean = observe(st, a, 0.0, 1.0, 25, 0.0, 0);
    const double shape_error_m = rms_at(st, clean, fo.parameters, best.activations);
    INFO("the fitted shape's RMS distance from the true one: " << shape_error_m << " m");
    CHECK(shape_error_m < 20e-6);
    CHECK(best.interval_method == IntervalMethod::linearised);
    CHECK(std::isfinite(best.cost));
    // The band is that of the shape, which the undetermined directions do not move: finite.
    for (double sd : best.band_sigma_m) CHECK(std::isfinite(sd));
  }
}

TEST_CASE("a fit's result does not depend on how the threads share its work", "[solvers][fit]") {
  const CoupledSettings st = settings40();
  const GlottisObservation o = observe(st, {0.3, 0.3, 0.0, 0.3, 0.1}, 0.0, 1.0, 25, 20e-6, 3);
  FitOptions fo;
  fo.starts = 6;
  fo.threads = 1;
  const FitResult one = run_fit(st, o, fo);
  fo.threads = 2;
  const FitResult two = run_fit(st, o, fo);
  REQUIRE(one.solutions.size() == two.solutions.size());
  CHECK(one.evaluations == two.evaluations);
  CHECK(one.beam_solves == two.beam_solves);
  CHECK(one.posture_solves == two.posture_solves);
  for (std::size_t i = 0; i < one.solutions.size(); ++i)
    for (int k = 0; k < 5; ++k) {
      CHECK(one.solutions[i].activations.muscle(k) == two.solutions[i].activations.muscle(k));
      CHECK(one.solutions[i].intervals[static_cast<std::size_t>(k)].lower == two.solutions[i].intervals[static_cast<std::size_t>(k)].lower);
      CHECK(one.solutions[i].intervals[static_cast<std::size_t>(k)].upper == two.solutions[i].intervals[static_cast<std::size_t>(k)].upper);
    }
}

TEST_CASE("the 95 % intervals cover the truth at about the nominal rate where the problem is identifiable",
          "[solvers][fit]") {
  // CT and TA fitted with LCA = IA = 0.3 held (an hourglass): both determined (singular values
  // 165 and 319, half-widths ≈ 0.01).
  const CoupledSettings st = settings40();
  const Activations a = kHourglassTruth;
  const FitOptions fo = ct_ta_fit(3);
  constexpr int kDraws = 40;
  int ct_in = 0, ta_in = 0, lin_in = 0;
  double ct_width = 0, ta_width = 0;  // summed over the draws
  for (int d = 0; d < kDraws; ++d) {
    const GlottisObservation o = observe(st, a, 0.0, 1.0, 25, 20e-6, static_cast<unsigned>(1000 + d));
    const FitResult r = run_fit(st, o, fo);
    REQUIRE(r.status == SolverStatus::converged);
    const FitSolution& best = r.solutions.front();
    REQUIRE(best.identifiability.directions.back().half_width < 0.1);
    ct_in += inside(best.intervals[3], a.ct) ? 1 : 0;
    ta_in += inside(best.intervals[4], a.ta) ? 1 : 0;
    lin_in += inside(best.linearised_intervals[3], a.ct) ? 1 : 0;
    ct_width += best.intervals[3].upper - best.intervals[3].lower;
    ta_width += best.intervals[4].upper - best.intervals[4].lower;
  }
  INFO("coverage over " << kDraws << " draws: ct " << ct_in << ", ta " << ta_in << " (profile), ct " << lin_in << " (linearised)");
  // 95 % of 40 is 38; 2.5 binomial standard deviations (1.4) below is 34.
  CHECK(ct_in >= 34);
  CHECK(ta_in >= 34);
  CHECK(lin_in >= 34);
  // Coverage by intervals that are no wider than the data make them (half-widths ≈ 0.01): a
  // whole-box interval would cover the truth too.
  CHECK(ct_width / kDraws < 0.1);
  CHECK(ta_width / kDraws < 0.1);
}

TEST_CASE("partial observations and features fit with wider intervals", "[solvers][fit]") {
  const CoupledSettings st = settings40();
  const Activations a = kHourglassTruth;
  const FitOptions fo = ct_ta_fit(4);
  auto width = [](const FitSolution& s) {
    return (s.intervals[3].upper - s.intervals[3].lower) + (s.intervals[4].upper - s.intervals[4].lower);
  };
  const GlottisObservation all = observe(st, a, 0.0, 1.0, 25, 20e-6, 7);
  const FitResult full = run_fit(st, all, fo);
  REQUIRE(full.status == SolverStatus::converged);
  const double end = all.x1_m.back();
  for (auto [from, to] : {std::pair{0.0, 0.5}, std::pair{2.0 / 3.0, 1.0}}) {
    // The same points (and noise), those of the part only: less information, never more.
    GlottisObservation o = all;
    o.x1_m.clear();
    o.x2_m.clear();
    for (std::size_t i = 0; i < all.x1_m.size(); ++i)
      if (all.x1_m[i] >= from * end - 1e-12 && all.x1_m[i] <= to * end + 1e-12) {
        o.x1_m.push_back(all.x1_m[i]);
        o.x2_m.push_back(all.x2_m[i]);
      }
    const FitResult part = run_fit(st, o, fo);
    INFO("x1 over [" << from << ", " << to << "] of the fold");
    REQUIRE(part.status == SolverStatus::converged);
    CHECK(inside(part.solutions.front().intervals[3], a.ct));
    CHECK(inside(part.solutions.front().intervals[4], a.ta));
    CHECK(width(part.solutions.front()) > width(full.solutions.front()));
  }
  // Features alone, from the truth's own values.
  CoupledModel model(st);
  const CoupledSolution s = model.solve(a);
  GlottisObservation feat;
  feat.posterior_gap_m = MeasuredValue{s.shape.posterior_gap_m, 40e-6};
  feat.max_gap_m = MeasuredValue{s.shape.max_gap_m, 40e-6};
  feat.glottic_angle_deg = MeasuredValue{s.posture.outputs.glottic_angle_deg, 0.5};
  feat.pattern = ObservedPattern{s.shape.pattern, 20e-6};
  const FitResult fr = run_fit(st, feat, fo);
  REQUIRE(fr.status == SolverStatus::converged);
  const FitSolution& best = fr.solutions.front();
  CHECK(best.pattern == s.shape.pattern);
  CHECK(std::isnan(best.rms_m));
  CHECK(inside(best.intervals[3], a.ct));
  CHECK(inside(best.intervals[4], a.ta));
  CHECK(width(best) > width(full.solutions.front()));
}

TEST_CASE("bad observations and fit options are refused, naming the field", "[solvers][fit]") {
  const CoupledSettings st = settings40();
  auto field_of = [&](const GlottisObservation& o, const FitOptions& fo) -> std::string {
    try {
      run_fit(st, o, fo);
    } catch (const InvalidInput& e) {
      return e.parameter();
    }
    return "(accepted)";
  };
  GlottisObservation good;
  good.x1_m = {0.002, 0.008};
  good.x2_m = {1e-4, 2e-4};
  const FitOptions fo;
  GlottisObservation o = good;
  o.x1_m.clear();
  o.x2_m.clear();
  CHECK(field_of(o, fo) == "observation");
  o = good;
  o.x1_m.pop_back();
  o.x2_m.pop_back();
  CHECK(field_of(o, fo) == "x1_m");
  o = good;
  o.x1_m[1] = 0.03;  // beyond 1.5 L0
  CHECK(field_of(o, fo) == "x1_m[1]");
  o = good;
  o.x1_m[1] = 0.021;  // within 1.5 L0, beyond the longest fold the box allows
  CHECK(field_of(o, fo) == "x1_m[1]");
  o = good;
  o.x1_m[0] = -1e-4;
  CHECK(field_of(o, fo) == "x1_m[0]");
  o = good;
  o.x2_m[1] = NAN;
  CHECK(field_of(o, fo) == "x2_m[1]");
  o = good;
  o.x2_m.push_back(0);
  CHECK(field_of(o, fo) == "x2_m");
  o = good;
  o.noise_m = -1e-6;
  CHECK(field_of(o, fo) == "noise_m");
  o = good;
  o.max_gap_m = MeasuredValue{1e-3, 0.0};
  CHECK(field_of(o, fo) == "max_gap_m.sigma");
  FitOptions f2;
  f2.parameters.free = {false, false, false, false, false};
  CHECK(field_of(good, f2) == "free");
  f2 = FitOptions{};
  f2.lower[2] = 0.7;
  f2.upper[2] = 0.3;
  CHECK(field_of(good, f2) == "bounds.pca");
  f2 = FitOptions{};
  f2.starts = 0;
  CHECK(field_of(good, f2) == "starts");
  f2 = FitOptions{};
  f2.parameters.priors[4] = ActivationPrior{0.5, -1};
  CHECK(field_of(good, f2) == "priors.ta.sigma");
}

TEST_CASE("a start that hits the iteration cap is reported as not converged, and no line says both", "[solvers]") {
  // The README's hourglass with all five muscles free and 20 µm of noise: many starts run to
  // the cap, and a first run that converged must not lend its flag to a polishing run that did not.
  const CoupledSettings st = settings40();
  const GlottisObservation o = observe(st, Activations{0.6, 0.6, 0.0, 0.0, 0.1}, 0.0, 1.0, 25, 20e-6, 3);
  FitOptions fo;
  fo.profile_intervals = false;
  fo.reduced_search = false;  // the multi-start search in the activations, whose starts hit the cap
  std::vector<Progress> calls;
  const FitResult r = run_fit(st, o, fo, [&](const Progress& p) {
    calls.push_back(p);
    return true;
  });
  int said_converged = 0, capped = 0;
  std::size_t last_done = 0;
  for (const Progress& p : calls) {
    const std::string& l = p.message;
    if (l.rfind("start ", 0) != 0) continue;
    INFO(l);
    // The counts are the line's: start done/total, one more each call.
    CHECK(l.rfind("start " + std::to_string(p.done) + "/" + std::to_string(p.total) + ":", 0) == 0);
    CHECK(p.total == static_cast<std::size_t>(fo.starts));
    CHECK(p.done == last_done + 1);
    CHECK(std::isnan(p.lambda));
    last_done = p.done;
    const bool says_converged = l.find(": converged") != std::string::npos;
    const bool hit_cap = l.find("Maximum number of iterations") != std::string::npos;
    CHECK_FALSE((says_converged && hit_cap));
    said_converged += says_converged ? 1 : 0;
    capped += hit_cap ? 1 : 0;
  }
  CHECK(r.starts == fo.starts);
  CHECK(r.starts_converged == said_converged);
  CHECK(said_converged + capped <= fo.starts);
}

TEST_CASE("the goodness of fit: chi2 per degree of freedom near 1 for the stated noise, a warning for a full width", "[solvers]") {
  const CoupledSettings st = settings40();
  FitOptions fo = ct_ta_fit(4);
  fo.profile_intervals = false;
  constexpr double sigma = 20e-6;
  // Ten noise draws: χ²/ν of the best fit is a χ² variable over its ν = 25 − 2 degrees of
  // freedom; its mean over the draws is within 0.3 of 1 (its standard error is √(2/23/10) = 0.09),
  // and no draw is below the warning's probability.
  double sum = 0;
  constexpr int kDraws = 10;
  for (int d = 0; d < kDraws; ++d) {
    const GlottisObservation o = observe(st, kHourglassTruth, 0.0, 1.0, 25, sigma, 100u + static_cast<unsigned>(d));
    const FitResult r = run_fit(st, o, fo);
    REQUIRE_FALSE(r.solutions.empty());
    const FitSolution& b = r.solutions.front();
    CHECK(b.degrees_of_freedom == 23);
    CHECK(b.chi2 == Approx(2.0 * b.cost).epsilon(1e-12));  // no priors: the cost is ½ χ²
    CHECK(b.chi2_per_dof == Approx(b.chi2 / 23.0));
    CHECK(b.fit_probability > kFitProbabilityWarning);
    sum += b.chi2_per_dof;
  }
  CHECK(std::abs(sum / kDraws - 1.0) < 0.3);
  // The full width between the folds given for the half-gap: twice the observed x2.
  GlottisObservation wide = observe(st, kHourglassTruth, 0.0, 1.0, 25, sigma, 7);
  for (double& x2 : wide.x2_m) x2 *= 2.0;
  const FitResult w = run_fit(st, wide, fo);
  REQUIRE_FALSE(w.solutions.empty());
  CHECK(w.solutions.front().fit_probability < kFitProbabilityWarning);
  int warned = 0;
  for (const std::string& s : w.solutions.front().warnings)
    warned += s.find("the misfit is too large for the stated noise") != std::string::npos &&
                      s.find("the full width between the folds") != std::string::npos
                  ? 1
                  : 0;
  CHECK(warned == 1);
}

TEST_CASE("the whole fold observed: its end and length are fitted where a partial observation extrapolates", "[solvers][fit]") {
  // The README's hourglass, all five muscles free, 25 points with 20 µm of noise from the
  // anterior commissure to the vocal process.
  const CoupledSettings st = settings40();
  const Activations truth{0.6, 0.6, 0.0, 0.0, 0.1};
  GlottisObservation o = observe(st, truth, 0.0, 1.0, 25, 20e-6, 5);
  FitParameters probe;
  probe.free = {true, false, false, false, false};
  probe.fixed = truth;
  GlottisMisfit m(st, o, probe);
  Eigen::VectorXd r;
  const double p = truth.lca;
  REQUIRE(m.evaluate(&p, r, nullptr));
  const double true_length = m.solution().section.length_m, true_end = m.fold_end_x1_m();
  const double true_gap = m.solution().shape.posterior_gap_m;
  o.extent = ObservationExtent::whole;
  FitOptions fo;
  fo.profile_intervals = false;
  const FitResult w = run_fit(st, o, fo);
  REQUIRE_FALSE(w.solutions.empty());
  const FitSolution& b = w.solutions.front();
  // The end is matched to the last point within a few noise widths, and so is the length.
  const double fitted_end = b.solution.shape.nodes.x1_m[b.solution.shape.nodes.x1_m.size() - 1];
  CHECK(std::abs(fitted_end - true_end) < 5 * o.noise_m);
  CHECK(std::abs(b.solution.section.length_m - true_length) < 0.02 * true_length);
  CHECK(std::abs(b.solution.shape.posterior_gap_m - true_gap) < 1e-4);
  // The band stays defined: the end's row, differenced along the state tangent, does not lend
  // an undetermined direction a rounding-sized singular value.
  for (double sd : b.band_sigma_m) CHECK(std::isfinite(sd));
  // The fold's length as a feature alone (a partial observation of the anterior half).
  GlottisObservation half = observe(st, truth, 0.0, 0.5, 13, 20e-6, 6);
  half.fold_length_m = MeasuredValue{true_length, 1e-4};
  const FitResult h = run_fit(st, half, fo);
  REQUIRE_FALSE(h.solutions.empty());
  CHECK(std::abs(h.solutions.front().solution.section.length_m - true_length) < 3e-4);
  // Whole without points is refused.
  GlottisObservation none;
  none.posterior_gap_m = MeasuredValue{3e-4, 5e-5};
  none.extent = ObservationExtent::whole;
  CHECK_THROWS_AS(none.validate(st.beam.L0_m), InvalidInput);
}

TEST_CASE("should_stop stops a fit at its next point solve, keeping the minima found so far", "[solvers][fit]") {
  const CoupledSettings st = settings40();
  const GlottisObservation o = observe(st, kHourglassTruth, 0.0, 1.0, 15, 20e-6, 2);
  FitOptions fo = ct_ta_fit(12);
  fo.threads = 1;
  // The predicate is asked before every new solve and again when it ends: from its 301st call
  // on it says stop, so at most 150 solves are made before it.
  int calls = 0;
  fo.should_stop = [&] { return ++calls > 300; };
  const FitResult r = run_fit(st, o, fo);
  CHECK(r.status == SolverStatus::interrupted);
  REQUIRE_FALSE(r.solutions.empty());  // the starts that finished
  CHECK(r.starts < fo.starts);
  const int described = static_cast<int>(r.solutions.size());
  CHECK(r.evaluations <= 150 + described);
  CHECK(r.evaluations_after_stop <= 1 + described);  // the solve running, and one per minimum
  for (const FitSolution& s : r.solutions) CHECK(s.interval_method == IntervalMethod::linearised);
}

namespace {

/// ½ Σ r² of the coupled model at activations a against the observation, all five free: an
/// independent point solve (its own misfit), not a number the fit reported.
double coupled_cost(const CoupledSettings& st, const GlottisObservation& o, const Activations& a) {
  GlottisMisfit m(st, o, FitParameters{});
  const std::vector<double> p{a.lca, a.ia, a.pca, a.ct, a.ta};
  Eigen::VectorXd r;
  REQUIRE(m.evaluate(p.data(), r, nullptr));
  return 0.5 * r.squaredNorm();
}

constexpr Activations kReadmeHourglass{0.6, 0.6, 0.0, 0.0, 0.1};

}  // namespace

TEST_CASE("the drive's beam solve gives the coupled solve's residuals at the posture's drive", "[solvers][fit]") {
  // evaluate_drive at (ε̄, θ_G, a_ta) of a coupled point solve reproduces its residuals: the
  // shape depends on the activations only through the drive (one-way coupling).
  const CoupledSettings st = settings40();
  const GlottisObservation o = observe(st, {0.5, 0.4, 0.1, 0.3, 0.2}, 0.0, 1.0, 25, 20e-6, 9);
  for (const Activations& a : {Activations{0.5, 0.4, 0.1, 0.3, 0.2}, Activations{0.9, 0.2, 0.0, 0.7, 0.6}, kReadmeHourglass}) {
    GlottisMisfit m(st, o, FitParameters{});
    const std::vector<double> p{a.lca, a.ia, a.pca, a.ct, a.ta};
    Eigen::VectorXd r, rd;
    REQUIRE(m.evaluate(p.data(), r, nullptr));
    const CoupledSolution s = run_shape(st, a);
    REQUIRE(m.evaluate_drive(BeamLoad{s.posture.outputs.strain, s.posture.outputs.theta_g, a.ta}, rd));
    REQUIRE(rd.size() == m.data_residuals());
    CHECK((rd - r.head(m.data_residuals())).cwiseAbs().maxCoeff() < 1e-6);
    CHECK(m.beam_solves() == 1);
  }
}

TEST_CASE("the reduced search finds a minimum at most the truth's cost, and its profiles hold the truth (hourglass)",
          "[solvers][fit]") {
  // The README's hourglass, all five free, 20 µm noise, default options at 40 elements.
  const CoupledSettings st = settings40();
  for (unsigned seed : {2u, 4u}) {  // draws whose truth lies within the 95 % threshold of the best (checked below)
    const GlottisObservation o = observe(st, kReadmeHourglass, 0.0, 1.0, 25, 20e-6, seed);
    const FitResult r = run_fit(st, o, FitOptions{});
    INFO("seed " << seed << ": " << r.message);
    REQUIRE(r.status == SolverStatus::converged);
    CHECK(r.search == "reduced");
    CHECK(r.search_note.empty());
    REQUIRE(!r.solutions.empty());
    const FitSolution& best = r.solutions.front();
    const double truth = coupled_cost(st, o, kReadmeHourglass);
    // What is reported is a coupled point solve at the reported activations.
    CHECK(best.cost == Approx(coupled_cost(st, o, best.activations)).epsilon(1e-9));
    CHECK(best.cost <= truth + 1e-9);
    CHECK(best.interval_method == IntervalMethod::profile);
    REQUIRE(truth <= best.cost + kProfileThreshold95);  // so each interval must hold it
    for (int m = 0; m < 5; ++m) {
      INFO(kMuscleNames[m] << ": [" << best.intervals[static_cast<std::size_t>(m)].lower << ", "
                           << best.intervals[static_cast<std::size_t>(m)].upper << "], truth " << kReadmeHourglass.muscle(m));
      CHECK(inside(best.intervals[static_cast<std::size_t>(m)], kReadmeHourglass.muscle(m)));
      // The family (the level set of the best's drive) lies within the interval and holds the
      // reported activations.
      CHECK(inside(best.family[static_cast<std::size_t>(m)], best.activations.muscle(m)));
      CHECK(best.intervals[static_cast<std::size_t>(m)].lower <= best.family[static_cast<std::size_t>(m)].lower + 1e-9);
      CHECK(best.family[static_cast<std::size_t>(m)].upper <= best.intervals[static_cast<std::size_t>(m)].upper + 1e-9);
    }
  }
}

namespace {

/// The default fit (40 elements) of 25 points of the shape at `truth` with 20 µm noise drawn
/// with `seed`, on `threads` threads: a guard's fixed fit, whose counts are deterministic.
FitResult guarded_fit(const Activations& truth, unsigned seed, int threads) {
  const CoupledSettings st = settings40();
  FitOptions fo;
  fo.threads = threads;
  return run_fit(st, observe(st, truth, 0.0, 1.0, 25, 20e-6, seed), fo);
}

std::string fit_counts(const FitResult& r) {
  return "coupled solves " + std::to_string(r.evaluations) + ", beam solves " + std::to_string(r.beam_solves) +
         ", posture solves " + std::to_string(r.posture_solves) + ", relaxations " + std::to_string(r.posture_relaxations);
}

}  // namespace

TEST_CASE("the reduced search's work is guarded by its solve counts (deterministic)", "[solvers][fit]") {
  // A fixed fit (the README's hourglass, seed 11, 40 elements, default options): its counts
  // do not depend on the machine or the threads, so a change that makes the fit do more work
  // fails here. The bounds are the counts measured with the coupled checks of the interval
  // ends (FitOptions::check_interval_ends: most of the coupled solves), plus 10 %.
  const FitResult r = guarded_fit(kReadmeHourglass, 11, 2);
  INFO(fit_counts(r));
  REQUIRE(r.search == "reduced");
  CHECK(r.evaluations <= 2405);       // measured: 2,186 (558 before the checks)
  CHECK(r.beam_solves <= 34870);      // 31,696
  CHECK(r.posture_solves <= 37370);   // 33,975 (60,187 before each node's profile end was sought beyond the union's only)
  const FitResult one = guarded_fit(kReadmeHourglass, 11, 1);
  CHECK(one.evaluations == r.evaluations);
  CHECK(one.beam_solves == r.beam_solves);
  CHECK(one.posture_solves == r.posture_solves);
}

TEST_CASE("at the vocal processes' collision the fit's work, its relaxations included, is guarded by its counts, "
          "and its minima described at once give the result of one thread",
          "[solvers][fit]") {
  // LCA = IA = 1 (fit_bench's slowest case, seed 7, 40 elements): posture solves on the
  // collision switch fall back on the odeint relaxation (about 0.1 s each), which the solve
  // counts alone do not see. The bounds are the measured counts plus 10 %.
  const Activations lca_ia_end{1.0, 1.0, 0.0, 0.0, 0.0};
  const FitResult r = guarded_fit(lca_ia_end, 7, 2);
  INFO(fit_counts(r));
  REQUIRE(r.search == "reduced");
  CHECK(r.evaluations <= 4760);      // measured: 4,328
  CHECK(r.beam_solves <= 27320);     // 24,838
  CHECK(r.posture_solves <= 45670);  // 41,519
  CHECK(r.posture_relaxations <= 10);  // 9
  CHECK(r.posture_relaxations > 0);  // the case does reach the switch
  // Several minima, described at once on two threads: the result of one thread, to the bit.
  REQUIRE(r.solutions.size() >= 2);
  const FitResult one = guarded_fit(lca_ia_end, 7, 1);
  CHECK(one.evaluations == r.evaluations);
  CHECK(one.beam_solves == r.beam_solves);
  CHECK(one.posture_solves == r.posture_solves);
  CHECK(one.posture_relaxations == r.posture_relaxations);
  CHECK(one.interval_check_fits == r.interval_check_fits);
  REQUIRE(one.solutions.size() == r.solutions.size());
  for (std::size_t i = 0; i < r.solutions.size(); ++i) {
    const FitSolution &a = one.solutions[i], &b = r.solutions[i];
    CHECK(a.cost == b.cost);
    CHECK(a.warnings == b.warnings);
    for (std::size_t m = 0; m < 5; ++m) {
      CHECK(a.intervals[m].lower == b.intervals[m].lower);
      CHECK(a.intervals[m].upper == b.intervals[m].upper);
      CHECK(a.family[m].lower == b.family[m].lower);
      CHECK(a.family[m].upper == b.family[m].upper);
    }
  }
}

TEST_CASE("where the reduced search does not apply, the search in the activations runs and says why", "[solvers][fit]") {
  const CoupledSettings st = settings40();
  const GlottisObservation o = observe(st, kHourglassTruth, 0.0, 1.0, 25, 20e-6, 4);
  {
    const FitResult r = run_fit(st, o, ct_ta_fit(3));  // fixed muscles
    CHECK(r.search == "activations");
    CHECK(r.search_note.find("fixed muscles") != std::string::npos);
    CHECK(r.beam_solves == 0);
    REQUIRE(r.status == SolverStatus::converged);
    CHECK(inside(r.solutions.front().intervals[4], kHourglassTruth.ta));
  }
  {
    FitOptions fo;  // all five free, a prior on one
    fo.starts = 2;
    fo.profile_intervals = false;
    fo.parameters.priors[3] = ActivationPrior{0.3, 0.5};
    const FitResult r = run_fit(st, o, fo);
    CHECK(r.search == "activations");
    CHECK(r.search_note.find("priors") != std::string::npos);
    CHECK(r.posture_solves == 0);
  }
  {
    FitOptions fo;
    fo.starts = 2;
    fo.profile_intervals = false;
    fo.reduced_search = false;
    const FitResult r = run_fit(st, o, fo);
    CHECK(r.search == "activations");
    CHECK(r.search_note.find("switched off") != std::string::npos);
    CHECK(r.starts == 2);
  }
  {
    CoupledSettings two = st;
    two.coupling = Coupling::two_way;
    FitOptions fo = ct_ta_fit(1);
    fo.parameters.free = {true, true, true, true, true};
    fo.starts = 1;
    fo.screening = 1;
    fo.profile_intervals = false;
    fo.max_iterations = 3;
    const FitResult r = run_fit(two, o, fo);
    CHECK(r.search == "activations");
    CHECK(r.search_note.find("two-way") != std::string::npos);
  }
}

namespace {

/// The least cost over the other four activations with muscle k held at v, by the search in the
/// activations (multi-start, screened; fixed muscles fall back on it): independent of the
/// reduced search and its checks.
double held_cost(const CoupledSettings& st, const GlottisObservation& o, int k, double v) {
  FitOptions fo;
  fo.parameters.free = {true, true, true, true, true};
  fo.parameters.free[static_cast<std::size_t>(k)] = false;
  fo.parameters.fixed.muscle(k) = v;
  fo.profile_intervals = false;
  const FitResult r = run_fit(st, o, fo);
  REQUIRE(r.search == "activations");
  REQUIRE(!r.solutions.empty());
  return r.solutions.front().cost;
}

}  // namespace

TEST_CASE("the reduced search's interval ends are checked by coupled fits: an end moved inward cuts off only costs above the threshold",
          "[solvers][fit]") {
  // The README's bowed glottis (all five free, 20 µm noise, 40 elements): the ends of the
  // drive's linearised cost (check_interval_ends = false) against the checked ones.
  const CoupledSettings st = settings40();
  const Activations truth{0.6, 0.6, 0.0, 0.3, 0.0};
  const GlottisObservation o = observe(st, truth, 0.0, 1.0, 25, 20e-6, 8);
  FitOptions unchecked_options;
  unchecked_options.check_interval_ends = false;
  const FitResult unchecked = run_fit(st, o, unchecked_options);
  const FitResult r = run_fit(st, o, FitOptions{});
  REQUIRE(r.status == SolverStatus::converged);
  REQUIRE(r.search == "reduced");
  CHECK(unchecked.interval_ends_checked == 0);
  CHECK(r.interval_ends_checked >= 10);  // every end of the best (and of minima within its threshold)
  CHECK(r.interval_check_fits >= r.interval_ends_checked);
  const FitSolution& best = r.solutions.front();
  const FitSolution& before = unchecked.solutions.front();
  REQUIRE(best.cost == Approx(before.cost).epsilon(1e-12));  // the checks change intervals only
  const double threshold = best.cost + kProfileThreshold95;
  int moved_in = 0;
  for (int k = 0; k < 5; ++k) {
    const auto ku = static_cast<std::size_t>(k);
    const ActivationInterval iv = best.intervals[ku], old = before.intervals[ku];
    INFO(kMuscleNames[k] << ": checked [" << iv.lower << ", " << iv.upper << "], unchecked [" << old.lower << ", "
                         << old.upper << "], family [" << best.family[ku].lower << ", " << best.family[ku].upper << "]");
    CHECK(inside(iv, best.activations.muscle(k)));
    CHECK(iv.lower <= best.family[ku].lower + 1e-9);
    CHECK(best.family[ku].upper <= iv.upper + 1e-9);
    // An end moved inward: half way between its old and new place the least cost (the
    // independent search in the other four) is above the threshold.
    for (const auto& [now, was] : {std::pair{iv.lower, old.lower}, std::pair{iv.upper, old.upper}}) {
      if (std::abs(now - was) < 1e-3 || !inside(old, now)) continue;
      ++moved_in;
      const double mid = 0.5 * (now + was), c = held_cost(st, o, k, mid);
      INFO("held at " << mid << ": least cost " << c << ", threshold " << threshold);
      CHECK(c > threshold);
    }
  }
  CHECK(moved_in >= 1);  // on this draw the linearised ends reach too far (a_ia's and a_ct's upper)
  CHECK(r.interval_ends_moved >= moved_in);
}

TEST_CASE("accuracy_m fits again on the mesh the discretisation error's estimate asks for", "[solvers][fit]") {
  // A Timoshenko fold in contact (LCA = IA = 1, TA = 0.5), whose 40-element estimate is far
  // above the accuracy asked for: the fit runs again on finer meshes until every reported
  // solution's estimate meets it.
  CoupledSettings st = settings40();
  st.beam.theory = BeamTheory::timoshenko;
  const Activations truth{1.0, 1.0, 0.0, 0.0, 0.5};
  const GlottisObservation o = observe(st, truth, 0.0, 1.0, 25, 0.0, 1);
  FitOptions fo;
  fo.parameters.free = {false, false, false, true, true};
  fo.parameters.fixed = truth;
  fo.starts = 2;
  fo.profile_intervals = false;
  const FitResult coarse = run_fit(st, o, fo);
  REQUIRE(coarse.status == SolverStatus::converged);
  CHECK(coarse.elements == 40);
  CHECK(coarse.fit_runs == 1);
  const double e40 = coarse.discretisation_error_m;
  REQUIRE(e40 > 1e-7);
  fo.accuracy_m = e40 / 20;
  const FitResult r = run_fit(st, o, fo);
  REQUIRE(r.status == SolverStatus::converged);
  INFO("40 elements: " << e40 << " m; chosen " << r.elements << " elements: " << r.discretisation_error_m << " m");
  CHECK(r.elements > 40);
  CHECK(r.fit_runs >= 2);
  CHECK(r.discretisation_error_m <= fo.accuracy_m);
  for (const FitSolution& s : r.solutions) CHECK(s.solution.shape.discretisation_error_m <= fo.accuracy_m);
  // On the fine mesh the fit finds the truth the observation was made from (on 40 elements:
  // the two meshes' shapes differ by that mesh's error at the truth, a few µm).
  CHECK(r.solutions.front().activations.ta == Approx(truth.ta).margin(0.01));
  fo.accuracy_m = 1e-3;
  CHECK_THROWS_MATCHES(run_fit(st, o, fo), InvalidInput, Catch::Matchers::Predicate<InvalidInput>(
                                                             [](const InvalidInput& e) { return e.parameter() == "accuracy_m"; }));
}
