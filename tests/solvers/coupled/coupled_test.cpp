#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <functional>
#include <iterator>

#include "refused_field.hpp"
#include "vfbeam/solvers/coupled/coupled_branch.hpp"
#include "vfbeam/solvers/coupled/coupled_model.hpp"
#include "vfbeam/core/invalid_input.hpp"

using namespace vfbeam;

namespace {

double max_profile_difference(const BeamSolution& a, const BeamSolution& b) {
  double d = 0;
  for (std::size_t k = 0; k < a.profile_gap_m.size(); ++k) d = std::max(d, std::abs(a.profile_gap_m[k] - b.profile_gap_m[k]));
  return d;
}

SweepResult sweep(const Activations& start, const Activations& end, std::vector<double> at) {
  SweepOptions o;
  o.path = {start, end};
  o.at = std::move(at);
  return run_sweep(CoupledSettings{}, o);
}

}  // namespace

TEST_CASE("continuation points agree with independent point solves", "[solvers][coupled]") {
  CoupledModel model{CoupledSettings{}};
  for (const auto& [start, end] : std::vector<std::pair<Activations, Activations>>{
           {{0, 0, 0, 0, 0}, {0, 0, 0, 0, 1}},              // TA: contact appears
           {{0.6, 0.6, 0, 0, 0}, {0.6, 0.6, 0, 0, 0.3}},    // hourglass maneuver
           {{0.45, 0.45, 0, 0, 0.7}, {0.45, 0.45, 0.6, 0, 0.7}}}) {  // PCA: collision released
    const SweepResult r = sweep(start, end, {0.1, 0.35, 0.5, 0.8});
    REQUIRE(r.status == continuation::Status::finished);
    int compared = 0;
    for (std::size_t i = 0; i < r.points.size(); i += 5) {
      const BranchPoint& p = r.points[i];
      if (p.event && p.event->kind == continuation::EventKind::jump) continue;
      const CoupledSolution s = model.solve(p.activations);
      REQUIRE(succeeded(s.status));
      if (s.posture.status != SolverStatus::converged) continue;  // sliding: no root to compare
      INFO("lambda = " << p.lambda);
      CHECK(std::abs(p.posture.strain - s.posture.outputs.strain) < 1e-7);
      CHECK(std::abs(p.posture.theta_g - s.posture.outputs.theta_g) < 1e-7);
      CHECK(max_profile_difference(p.shape, s.shape) < 1e-6);
      CHECK(p.shape.pattern == s.shape.pattern);
      ++compared;
    }
    CHECK(compared >= 5);
  }
}

