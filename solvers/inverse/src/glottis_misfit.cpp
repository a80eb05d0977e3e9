#include "vfbeam/solvers/inverse/glottis_misfit.hpp"
#include "vfbeam/solvers/base/stopwatch.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "vfbeam/core/invalid_input.hpp"
#include <Eigen/Cholesky>

#include "vfbeam/solvers/posture/posture_static_solver.hpp"

namespace vfbeam {

std::vector<Muscle> FitParameters::free_muscles() const {
  std::vector<Muscle> f;
  for (Muscle m : kMuscles)
    if (free[m]) f.push_back(m);
  return f;
}

void FitParameters::validate() const {
  if (free_muscles().empty()) throw InvalidInput("free", "(none)", "at least one of lca, ia, pca, ct, ta");
  for (int k = 0; k < 5; ++k)
    require_in_closed(std::string("fixed.a_") + kMuscleNames[k], fixed.muscle(k), 0.0, 1.0);
  for (int k = 0; k < 5; ++k) {
    const auto& pr = priors[static_cast<std::size_t>(k)];
    if (!pr) continue;
    const std::string name = std::string("priors.") + kMuscleNames[k];
    require_in_closed(name + ".mean", pr->mean, 0.0, 1.0);
    if (!std::isfinite(pr->sigma) || !(pr->sigma > 0.0) || pr->sigma > 100.0)
      throw InvalidInput(name + ".sigma", format_value(pr->sigma), "(0, 100]");
  }
}


namespace {
}  // namespace

GlottisMisfit::GlottisMisfit(const CoupledSettings& settings, GlottisObservation observation, FitParameters parameters)
    : settings_((settings.validate(), settings)),
      observation_((observation.validate(settings.beam.L0_m), std::move(observation))),
      parameters_((parameters.validate(), std::move(parameters))),
      free_(parameters_.free_muscles()),
      model_(settings_),
      problem_(settings_, ActivationPath{parameters_.fixed, parameters_.fixed}) {
  for (Muscle m : free_)
    if (parameters_.priors[m]) prior_rows_.push_back(m);
  const GlottisObservation& o = observation_;
  feature_rows_ = (o.posterior_gap_m ? 1 : 0) + (o.max_gap_m ? 1 : 0) + (o.gap_area_m2 ? 1 : 0) +
                  (o.glottic_angle_deg ? 1 : 0) + (o.fold_length_m ? 1 : 0) +
                  (o.extent == ObservationExtent::whole ? 1 : 0) + (o.pattern ? 5 : 0);
  if (o.extent == ObservationExtent::whole)
    observed_end_x1_m_ = *std::max_element(o.x1_m.begin(), o.x1_m.end());
}

GlottisMisfit::GlottisMisfit(const GlottisMisfit& other)
    : GlottisMisfit(other.settings_, other.observation_, other.parameters_) {
  stop_ = other.stop_;
  warm_u_ = other.warm_u_;
  warm_q_ = other.warm_q_;
  have_q_ = other.have_q_;
  recent_ = other.recent_;
}

GlottisMisfit::~GlottisMisfit() = default;

void GlottisMisfit::add_counters(const GlottisMisfit& other) {
  solves_ += other.solves_;
  solves_after_stop_ += other.solves_after_stop_;
  jacobians_ += other.jacobians_;
  beam_solves_ += other.beam_solves_;
  relaxations_ += other.relaxations_;
  beam_seconds_ += other.beam_seconds_;
  solve_seconds_ += other.solve_seconds_;
  sensitivity_seconds_ += other.sensitivity_seconds_;
}

Activations GlottisMisfit::activations(const double* p) const {
  Activations a = parameters_.fixed;
  for (std::size_t j = 0; j < free_.size(); ++j) a[free_[j]] = p[j];
  return a;
}

bool GlottisMisfit::solve_at(const double* p) {
  const std::vector<double> pv(p, p + free_.size());
  if (have_solution_ && pv == last_p_) return true;
  const auto t0 = std::chrono::steady_clock::now();
  const Activations a = activations(p);
  have_solution_ = false;
  dx_valid_ = false;
  // A trust region returns to points it has seen (a rejected step, then the Jacobian at the
  // accepted point): the last few solutions are kept.
  const auto hit = std::find_if(recent_.begin(), recent_.end(), [&](const auto& e) { return e.first == pv; });
  if (hit != recent_.end()) {
    solution_ = hit->second;
  } else {
    if (stop_ && stop_()) return false;
    ++solves_;
    CoupledSolution s = model_.solve(a, warm_u_.size() > 0 ? &warm_u_ : nullptr, have_q_ ? &warm_q_ : nullptr);
    relaxations_ += s.posture.relaxations;
    solve_seconds_ += seconds_since(t0);
    if (stop_ && stop_()) ++solves_after_stop_;
    if (!succeeded(s.status)) return false;
    solution_ = std::move(s);
    if (recent_.size() == kRecent) recent_.erase(recent_.begin());
    recent_.emplace_back(pv, solution_);
  }
  warm_u_ = solution_.beam.u;
  warm_q_ = solution_.posture.q;
  have_q_ = solution_.posture.status == SolverStatus::converged;
  problem_.set_path(ActivationPath{a, a});
  x_ = problem_.pack(solution_.posture.q, solution_.beam.u);
  last_p_ = pv;
  have_solution_ = true;
  return true;
}

void GlottisMisfit::state_tangent() {
  if (dx_valid_) return;
  const auto t0 = std::chrono::steady_clock::now();
  ++jacobians_;
  const int k = parameters();
  dx_dp_.resize(problem_.size(), k);
  if (!problem_.linearize(x_, 0.0)) {
    dx_dp_.setConstant(std::numeric_limits<double>::quiet_NaN());
  } else {
    Eigen::MatrixXd B(problem_.size(), k);
    Eigen::VectorXd Fa;
    for (int j = 0; j < k; ++j) {
      Activations e{};
      e[free_[static_cast<std::size_t>(j)]] = 1.0;
      problem_.activation_derivative(e, Fa);
      B.col(j) = Fa;
    }
    Eigen::MatrixXd Y;
    problem_.solve(B, Y);
    dx_dp_ = -Y;
  }
  dx_valid_ = true;
  sensitivity_seconds_ += seconds_since(t0);
}

void GlottisMisfit::feature_values(const Eigen::VectorXd& x, double* out) {
  const GlottisObservation& o = observation_;
  const BeamSolution shape = problem_.shape(x, 0.0);
  int i = 0;
  if (o.posterior_gap_m) out[i++] = (shape.posterior_gap_m - o.posterior_gap_m->value) / o.posterior_gap_m->sigma;
  if (o.max_gap_m) out[i++] = (shape.max_gap_m - o.max_gap_m->value) / o.max_gap_m->sigma;
  if (o.gap_area_m2) out[i++] = (shape.gap_area_m2 - o.gap_area_m2->value) / o.gap_area_m2->sigma;
  if (o.glottic_angle_deg)
    out[i++] = (problem_.posture_outputs(x).glottic_angle_deg - o.glottic_angle_deg->value) / o.glottic_angle_deg->sigma;
  if (o.fold_length_m)
    out[i++] = ((1.0 + problem_.posture_outputs(x).strain) * settings_.beam.L0_m - o.fold_length_m->value) / o.fold_length_m->sigma;
  if (o.extent == ObservationExtent::whole) {  // the last observed point is the vocal process
    GlottalFramePoint end;
    GlottalFrame(problem_).point(x, 0.0, settings_.elements - 1, 1.0, end, false);
    out[i++] = (end.x1_m - observed_end_x1_m_) / o.noise_m;
  }
  if (o.pattern) {
    const std::array<double, 5> pen =
        pattern_penalties(pattern_indicators(shape.pattern_s, shape.pattern_gap_m, settings_.pattern), o.pattern->pattern);
    for (double v : pen) out[i++] = v / o.pattern->sigma_m;
  }
}

bool GlottisMisfit::evaluate(const double* p, Eigen::VectorXd& r, Eigen::MatrixXd* J) {
  for (std::size_t j = 0; j < free_.size(); ++j)
    if (!std::isfinite(p[j])) return false;
  if (!solve_at(p)) return false;
  const int m = observation_.points(), k = parameters();
  r.resize(residuals());
  Eigen::MatrixXd G;  // state gradient of the profile's half-gaps
  Eigen::VectorXd gap;
  if (m > 0) {
    GlottalFrame(problem_).half_gaps_at(x_, 0.0, observation_.x1_m, gap, J ? &G : nullptr);
    for (int i = 0; i < m; ++i) r[i] = (gap[i] - observation_.x2_m[static_cast<std::size_t>(i)]) / observation_.noise_m;
  }
  if (feature_rows_ > 0) feature_values(x_, r.data() + m);
  const Activations a = activations(p);
  for (std::size_t i = 0; i < prior_rows_.size(); ++i) {
    const Muscle mus = prior_rows_[i];
    const ActivationPrior& pr = *parameters_.priors[mus];
    r[data_residuals() + static_cast<int>(i)] = (a[mus] - pr.mean) / pr.sigma;
  }
  if (!J) return true;
  state_tangent();
  if (!dx_dp_.allFinite()) return false;  // the coupled Jacobian could not be factorised
  const auto t0 = std::chrono::steady_clock::now();
  J->setZero(residuals(), k);
  if (m > 0) J->topRows(m) = G * dx_dp_ / observation_.noise_m;
  if (feature_rows_ > 0) {
    constexpr double h = 1e-6;  // [unit activation]
    std::vector<double> fp(static_cast<std::size_t>(feature_rows_)), fm(fp.size());
    for (int j = 0; j < k; ++j) {
      try {  // a state off the tangent may leave the section's range (a refused strain)
        feature_values(x_ + h * dx_dp_.col(j), fp.data());
        feature_values(x_ - h * dx_dp_.col(j), fm.data());
      } catch (const InvalidInput&) {
        return false;
      }
      for (int i = 0; i < feature_rows_; ++i)
        (*J)(m + i, j) = (fp[static_cast<std::size_t>(i)] - fm[static_cast<std::size_t>(i)]) / (2 * h);
    }
  }
  for (std::size_t i = 0; i < prior_rows_.size(); ++i) {
    const Muscle mus = prior_rows_[i];
    const auto col = std::find(free_.begin(), free_.end(), mus) - free_.begin();
    (*J)(data_residuals() + static_cast<int>(i), col) = 1.0 / parameters_.priors[mus]->sigma;
  }
  sensitivity_seconds_ += seconds_since(t0);
  return J->allFinite();
}

bool GlottisMisfit::evaluate_drive(const BeamLoad& drive, Eigen::VectorXd& r) {
  if (!std::isfinite(drive.strain) || !std::isfinite(drive.theta_g_rad) || !std::isfinite(drive.a_ta)) return false;
  if (have_drive_r_ && drive.strain == last_drive_.strain && drive.theta_g_rad == last_drive_.theta_g_rad &&
      drive.a_ta == last_drive_.a_ta) {  // the same drive again (an optimiser's first evaluation)
    r = drive_r_;
    return true;
  }
  if (stop_ && stop_()) return false;
  const auto t0 = std::chrono::steady_clock::now();
  ++beam_solves_;
  have_drive_r_ = false;
  // The coupled state of the last evaluate() no longer matches problem_'s path after this.
  have_solution_ = false;
  dx_valid_ = false;
  const PostureModel& posture = model_.posture_model();
  // Joints q with outputs (ε̄, θ_G) = drive: Newton with min-norm steps on the two outputs.
  JointState<double> q = drive_q_;
  bool found = false;
  for (int it = 0; it < 40; ++it) {
    const PostureOutputs o = posture.outputs(q);
    const Eigen::Vector2d e(o.strain - drive.strain, o.theta_g - drive.theta_g_rad);
    if (!e.allFinite()) break;
    if (std::abs(e[0]) <= 1e-14 && std::abs(e[1]) <= 1e-14) {
      found = true;
      break;
    }
    Eigen::Matrix<double, 1, 5> ds, dt;
    posture_drive_gradients(posture, q, ds, dt);
    Eigen::Matrix<double, 2, 5> D;
    D.row(0) = ds;
    D.row(1) = dt;
    const Eigen::Matrix<double, 5, 1> step = D.transpose() * (D * D.transpose()).ldlt().solve(e);
    if (!step.allFinite()) break;
    q = {q.xi_a - step[0], q.psi_a - step[1], q.theta_a - step[2], q.eps_t - step[3], q.eps_r - step[4]};
  }
  if (!found) {
    drive_q_ = JointState<double>{};
    beam_seconds_ += seconds_since(t0);
    return false;
  }
  try {
    drive.validate();
    if (!drive_beam_) {
      drive_beam_ = std::make_unique<HermiteBeam>(settings_.elements, settings_.anterior);
      drive_solver_ = std::make_unique<BeamSolver>(settings_.beam_solver);
    }
    const SectionProperties section = compute_section(settings_.beam, drive);
    drive_beam_->set_problem_with_section(settings_.beam, section, drive);
    BeamSolverResult b = drive_solver_->solve(*drive_beam_, drive_u_);
    if (!succeeded(b.status)) {
      drive_u_.resize(0);
      beam_seconds_ += seconds_since(t0);
      return false;
    }
    drive_u_ = b.u;
    drive_q_ = q;
    Activations a{};
    a.ta = drive.a_ta;
    problem_.set_path(ActivationPath{a, a});
    const Eigen::VectorXd x = problem_.pack(q, b.u);
    const int m = observation_.points();
    r.resize(data_residuals());
    if (m > 0) {
      Eigen::VectorXd gap;
      GlottalFrame(problem_).half_gaps_at(x, 0.0, observation_.x1_m, gap, nullptr);
      for (int i = 0; i < m; ++i) r[i] = (gap[i] - observation_.x2_m[static_cast<std::size_t>(i)]) / observation_.noise_m;
    }
    if (feature_rows_ > 0) feature_values(x, r.data() + m);
  } catch (const InvalidInput&) {  // a load outside the model's range
    beam_seconds_ += seconds_since(t0);
    return false;
  }
  beam_seconds_ += seconds_since(t0);
  if (!r.allFinite()) return false;
  last_drive_ = drive;
  drive_r_ = r;
  have_drive_r_ = true;
  return true;
}

double GlottisMisfit::rms_m(const Eigen::VectorXd& r) const {
  const int m = observation_.points();
  if (m == 0) return std::numeric_limits<double>::quiet_NaN();
  return observation_.noise_m * std::sqrt(r.head(m).squaredNorm() / m);
}

void GlottisMisfit::half_gaps(const std::vector<double>& x1_m, Eigen::VectorXd& gap_m, Eigen::MatrixXd& d_gap_dp) {
  Eigen::MatrixXd G;
  GlottalFrame(problem_).half_gaps_at(x_, 0.0, x1_m, gap_m, &G);
  state_tangent();
  d_gap_dp = G * dx_dp_;
}

GlottisObservation observe_model(const CoupledSettings& settings, const Activations& a, double from, double to,
                                 int points, double noise_m) {
  if (!(from >= 0.0 && from < to && to <= 1.0))
    throw InvalidInput("from:to", format_value(from) + ":" + format_value(to), "0 <= from < to <= 1");
  require_in_closed("points", points, 2, 100000);
  FitParameters one;  // any free muscle: the solve is at `a`
  one.free = {true, false, false, false, false};
  one.fixed = a;
  GlottisObservation probe;
  probe.posterior_gap_m = MeasuredValue{0, 1e-3};
  GlottisMisfit m(settings, probe, one);
  Eigen::VectorXd r;
  const double p = a.lca;
  if (!m.evaluate(&p, r, nullptr)) throw SolverFailure("observe_model: the point solve at the activations did not succeed");
  const double end = m.fold_end_x1_m();
  GlottisObservation o;
  for (int i = 0; i < points; ++i) o.x1_m.push_back(end * (from + (to - from) * i / (points - 1)));
  Eigen::VectorXd gap;
  Eigen::MatrixXd d;
  m.half_gaps(o.x1_m, gap, d);
  o.x2_m.assign(gap.data(), gap.data() + gap.size());
  o.noise_m = noise_m;
  return o;
}

double GlottisMisfit::fold_end_x1_m() {
  GlottalFramePoint p;
  GlottalFrame(problem_).point(x_, 0.0, settings_.elements - 1, 1.0, p, false);
  return p.x1_m;
}

}  // namespace vfbeam
