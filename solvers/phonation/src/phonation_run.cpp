#include "vfbeam/solvers/phonation/phonation_run.hpp"
#include "vfbeam/solvers/base/stopwatch.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>

#include "vfbeam/core/invalid_input.hpp"
#include "vfbeam/core/posture_model.hpp"
#include "vfbeam/core/section.hpp"
#include "vfbeam/solvers/beam/beam_solution.hpp"
#include "vfbeam/solvers/beam/beam_solver.hpp"
#include "vfbeam/solvers/coupled/coupled_model.hpp"
#include "vfbeam/solvers/beam/hermite_beam.hpp"
#include "vfbeam/solvers/phonation/phonation_step.hpp"
#include "vfbeam/solvers/posture/posture_fixed_step.hpp"
#include "vfbeam/solvers/posture/posture_run.hpp"

namespace vfbeam::phonation {

const char* to_string(GlottisModel g) { return g == GlottisModel::beam ? "beam" : "triangular"; }
const char* to_string(PostureMode p) { return p == PostureMode::transient ? "transient" : "static"; }
const char* to_string(PhonationStatus s) {
  switch (s) {
    case PhonationStatus::converged: return "converged";
    case PhonationStatus::unstable: return "unstable";
    case PhonationStatus::failed: return "failed";
  }
  return "failed";
}

void PhonationOptions::validate() const {
  activations.validate();
  require_in_closed("lung_pressure_Pa", lung_pressure_Pa, 0.0, 20000.0);
  require_in_closed("ramp_s", ramp_s, 0.0, 10.0);
  if (!std::isfinite(duration_s) || !(duration_s > 0) || duration_s > 60.0)
    throw InvalidInput("duration_s", format_value(duration_s), "(0, 60]");
  if (!std::isfinite(analysis_s) || !(analysis_s > 0) || analysis_s > duration_s)
    throw InvalidInput("analysis_s", format_value(analysis_s), "(0, duration_s = " + format_value(duration_s) + "]");
  if (analysis_s * 44100.0 < 16) throw InvalidInput("analysis_s", format_value(analysis_s), "[16/44100, duration_s]");
  if (posture_interval_samples < 1 || posture_interval_samples > 1000)
    throw InvalidInput("posture_interval_samples", std::to_string(posture_interval_samples), "[1, 1000]");
  vocal_tract.validate("vocal_tract");
  subglottal.validate("subglottal_tract");
  require_in_closed("distance_m", distance_m, 0.0, 100.0);
  if (coupled.elements < 10 || coupled.elements > 2000)
    throw InvalidInput("elements", std::to_string(coupled.elements), "[10, 2000]");
  if (fold_rest_length_m) require_in_closed("fold_rest_length_m", *fold_rest_length_m, 1e-3, 50e-3);
  coupled.validate();
}

std::string PhonationResult::brief_report() const {
  char buf[256];
  std::snprintf(buf, sizeof buf, "phonation %s: %ld samples, %ld posture updates, %s, f0 %s Hz, %.3f s",
                to_string(status), counters.samples, counters.posture_updates,
                measures.oscillates ? "oscillates" : "no oscillation",
                measures.f0_hz ? std::to_string(*measures.f0_hz).c_str() : "-", seconds);
  return buf;
}

namespace {

/// The beam glottis under the transient posture: the beam re-solved from the posture at each
/// update, warm-started from the previous solution (§16, choice 5).
struct BeamTracker {
  explicit BeamTracker(CoupledSettings s)
      : settings(std::move(s)), beam(settings.elements, settings.anterior), solver(settings.beam_solver) {}
  CoupledSettings settings;
  HermiteBeam beam;
  BeamSolver solver;
  Eigen::VectorXd u;
  long solves = 0;
  double seconds = 0;
  std::string message;
  /// The beam's rest profile for posture outputs o, or empty when the solve fails.
  std::optional<BeamSolution> solve(const PostureOutputs& o, double a_ta) {
    const auto t0 = std::chrono::steady_clock::now();
    BeamLoad load = beam_load_from_posture(o, a_ta);
    std::optional<BeamSolution> out;
    try {
      load.validate();
      const SectionProperties section = compute_section(settings.beam, load);
      beam.set_problem_with_section(settings.beam, section, load);
      const BeamSolverResult r = solver.solve(beam, u);
      ++solves;
      if (succeeded(r.status)) {
        u = r.u;
        out = postprocess(beam, section, u, settings.pattern);
      } else {
        message = "the beam did not converge: " + r.message;
      }
    } catch (const InvalidInput& e) {
      message = std::string("the posture left the beam's range: ") + e.what();
    }
    seconds += seconds_since(t0);
    return out;
  }
};

/// The cover profile of a beam solution for parameters p (z = s·L_g, §16).
ProfileGlottis beam_profile(const BeamSolution& shape, const BodyCoverParameters& p, bool tabulate) {
  std::vector<double> z(shape.pattern_s.size());
  for (std::size_t k = 0; k < z.size(); ++k) z[k] = shape.pattern_s[k] * p.L_g_m;
  return ProfileGlottis(z, shape.pattern_gap_m, p.xi01_m - p.xi02_m, AreaRule::pointwise_minimum, 5e6, tabulate);
}

RestGlottis beam_rest_glottis(const BeamSolution& shape, const BodyCoverParameters& p) {
  RestGlottis r;
  r.model = GlottisModel::beam;
  r.length_m = p.L_g_m;
  r.xi02_m = p.xi02_m;
  r.pgo_area_m2 = p.pgo_area_m2;
  r.pattern = shape.pattern;
  for (Eigen::Index k = 0; k < shape.nodes.size(); ++k) {
    r.x1_m.push_back(shape.nodes.x1_m[k]);
    r.x2_m.push_back(shape.nodes.x2_m[k]);
  }
  return r;
}

}  // namespace

RestGlottis triangular_rest_glottis(const BodyCoverParameters& p) {
  RestGlottis r;
  r.model = GlottisModel::triangular;
  r.length_m = p.L_g_m;
  r.xi02_m = p.xi02_m;
  r.pgo_area_m2 = p.pgo_area_m2;
  std::vector<double> s;
  for (int k = 0; k <= 20; ++k) {
    s.push_back(k / 20.0);
    r.x1_m.push_back(p.L_g_m * k / 20.0);
    r.x2_m.push_back(std::max(0.0, p.xi02_m) * k / 20.0);
  }
  r.pattern = classify_pattern(s, r.x2_m, PatternOptions{});
  return r;
}

PhonationResult run_phonation(const PhonationOptions& o) {
  o.validate();
  const auto t0 = std::chrono::steady_clock::now();
  PhonationResult res;
  const PostureModel model(posture_parameters(o.coupled.set, o.coupled.posture_overrides), o.coupled.posture);
  const Activations& a = o.activations;
  PostureState y = PostureState::Zero();
  std::optional<ProfileGlottis> profile;
  RestGlottis beam_rest;
  BodyCoverDimensions dims;
  BeamTracker tracker(o.coupled);
  const bool beam = o.glottis == GlottisModel::beam;
  if (beam) dims.length_m = tracker.settings.beam.L0_m;  // choice 7: the beam's length
  if (o.fold_rest_length_m) dims.length_m = *o.fold_rest_length_m;
  if (beam && o.posture == PostureMode::static_equilibrium) {
    // The coupled beam at the same activations: its rest half-gap is the cover's medial
    // surface (§16), and its length the fold's (choice 7: the body-cover rules use the beam's L0).
    const auto t_beam = std::chrono::steady_clock::now();
    CoupledModel cm(tracker.settings);
    const CoupledSolution sol = cm.solve(a);
    res.counters.beam_solves = 1;
    res.counters.beam_seconds = seconds_since(t_beam);
    if (!succeeded(sol.status)) {
      res.status = PhonationStatus::failed;
      res.message = "the coupled beam did not converge: " + sol.message;
      return res;
    }
    y = model.steady_state_of(sol.posture.q, a);
    const BodyCoverParameters p0 = body_cover_parameters(model, y, a.ta, dims);
    profile.emplace(beam_profile(sol.shape, p0, true));
    beam_rest = beam_rest_glottis(sol.shape, p0);
    for (const auto& w : sol.warnings()) res.warnings.push_back("beam: " + w);
  } else if (o.posture == PostureMode::static_equilibrium) {
    PostureOptions in;
    in.activations = a;
    in.set = o.coupled.set;
    in.overrides = o.coupled.posture_overrides;
    in.method = PostureMethod::static_solve;
    in.model = o.coupled.posture;
    const PostureResult po = run_posture(in);
    if (!succeeded(po.status)) {
      res.status = PhonationStatus::failed;
      res.message = "the static posture did not converge: " + po.message;
      return res;
    }
    y = model.steady_state_of(po.q, a);
    for (const auto& w : po.warnings) res.warnings.push_back("posture: " + w);
  }
  // The reference computes the parameters before the posture's InitModel: the rest state (§2).
  BodyCoverParameters p = body_cover_parameters(model, y, a.ta, dims);
  // The transient beam glottis: the beam of the rest posture first, re-solved at each update.
  std::optional<BeamSolution> shape;
  auto track_beam = [&]() {
    shape = tracker.solve(model.outputs(PostureModel::joints_of(y)), a.ta);
    if (!shape) return false;
    profile.emplace(beam_profile(*shape, p, false));
    return true;
  };
  if (beam && o.posture == PostureMode::transient && !track_beam()) {
    res.status = PhonationStatus::failed;
    res.message = tracker.message;
    return res;
  }

  PhonationSystem sys(o.vocal_tract, o.subglottal, TbcmVariant{o.reference_compatible}, o.noise, o.seed);
  if (profile) sys.set_profile(*profile);
  sys.init(p);
  const double fs = sys.fs_hz();
  const long N = std::lround(o.duration_s * fs);
  // The ramp's length in samples. The reference writes it ceil(0.1·T_pre·fs) with T_pre = 0.4 s,
  // which binary floating point evaluates to 1765, one sample more than ceil(0.04·fs) = 1764
  // (§2 step 1 says 1764): reference_compatible evaluates the reference's own expression.
  const long N_ramp = o.reference_compatible ? static_cast<long>(std::ceil(0.1 * (10.0 * o.ramp_s) * fs))
                                             : static_cast<long>(std::ceil(o.ramp_s * fs));
  const double Ts_posture = o.posture_interval_samples / fs;
  PhonationSignals sig;
  sig.fs_hz = fs;
  // The measures need the analysed tail even when the signals are not kept.
  const long keep_from = o.record_signals ? 0 : N - std::lround(o.analysis_s * fs);
  sig.samples.reserve(static_cast<std::size_t>(N - keep_from));
  res.status = PhonationStatus::converged;
  for (long n = 1; n <= N; ++n) {
    // 1. The lung-pressure ramp, a quarter sine over N_ramp samples.
    const double P_L = n < N_ramp ? o.lung_pressure_Pa * std::sin(std::numbers::pi * static_cast<double>(n) /
                                                                   (2.0 * static_cast<double>(N_ramp)))
                                  : o.lung_pressure_Pa;
    // 2. The posture every posture_interval_samples samples (transient only).
    if (o.posture == PostureMode::transient && n % o.posture_interval_samples == 0) {
      posture_fixed_step(model, a, Ts_posture, y);
      p = body_cover_parameters(model, y, a.ta, dims);
      ++res.counters.posture_updates;
      if (beam) {
        if (!track_beam()) {
          res.status = PhonationStatus::failed;
          res.message = tracker.message + " (t = " + format_value(n / fs) + " s)";
          break;
        }
        sys.set_profile(*profile);
      }
    }
    // 3.–9. The phonation step.
    const PhonationSample s = sys.step(p, P_L);
    ++res.counters.samples;
    if (n > keep_from) sig.samples.push_back(s);
    const TbcmState& x = s.state;
    if (!std::isfinite(x.x_u_m + x.x_l_m + x.x_b_m + x.v_u_m_s + x.v_l_m_s + x.v_b_m_s + s.U_g_m3s) ||
        std::abs(x.x_u_m) > 0.05 || std::abs(x.x_l_m) > 0.05 || std::abs(x.x_b_m) > 0.05) {
      res.status = PhonationStatus::unstable;
      res.message = "the fold state left the physical range at t = " + format_value(n / fs) + " s";
      break;
    }
  }
  res.parameters = p;
  res.posture = model.outputs(PostureModel::joints_of(y));
  if (beam && o.posture == PostureMode::transient) {
    res.counters.beam_solves = tracker.solves;
    res.counters.beam_seconds = tracker.seconds;
    if (shape) {
      beam_rest = beam_rest_glottis(*shape, p);
      for (const auto& w : shape->warnings) res.warnings.push_back("beam (end of run): " + w);
    }
  }
  res.rest_glottis = beam ? beam_rest : triangular_rest_glottis(p);
  if (res.status == PhonationStatus::converged) {
    res.message = "the run completed";
    MeasureOptions mo;
    mo.analysis_s = o.analysis_s;
    mo.distance_m = o.distance_m;
    mo.lips_area_m2 = o.vocal_tract.area_m2.back();
    res.measures = phonation_measures(sig, mo);
    if (!res.measures.oscillates) res.warnings.push_back("the folds do not oscillate: the measures of a cycle are null");
  }
  if (o.record_signals) res.signals = std::move(sig);
  res.seconds = seconds_since(t0);
  return res;
}

}  // namespace vfbeam::phonation