TEST_CASE("events are located to 1e-4 in lambda and the labels differ across them", "[solvers][coupled]") {
  CoupledModel model{CoupledSettings{}};
  int pattern_events = 0, contact_events = 0;
  for (const auto& [start, end] : std::vector<std::pair<Activations, Activations>>{
           {{0, 0, 0, 0, 0}, {0, 0, 0, 0, 1}},
           {{0.6, 0.6, 0, 0, 0}, {0.6, 0.6, 0, 0, 0.3}},
           {{0, 0, 0, 0, 0}, {0.45, 0.45, 0, 0, 0.7}}}) {
    const SweepResult r = sweep(start, end, {});
    REQUIRE(r.status == continuation::Status::finished);
    const ActivationPath path{start, end};
    for (const BranchEvent& e : r.events) {
      INFO(to_string(e.kind) << " at lambda = " << e.lambda << " " << e.detail);
      // Events inside a jump of the branch (the collision switch) are located between the
      // jump's ends (checked against point solves in the paper-maneuver test).
      if (e.kind == BranchEventKind::discontinuity) {
        // A jump spans at most the sweep's max_jump; its detail names where it starts.
        CHECK(e.lambda_before < e.lambda);
        CHECK(e.lambda - e.lambda_before <= default_sweep_engine_options().max_jump + 1e-12);
        CHECK(std::stod(e.detail.substr(e.detail.find('=') + 1)) == Approx(e.lambda_before).margin(1e-6));
        continue;
      }
      if (e.in_jump) {
        // Located between the ends of a discontinuity reported on the same branch.
        CHECK(e.lambda_before < e.lambda);
        CHECK(std::any_of(r.events.begin(), r.events.end(), [&](const BranchEvent& d) {
          return d.kind == BranchEventKind::discontinuity && d.lambda_before <= e.lambda_before + 1e-12 && e.lambda <= d.lambda + 1e-12;
        }));
        continue;
      }
      const double h = 1e-4;  // the tolerance
      const CoupledSolution before = model.solve(path.at(std::max(0.0, e.lambda - h)));
      const CoupledSolution after = model.solve(path.at(std::min(1.0, e.lambda + h)));
      REQUIRE(succeeded(before.status));
      REQUIRE(succeeded(after.status));
      if (e.kind == BranchEventKind::pattern_change) {
        ++pattern_events;
        const std::string from = e.detail.substr(0, e.detail.find("->"));
        const std::string to = e.detail.substr(e.detail.find("->") + 2);
        CHECK(from != to);
        CHECK(std::string(to_string(before.shape.pattern)) == from);
        CHECK(std::string(to_string(after.shape.pattern)) == to);
      } else if (e.kind == BranchEventKind::contact_onset || e.kind == BranchEventKind::contact_loss) {
        ++contact_events;
        const bool onset = e.kind == BranchEventKind::contact_onset;
        CHECK((before.shape.contact.contact_length_m > 0) == !onset);
        CHECK((after.shape.contact.contact_length_m > 0) == onset);
      } else if (e.kind == BranchEventKind::vocal_process_closure) {
        // Near the collision switch the balance has two solutions (hysteresis), so the check is
        // on the branch itself: open just before the event, closed at it.
        const auto it = std::find_if(r.points.begin(), r.points.end(), [&](const BranchPoint& p) { return p.lambda == e.lambda; });
        REQUIRE(it != r.points.begin());
        CHECK(it->posture.xi02 <= 0);
        CHECK(std::prev(it)->posture.xi02 > 0);
        CHECK(e.lambda - std::prev(it)->lambda < 0.06);
      }
    }
  }
  CHECK(pattern_events >= 4);
  CHECK(contact_events >= 2);
}

TEST_CASE("the paper's claims hold on the coupled model (default parameters)", "[solvers][coupled]") {
  CoupledModel model{CoupledSettings{}};
  const double delta = CoupledSettings{}.pattern.closure_threshold_m;
  {
    const CoupledSolution s = model.solve({1, 1, 0, 0, 0});
    REQUIRE(succeeded(s.status));
    CHECK(s.shape.pattern == Pattern::bowed);
    CHECK(s.shape.posterior_gap_m <= delta);  // posterior end closed
    CHECK(s.section.M_r_N_m > 0);              // adduction: M̃_r positive and dominant
    CHECK(s.section.M_r_N_m > 10 * std::abs(s.section.M_ta_N_m + s.section.M_muc_N_m));
  }
  {
    const CoupledSolution s = model.solve({0, 0, 0, 0, 1});
    REQUIRE(succeeded(s.status));
    CHECK(s.shape.pattern == Pattern::posterior_opening);
    CHECK(s.shape.curvature == Curvature::concave);
    CHECK(s.section.M_ta_N_m < 0);  // M̃_ta negative and dominant
    CHECK(std::abs(s.section.M_ta_N_m) > std::abs(s.section.M_r_N_m));
    CHECK(s.section.length_m < 0.7 * BeamParameters{}.L0_m);  // the folds shorten
  }
  {
    const CoupledSolution s = model.solve({0.6, 0.6, 0, 0, 0.1});
    REQUIRE(succeeded(s.status));
    CHECK(s.shape.pattern == Pattern::hourglass);
    // eq. (HourGlassShapeCondition): M̃_r > −(M̃_ta + M̃_muc) > 0.
    const double layers = s.section.M_ta_N_m + s.section.M_muc_N_m;
    CHECK(-layers > 0);
    CHECK(s.section.M_r_N_m > -layers);
  }
  {
    const CoupledSolution s = model.solve({0.45, 0.45, 0, 0, 0.7});
    REQUIRE(succeeded(s.status));
    CHECK(s.shape.pattern == Pattern::complete);
  }
  double previous_gap = -1;
  for (double pca : {0.1, 0.15, 0.2}) {
    const CoupledSolution s = model.solve({0.45, 0.45, pca, 0, 0.7});
    REQUIRE(succeeded(s.status));
    INFO("pca = " << pca);
    CHECK(s.shape.pattern == Pattern::posterior_opening);
    CHECK(s.shape.curvature == Curvature::concave);
    CHECK(s.shape.posterior_gap_m > previous_gap);
    previous_gap = s.shape.posterior_gap_m;
  }
  // Monotone growth of the posterior gap as PCA rises further, along the traced branch.
  const SweepResult r = sweep({0.45, 0.45, 0.1, 0, 0.7}, {0.45, 0.45, 0.6, 0, 0.7}, {});
  REQUIRE(r.status == continuation::Status::finished);
  for (std::size_t i = 1; i < r.points.size(); ++i)
    CHECK(r.points[i].shape.posterior_gap_m >= r.points[i - 1].shape.posterior_gap_m - 1e-12);
}

TEST_CASE("the coupled continuation problem's Jacobian matches finite differences", "[solvers][coupled]") {
  // With contact (TA high) and without (bowed, LCA = IA moderate); the beam-posture coupling
  // block and F_λ are exact (chain rule through the section), so central differences agree
  // to their own truncation error.
  // Also for the refined beam (Timoshenko, foundation, posterior spring): the shear
  // stiffness S(ε̄) adds ∂R/∂S dS/dε̄ to the coupling block.
  struct Case { ActivationPath path; double lambda; bool contact; bool refined; };
  for (const Case& cs : {Case{{{0.3, 0.3, 0, 0, 0.2}, {0.3, 0.3, 0, 0, 0.9}}, 0.6, true, false},
                         Case{{{0.5, 0.5, 0.1, 0.2, 0.0}, {0.7, 0.7, 0.0, 0.0, 0.05}}, 0.4, false, false},
                         Case{{{0.3, 0.3, 0, 0, 0.2}, {0.3, 0.3, 0, 0, 0.9}}, 0.6, true, true},
                         Case{{{0.5, 0.5, 0.1, 0.2, 0.0}, {0.7, 0.7, 0.0, 0.0, 0.05}}, 0.4, false, true}}) {
    CoupledSettings settings;
    settings.elements = 12;
    if (cs.refined) {
      settings.beam.theory = BeamTheory::timoshenko;
      settings.beam.foundation_N_per_m2 = 1e4;
      settings.beam.K_p_N_m_per_rad = 0.01;
    }
    CoupledProblem problem(settings, cs.path);
    CoupledModel model(settings);
    const double lambda = cs.lambda;
    const CoupledSolution s = model.solve(cs.path.at(lambda));
    REQUIRE(succeeded(s.status));
    REQUIRE((s.shape.contact.contact_length_m > 0) == cs.contact);
    Eigen::VectorXd x = problem.pack(s.posture.q, s.beam.u);
    REQUIRE(problem.linearize(x, lambda));
    Eigen::SparseMatrix<double> J;
    REQUIRE(problem.jacobian(J));
    const Eigen::MatrixXd Jd(J);
    Eigen::VectorXd Fl;
    problem.parameter_derivative(Fl);
    const int n = problem.size();
    const Eigen::VectorXd w = problem.weights();
    Eigen::VectorXd Fp, Fm;
    for (int j = 0; j < n; ++j) {
      // (The contact Jacobian is only Lipschitz: a step much larger than this straddles the
      // moving end of a contact piece and the difference loses its second-order accuracy.)
      const double h = 1e-7 / w[j];
      Eigen::VectorXd xp = x, xm = x;
      xp[j] += h;
      xm[j] -= h;
      problem.residual(xp, lambda, Fp);
      problem.residual(xm, lambda, Fm);
      const Eigen::VectorXd col = (Fp - Fm) / (2 * h);
      for (int i = 0; i < n; ++i) {
        INFO("contact " << cs.contact << " refined " << cs.refined << " i " << i << " j " << j);
        CHECK(col[i] == Approx(Jd(i, j)).epsilon(1e-6).margin(1e-8 * Jd.row(i).cwiseAbs().maxCoeff()));
      }
    }
    problem.residual(x, lambda + 1e-6, Fp);
    problem.residual(x, lambda - 1e-6, Fm);
    const Eigen::VectorXd dl = (Fp - Fm) / 2e-6;
    for (int i = 0; i < n; ++i) CHECK(dl[i] == Approx(Fl[i]).epsilon(1e-7).margin(1e-10 * Fl.cwiseAbs().maxCoeff()));
  }
}

TEST_CASE("sweep options: bad values are rejected naming the library field", "[solvers][coupled]") {
  SweepOptions base;
  base.path = {{0, 0, 0, 0, 0}, {0, 0, 0, 0, 1}};
  auto field = [&](const std::function<void(SweepOptions&)>& edit) { return test::refused_field(base, edit); };
  CHECK(field([](SweepOptions&) {}) == "(accepted)");
  CHECK(field([](SweepOptions& o) { o.path.end = o.path.start; }) == "end");
  CHECK(field([](SweepOptions& o) { o.path = {{0.3, 0.3, 0, 0, 0.1}, {0.3, 0.3, 0, 0, 0.1}}; }) == "end");
  CHECK(field([](SweepOptions& o) { o.at = {0.5, 1.5}; }) == "at");
  CHECK(field([](SweepOptions& o) { o.engine.max_step = 0; }) == "engine.max_step");
  CHECK(field([](SweepOptions& o) { o.engine.initial_step = 0; }) == "engine.initial_step");
  CHECK(field([](SweepOptions& o) { o.engine.min_step = 0.5; }) == "engine.min_step");
  CHECK(field([](SweepOptions& o) { o.engine.max_corrector_iterations = 0; }) == "engine.max_corrector_iterations");
  CHECK(field([](SweepOptions& o) { o.engine.target_corrector_iterations = 99; }) == "engine.target_corrector_iterations");
  CHECK(field([](SweepOptions& o) { o.engine.corrector_tol = -1; }) == "engine.corrector_tol");
  CHECK(field([](SweepOptions& o) { o.engine.event_tol = NAN; }) == "engine.event_tol");
  CHECK(field([](SweepOptions& o) { o.engine.max_jump = 2; }) == "engine.max_jump");
  CHECK(field([](SweepOptions& o) { o.engine.max_points = 0; }) == "engine.max_points");
  CHECK(field([](SweepOptions& o) { o.engine.output_at = {0.5}; }) == "engine.output_at");
  CHECK(field([](SweepOptions& o) { o.engine.lambda_max = 2; }) == "engine.lambda_max");
  CHECK(field([](SweepOptions& o) { o.engine.direction = -1; }) == "engine.direction");
  CHECK(field([](SweepOptions& o) { o.engine.max_step = 2; }) == "engine.max_step");
  CHECK(field([](SweepOptions& o) { o.engine.max_step = 0.02; }) == "(accepted)");
  CHECK(field([](SweepOptions& o) { o.engine.max_step = 1e-4; o.engine.min_step = 1e-3; }) == "engine.min_step");
  // run_sweep validates before anything else.
  SweepOptions same;
  same.path = {{0.2, 0.2, 0, 0, 0}, {0.2, 0.2, 0, 0, 0}};
  CHECK_THROWS_AS(run_sweep(CoupledSettings{}, same), InvalidInput);
}

TEST_CASE("sweep engine options set by a library user reach the engine", "[solvers][coupled]") {
  SweepOptions o;
  o.path = {{0.6, 0.6, 0, 0, 0}, {0.6, 0.6, 0, 0, 0.3}};
  const SweepResult standard = run_sweep(CoupledSettings{}, o);
  REQUIRE(standard.status == continuation::Status::finished);
  o.engine.max_points = 10;
  const SweepResult capped = run_sweep(CoupledSettings{}, o);
  CHECK(capped.status == continuation::Status::max_points);
  CHECK(capped.points.size() == 10);
  o.engine.max_points = default_sweep_engine_options().max_points;
  o.engine.chord_newton = false;  // a full Newton corrector: a linearisation per iteration
  const SweepResult newton = run_sweep(CoupledSettings{}, o);
  REQUIRE(newton.status == continuation::Status::finished);
  CHECK(newton.work.linearizations > standard.work.linearizations);
}

TEST_CASE("a requested lambda on the bound is one point, the end, seen once", "[solvers][coupled]") {
  const SweepResult r = sweep({0, 0, 0, 0, 0}, {0, 0, 0, 0, 1}, {0.5, 1.0});
  REQUIRE(r.status == continuation::Status::finished);
  const auto at_one = std::count_if(r.points.begin(), r.points.end(), [](const BranchPoint& p) { return p.lambda == 1.0; });
  CHECK(at_one == 1);
  CHECK(r.points.back().lambda == 1.0);
  CHECK(r.points.back().kind == continuation::PointKind::end);
  CHECK(r.points.back().requested);
  // No event is recorded twice.
  for (std::size_t i = 1; i < r.events.size(); ++i)
    CHECK_FALSE((r.events[i].kind == r.events[i - 1].kind && r.events[i].lambda == r.events[i - 1].lambda));
}

TEST_CASE("a sweep stops when its progress callback says so, keeping the points so far", "[solvers][coupled]") {
  SweepOptions o;
  o.path = {Activations{}, Activations{0, 0, 0, 0, 1}};
  std::vector<double> seen;
  std::size_t last_done = 0;
  bool counted = true;
  const SweepResult r = run_sweep(CoupledSettings{}, o, [&](const Progress& at) {
    counted = counted && at.done == last_done + 1 && at.total == 0;
    last_done = at.done;
    seen.push_back(at.lambda);
    return at.lambda < 0.3;
  });
  CHECK(counted);  // done counts the points, the branch's length unknown ahead
  CHECK(r.status == continuation::Status::stopped_by_callback);
  REQUIRE(!seen.empty());
  CHECK(seen.back() >= 0.3);
  CHECK(seen.back() < 1.0);
  // Every point the callback accepted is in the result, the one it refused is not.
  REQUIRE(r.points.size() == seen.size() - 1);
  for (std::size_t k = 0; k < r.points.size(); ++k) CHECK(r.points[k].lambda == seen[k]);
}

TEST_CASE("the coupled residual norm is a function of its arguments, and the floor is accepted only with the point solver's promise", "[solvers][coupled]") {
  // residual_norm(x, λ, F) of a problem that has seen other states equals, to the bit, the
  // norm a fresh problem gives: the same floor whatever was evaluated before. On the fine mesh
  // the solution's beam residual lies at its round-off floor, above 1e-9 of the load, so the
  // norm is within the tolerance only through the floor: accept() then asks for a correction
  // that moved no deflection by more than 1e-4 of the deflection scale.
  constexpr double kTol = 1e-9;  // the sweep's corrector tolerance
  for (int elements : {40, 4000}) {
    CoupledSettings settings;
    settings.elements = elements;
    const Activations a{0, 0, 0, 0, 1};
    const ActivationPath path{a, {0, 0, 0, 0, 0.9}};
    CoupledModel model(settings);
    const CoupledSolution s = model.solve(a);
    REQUIRE(succeeded(s.status));
    auto fresh = [&](const Eigen::VectorXd& x) {
      CoupledProblem p(settings, path);
      Eigen::VectorXd F;
      p.residual(x, 0.0, F);
      return p.residual_norm(x, 0.0, F);
    };
    CoupledProblem problem(settings, path);
    const Eigen::VectorXd x_star = problem.pack(s.posture.q, s.beam.u);
    Eigen::VectorXd x_zero = x_star;
    x_zero.tail(x_star.size() - 5).setZero();  // the beam undeflected: a much smaller floor
    const double at_star = fresh(x_star);
    INFO("elements " << elements << ", fresh norm at the solution " << at_star);
    CHECK(at_star <= kTol);
    Eigen::VectorXd F_star, F_zero;
    problem.residual(x_star, 0.0, F_star);
    problem.residual(x_zero, 0.0, F_zero);  // the last residual is another state's
    CHECK(problem.residual_norm(x_star, 0.0, F_star) == at_star);
    CHECK(problem.residual_norm(x_zero, 0.0, F_zero) == fresh(x_zero));
    CHECK(problem.residual_norm(x_star, 0.0, F_star) == at_star);
    {
      CoupledProblem other(settings, path);
      Eigen::VectorXd F;
      other.residual(x_zero, 0.0, F);
      other.set_path(path);
      other.residual(x_star, 0.0, F);
      CHECK(other.residual_norm(x_star, 0.0, F) == at_star);
    }
    // States between: scaled perturbations of the solution, evaluated in turn, against fresh
    // problems; and the norm never more than 1 % above the one with the floor always taken.
    const Eigen::VectorXd w = problem.weights();
    for (int k = 0; k < 40; ++k) {
      const double size = std::pow(10.0, -2.0 - 0.25 * k);
      Eigen::VectorXd x = x_star, F;
      for (int i = 0; i < x.size(); ++i) x[i] += size * std::sin(1.0 + 3.7 * i + k) / w[i];
      problem.residual(x, 0.0, F);
      const double v = problem.residual_norm(x, 0.0, F);
      INFO("perturbation " << size);
      CHECK(v == fresh(x));
    }
    // The promise at the floor.
    const int nb = static_cast<int>(x_star.size()) - 5;
    HermiteBeam beam(elements, settings.anterior);
    beam.set_problem(settings.beam, beam_load_from_posture(s.posture.outputs, a.ta));
    const Eigen::VectorXd u = x_star.tail(nb);
    Eigen::VectorXd rb;
    beam.residual(u, rb);
    const double raw = BeamSolver::scaled_norm(beam, rb) / BeamSolver::scaled_norm(beam, beam.load());
    const double scale_m = BeamSolver::deflection_scale(beam, u);
    Eigen::VectorXd dx = Eigen::VectorXd::Zero(x_star.size());
    if (elements == 40) {
      CHECK(raw <= kTol);  // converged without the floor: accepted as it is
      CHECK(problem.accept(x_star, 0.0, F_star, kTol, Eigen::VectorXd()));
      continue;
    }
    INFO("beam residual without the floor " << raw);
    REQUIRE(raw > kTol);  // only the floor makes the solution converged
    CHECK_FALSE(problem.accept(x_star, 0.0, F_star, kTol, Eigen::VectorXd()));  // no correction seen
    CHECK(problem.accept(x_star, 0.0, F_star, kTol, dx));                       // a vanishing one
    // Corrections of the deflections alone, on the anterior or the posterior half of the fold.
    auto contact_change = [&](const Eigen::VectorXd& d) {
      return std::abs(beam.contact_measures(u).elements_in_contact -
                      beam.contact_measures(u - d.tail(nb)).elements_in_contact);
    };
    auto correction = [&](double size_m, int half) {
      Eigen::VectorXd d = Eigen::VectorXd::Zero(x_star.size());
      for (int i = 0; i < nb; ++i)
        if (beam.is_deflection_unknown(i) && (half < 0 || (2 * i < nb) == (half == 0)))
          d[5 + i] = size_m * std::sin(0.3 * i);
      return d;
    };
    // Within the accuracy bound but moving the contact set by more than one element (the
    // contact boundary of the fine mesh moves with tens of nanometres): refused.
    dx = correction(0.5e-4 * scale_m, -1);
    REQUIRE(contact_change(dx) >= 2);
    CHECK_FALSE(problem.accept(x_star, 0.0, F_star, kTol, dx));
    // Within the bound on a half whose contact set it leaves: accepted; four times larger: not.
    int settled_half = -1;
    for (int half : {0, 1})
      if (contact_change(correction(2e-4 * scale_m, half)) <= 1) settled_half = half;
    REQUIRE(settled_half >= 0);
    dx = correction(0.5e-4 * scale_m, settled_half);
    CHECK(problem.accept(x_star, 0.0, F_star, kTol, dx));
    CHECK_FALSE(problem.accept(x_star, 0.0, F_star, kTol, 4.0 * dx));
  }
}

