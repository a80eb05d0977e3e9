#include "phonate_command.hpp"

#include "command_options.hpp"
#include "phonation_figures.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <memory>
#include <numbers>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "vfbeam/cli/number_parse.hpp"
#include "vfbeam/cli/output_file.hpp"
#include "vfbeam/cli/svg_plot.hpp"
#include "vfbeam/core/glottal_pattern.hpp"
#include "vfbeam/core/invalid_input.hpp"
#include "vfbeam/solvers/phonation/phonation_run.hpp"
#include "vfbeam/io/phonation_summary.hpp"
#include "vfbeam/io/posture_json.hpp"
#include "vfbeam/solvers/phonation/phonation_threshold.hpp"
#include "vfbeam/solvers/phonation/replay.hpp"
#include "vfbeam/solvers/posture/posture_run.hpp"

namespace vfbeam::cli {

namespace {

using namespace vfbeam::phonation;
using nlohmann::json;

struct PhonateArgs {
  std::string lca = "0", ia = "0", pca = "0", ct = "0", ta = "0";
  std::string lung_pressure = "800", glottis = "beam", posture = "static", duration = "0.5",
              analysis = "0.2", vowel = "A", tract, set = "Alzamendi2020", noise = "on", seed = "1",
              distance = "0", collision = "on", collision_search = "original", elements = "100";
  bool reference_compatible = false, threshold = false;
  std::string signals, wav, figure, replay, output = "-";
  BeamSetupArgs setup;  ///< the beam glottis's beam options, as for shape
  CLI::App* cmd = nullptr;
};

json opt(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

std::string signals_csv(const PhonationSignals& s, bool velocities) {
  std::ostringstream out;
  write_signals_csv(out, s, velocities);
  return out.str();
}

/// 16-bit PCM mono WAV of P_out: a 2nd-order Butterworth high-pass at 50 Hz (bilinear, run
/// forward) removes the DC, 10 ms raised-cosine fades at both ends, the peak scaled to 0.9.
std::string wav_bytes(const PhonationSignals& s) {
  const std::size_t n = s.samples.size();
  const double fs = s.fs_hz;
  std::vector<double> y(n);
  const double K = std::tan(std::numbers::pi * 50.0 / fs), q = std::sqrt(2.0);
  const double norm = 1.0 / (1.0 + q * K + K * K);
  const double b0 = norm, b1 = -2.0 * norm, b2 = norm, a1 = 2.0 * (K * K - 1.0) * norm, a2 = (1.0 - q * K + K * K) * norm;
  double x1 = 0, x2 = 0, y1 = 0, y2 = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double x = s.samples[k].P_out_Pa;
    const double v = b0 * x + b1 * x1 + b2 * x2 - a1 * y1 - a2 * y2;
    x2 = x1; x1 = x; y2 = y1; y1 = v;
    y[k] = v;
  }
  const std::size_t fade = std::min(n / 2, static_cast<std::size_t>(0.01 * fs));
  for (std::size_t k = 0; k < fade; ++k) {
    const double w = 0.5 - 0.5 * std::cos(std::numbers::pi * static_cast<double>(k) / static_cast<double>(fade));
    y[k] *= w;
    y[n - 1 - k] *= w;
  }
  double peak = 0;
  for (double v : y) peak = std::max(peak, std::abs(v));
  const double gain = peak > 0 ? 0.9 / peak : 0.0;
  std::string b;
  auto u32 = [&](std::uint32_t v) { for (int i = 0; i < 4; ++i) b.push_back(static_cast<char>((v >> (8 * i)) & 0xff)); };
  auto u16 = [&](std::uint16_t v) { for (int i = 0; i < 2; ++i) b.push_back(static_cast<char>((v >> (8 * i)) & 0xff)); };
  const auto rate = static_cast<std::uint32_t>(std::lround(fs));
  const auto data = static_cast<std::uint32_t>(2 * n);
  b += "RIFF"; u32(36 + data); b += "WAVE";
  b += "fmt "; u32(16); u16(1); u16(1); u32(rate); u32(2 * rate); u16(2); u16(16);
  b += "data"; u32(data);
  for (double v : y) {
    const long q16 = std::lround(std::clamp(v * gain, -1.0, 1.0) * 32767.0);
    u16(static_cast<std::uint16_t>(static_cast<std::int16_t>(q16)));
  }
  return b;
}

/// The last cycles of area and flow, the flow spectrum with H1 and H2 marked, the rest profile.
std::string figure_svg(const PhonationResult& r, double analysis_s) {
  const auto& smp = r.signals.samples;
  const double fs = r.signals.fs_hz;
  const double f0 = r.measures.f0_hz.value_or(100.0);
  const std::size_t shown = std::min(smp.size(), static_cast<std::size_t>(std::lround(std::min(analysis_s, 4.0 / f0) * fs)));
  Plot wave{"glottal area and flow, last cycles", "t [ms]", "a_g [mm^2], U_g [100 ml/s]", {}, false, 640, 300};
  PlotSeries area{"area a_g [mm^2]", {}, {}, palette(0)}, flow{"flow U [100 ml/s]", {}, {}, palette(1)};
  for (std::size_t k = smp.size() - shown; k < smp.size(); ++k) {
    const double t = 1e3 * static_cast<double>(k + 1) / fs;
    area.x.push_back(t); area.y.push_back(smp[k].a_g_m2 * 1e6);
    flow.x.push_back(t); flow.y.push_back(smp[k].U_t_m3s * 1e4);
  }
  wave.series = {area, flow};
  // Spectrum of the analysed flow (Hann window), in dB re its maximum, up to 10 f0.
  const std::size_t N = std::min(smp.size(), static_cast<std::size_t>(std::lround(analysis_s * fs)));
  Plot spec{"flow spectrum (Hann window), H1 and H2 marked", "f [Hz]", "level [dB re max]", {}, false, 640, 300};
  const PlotSeries line = flow_spectrum_series(r.signals, analysis_s, std::min(fs / 2, 10 * f0),
                                               fs / static_cast<double>(std::max<std::size_t>(N, 1)) / 4, "", palette(1));
  spec.series = {line};
  if (r.measures.f0_hz) {
    PlotSeries marks{"H1, H2", {}, {}, palette(3), false, true, false};
    for (int h = 1; h <= 2; ++h) {
      std::size_t best = 0;
      for (std::size_t k = 0; k < line.x.size(); ++k)
        if (std::abs(line.x[k] - h * f0) < 0.05 * f0 && line.y[k] > (best ? line.y[best] : -1e300)) best = k;
      marks.x.push_back(line.x[best]);
      marks.y.push_back(line.y[best]);
    }
    spec.series.push_back(marks);
  }
  Plot prof{"rest glottis (one fold)", "x1 along the fold [mm]", "half-gap x2 [mm]", {}, false, 640, 300};
  PlotSeries g{"rest profile", {}, {}, palette(0)};
  for (std::size_t k = 0; k < r.rest_glottis.x1_m.size(); ++k) {
    g.x.push_back(r.rest_glottis.x1_m[k] * 1e3);
    g.y.push_back(r.rest_glottis.x2_m[k] * 1e3);
  }
  prof.series = {g};
  return render_svg(Figure{{wave, spec, prof}});
}

int run(const PhonateArgs& a) {
  const auto t0 = std::chrono::steady_clock::now();
  PhonationOptions o;
  o.activations = {parse_number_in("--lca", a.lca, 0, 1), parse_number_in("--ia", a.ia, 0, 1),
                   parse_number_in("--pca", a.pca, 0, 1), parse_number_in("--ct", a.ct, 0, 1),
                   parse_number_in("--ta", a.ta, 0, 1)};
  o.lung_pressure_Pa = parse_number_in("--lung-pressure", a.lung_pressure, 0, 20000);
  o.glottis = parse_choice<GlottisModel>("--glottis", a.glottis, {{"beam", GlottisModel::beam}, {"triangular", GlottisModel::triangular}});
  o.posture = parse_choice<PostureMode>("--posture", a.posture, {{"static", PostureMode::static_equilibrium}, {"transient", PostureMode::transient}});
  o.duration_s = parse_number_in("--duration", a.duration, 1e-3, 60);
  o.analysis_s = parse_number_in("--analysis", a.analysis, 1e-3, 60);
  if (o.analysis_s > o.duration_s)
    throw InvalidInput("--analysis", format_value(o.analysis_s), "(0, --duration = " + format_value(o.duration_s) + "]");
  if (given(a.cmd, "--tract") && given(a.cmd, "--vowel")) throw InvalidInput("--tract", "give --vowel or --tract, not both");
  if (given(a.cmd, "--tract")) {
    o.vocal_tract = read_tract_csv(a.tract, "--tract");
  } else {
    try {
      o.vocal_tract = vowel_tract(a.vowel);
    } catch (const InvalidInput& e) {
      throw InvalidInput("--vowel", std::string(e.what()).substr(std::string("vowel: ").size()));
    }
  }
  try {
    (void)posture_parameter_set(a.set);
  } catch (const InvalidInput& e) {
    throw InvalidInput("--set", std::string(e.what()).substr(e.parameter().size() + 2));
  }
  CoupledSettings& c = o.coupled;
  c.set = a.set;
  {
    int unused_elements = 0;  // phonate's --elements has its own range
    a.setup.apply(c.set, given(a.cmd, "--set"), c.posture_overrides, c.beam, unused_elements, c.anterior, c.pattern);
  }
  c.posture.collision = parse_choice<bool>("--collision", a.collision, {{"on", true}, {"off", false}});
  c.posture.search = parse_choice<CollisionSearch>(
      "--collision-search", a.collision_search,
      {{"original", CollisionSearch::original}, {"closed-form", CollisionSearch::closed_form}});
  c.elements = parse_int_in("--elements", a.elements, 10, 2000);
  o.noise = parse_choice<bool>("--noise", a.noise, {{"on", true}, {"off", false}});
  o.seed = static_cast<std::uint64_t>(parse_number_in("--seed", a.seed, 0, 9007199254740992.0));
  if (std::floor(parse_number("--seed", a.seed)) != parse_number("--seed", a.seed))
    throw InvalidInput("--seed", "'" + a.seed + "'", "a whole number in [0, 2^53]");
  o.distance_m = parse_number_in("--distance", a.distance, 0, 100);
  o.reference_compatible = a.reference_compatible;
  for (const auto& [flag, path] : {std::pair{"-o", a.output}, {"--signals", a.signals}, {"--wav", a.wav}, {"--figure", a.figure}})
    if (std::string(flag) == "-o" || !path.empty()) check_output_file(flag, path);

  json settings{{"lca", o.activations.lca}, {"ia", o.activations.ia}, {"pca", o.activations.pca},
                {"ct", o.activations.ct}, {"ta", o.activations.ta}, {"lung_pressure_pa", o.lung_pressure_Pa},
                {"glottis", to_string(o.glottis)}, {"posture", to_string(o.posture)}, {"duration_s", o.duration_s},
                {"analysis_s", o.analysis_s}, {"vowel", given(a.cmd, "--tract") ? json(nullptr) : json(a.vowel)},
                {"tract", given(a.cmd, "--tract") ? json(a.tract) : json(nullptr)}, {"set", c.set},
                {"params", a.setup.params.empty() ? json(nullptr) : json(a.setup.params)},
                {"anterior", to_string(c.anterior)}, {"closure_threshold", c.pattern.closure_threshold_m},
                {"theta0", c.beam.theta0_rad}, {"foundation", c.beam.foundation_N_per_m2},
                {"posterior_spring", c.beam.K_p_N_m_per_rad}, {"beam_theory", to_string(c.beam.theory)},
                {"poisson", c.beam.poisson}, {"shear_correction", c.beam.shear_correction},
                {"noise", a.noise}, {"seed", o.seed}, {"collision", a.collision},
                {"collision_search", a.collision_search}, {"elements", c.elements}, {"distance_m", o.distance_m},
                {"reference_compatible", o.reference_compatible}, {"ramp_s", o.ramp_s},
                {"replay", a.replay.empty() ? json(nullptr) : json(a.replay)}, {"threshold", false},
                {"signals", a.signals.empty() ? json(nullptr) : json(a.signals)},
                {"wav", a.wav.empty() ? json(nullptr) : json(a.wav)},
                {"figure", a.figure.empty() ? json(nullptr) : json(a.figure)}, {"output", a.output}};
  json j;
  std::vector<std::string> warnings;
  if (a.threshold) {
    if (!a.replay.empty()) throw InvalidInput("--threshold", "cannot be combined with --replay");
    for (const char* ignored : {"--lung-pressure", "--duration", "--analysis", "--signals", "--wav", "--figure"})
      if (given(a.cmd, ignored)) warnings.push_back(std::string(ignored) + " has no effect with --threshold");
    o.analysis_s = std::min(o.analysis_s, o.duration_s);
    const ThresholdResult t = phonation_threshold(o);
    warnings.insert(warnings.end(), t.warnings.begin(), t.warnings.end());
    j["status"] = to_string(t.status);
    j["message"] = t.message;
    j["threshold_pressure_pa"] = opt(t.threshold_pressure_Pa);
    j["onset_f0_hz"] = opt(t.onset_f0_hz);
    j["bracket_pa"] = {t.bracket_low_Pa, t.bracket_high_Pa};
    j["trials"] = t.trials;
    settings["threshold"] = true;
    j["settings"] = settings;
    j["warnings"] = warnings;
    j["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    for (const auto& w : warnings) std::fprintf(stderr, "vfbeam phonate: warning: %s\n", w.c_str());
    write_output("-o", a.output, j.dump(2) + "\n");
    return t.status == PhonationStatus::converged ? 0 : 1;
  }
  PhonationResult r;
  if (!a.replay.empty()) {
    // The replay: no posture, noise off; the trace gives the duration.
    std::ifstream in(a.replay);
    if (!in) throw InvalidInput("--replay", "cannot read '" + a.replay + "'");
    const auto trace = read_replay_trace(in, a.replay, "--replay");
    ReplayOptions ro;
    ro.reference_compatible = o.reference_compatible;
    ro.vocal_tract = o.vocal_tract;
    r.signals = replay_phonation(trace, ro);
    r.parameters = trace.back().params;
    r.rest_glottis = triangular_rest_glottis(r.parameters);
    r.counters.samples = static_cast<long>(trace.size());
    const double seconds = static_cast<double>(trace.size()) / r.signals.fs_hz;
    if (o.analysis_s > seconds)
      throw InvalidInput("--analysis", format_value(o.analysis_s), "(0, the trace's " + format_value(seconds) + " s]");
    for (const char* ignored : {"--lca", "--ia", "--pca", "--ct", "--ta", "--lung-pressure", "--posture", "--duration", "--noise", "--seed", "--set"})
      if (given(a.cmd, ignored)) warnings.push_back(std::string(ignored) + " has no effect with --replay");
    bool finite = true;
    for (const auto& s : r.signals.samples) finite = finite && std::isfinite(s.U_g_m3s + s.state.x_u_m);
    r.status = finite ? PhonationStatus::converged : PhonationStatus::unstable;
    r.message = finite ? "the replay completed" : "the replay produced non-finite values";
    if (finite) {
      MeasureOptions mo;
      mo.analysis_s = o.analysis_s;
      mo.distance_m = o.distance_m;
      mo.lips_area_m2 = o.vocal_tract.area_m2.back();
      r.measures = phonation_measures(r.signals, mo);
      if (!r.measures.oscillates) warnings.push_back("the folds do not oscillate: the measures of a cycle are null");
    }
    settings["noise"] = "off";
    settings["glottis"] = "triangular";  // the trace's parameters are the TBCM's
    if (given(a.cmd, "--glottis") && o.glottis == GlottisModel::beam)
      warnings.push_back("--glottis beam has no effect with --replay: the trace drives the triangular model");
  } else {
    o.record_signals = !a.signals.empty() || !a.wav.empty() || !a.figure.empty();
    r = run_phonation(o);
    warnings.insert(warnings.end(), r.warnings.begin(), r.warnings.end());
  }
  j = r;  // the run's summary (phonation_json.hpp); the command's warnings and wall clock below
  j["posture"] = a.replay.empty() ? json(r.posture) : json(nullptr);
  j["settings"] = settings;
  j["warnings"] = warnings;
  j["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const auto& w : warnings) std::fprintf(stderr, "vfbeam phonate: warning: %s\n", w.c_str());
  if (r.status != PhonationStatus::converged) std::fprintf(stderr, "vfbeam phonate: %s\n", r.message.c_str());
  if (!r.signals.samples.empty()) {
    if (!a.signals.empty()) write_output("--signals", a.signals, signals_csv(r.signals, !a.replay.empty()));
    if (!a.wav.empty()) write_output("--wav", a.wav, wav_bytes(r.signals));
    if (!a.figure.empty()) write_output("--figure", a.figure, figure_svg(r, o.analysis_s));
  }
  write_output("-o", a.output, j.dump(2) + "\n");
  return r.status == PhonationStatus::converged ? 0 : 1;
}

}  // namespace

std::function<int()> add_phonate_command(CLI::App& app) {
  auto a = std::make_shared<PhonateArgs>();
  CLI::App* c = app.add_subcommand(
      "phonate", "Phonation: the triangular body-cover model driven by the posture of five muscle activations");
  add_value(c, "--lca", a->lca, "A", "lateral cricoarytenoid activation [-], in [0, 1]");
  add_value(c, "--ia", a->ia, "A", "interarytenoid activation [-], in [0, 1]");
  add_value(c, "--pca", a->pca, "A", "posterior cricoarytenoid activation [-], in [0, 1]");
  add_value(c, "--ct", a->ct, "A", "cricothyroid activation [-], in [0, 1]");
  add_value(c, "--ta", a->ta, "A", "thyroarytenoid activation [-], in [0, 1]");
  add_value(c, "--lung-pressure", a->lung_pressure, "PA", "lung pressure [Pa], in [0, 20000]; ramped in over 40 ms (a quarter sine)");
  add_value(c, "--glottis", a->glottis, "beam|triangular", "rest glottis: beam (the coupled beam's rest half-gap, rigidly translated; under --posture transient "
            "the beam is re-solved at every posture update) or triangular (the TBCM's straight edge)");
  add_value(c, "--posture", a->posture, "static|transient",
            "static (the prephonatory equilibrium, held) or transient (the reference protocol: from rest, updated every 5 samples)");
  add_value(c, "--duration", a->duration, "S", "simulated time [s], in [0.001, 60]");
  add_value(c, "--analysis", a->analysis, "S", "the analysed tail [s], in (0, --duration]");
  add_value(c, "--vowel", a->vowel, "NAME", "vocal tract: i, I, e, E, AE, V, A, O, o, U, u (Story 2008) or uniform (44 x 3 cm^2)");
  add_value(c, "--tract", a->tract, "FILE.csv",
            "own vocal tract: a CSV with a column area_m2 per section from the glottis (each section delays half a "
            "sample; an optional section_length_m enters the losses only)");
  add_value(c, "--set", a->set, "NAME", "posture parameter set: Alzamendi2020 | Titze2006 | Palaparthi2019");
  add_value(c, "--collision", a->collision, "on|off", "arytenoid (vocal-process) collision reaction of the posture model");
  add_value(c, "--collision-search", a->collision_search, "original|closed-form",
            "collision angle: the original capped gradient descent, or the converged closed form");
  add_value(c, "--elements", a->elements, "N", "beam glottis: elements of the coupled beam, in [10, 2000]");
  a->setup.add_to(c, false, false);
  add_value(c, "--noise", a->noise, "on|off", "aspiration noise");
  add_value(c, "--seed", a->seed, "N", "seed of the noise generator (xoshiro256** seeded by splitmix64), in [0, 2^53]");
  add_value(c, "--distance", a->distance, "M", "microphone distance for spl_db [m], in [0, 100]; 0: at the lips");
  c->add_flag("--reference-compatible", a->reference_compatible,
              "reproduce every detail of the reference implementation (docs/phonation.md section 17), its bugs included");
  c->add_flag("--threshold", a->threshold,
              "find the phonation threshold pressure instead: bisection between 50 and 3000 Pa to 1 Pa, each trial 0.3 s "
              "after the ramp, the oscillation test on its last 0.1 s");
  add_value(c, "--signals", a->signals, "FILE.csv", "write every sample's signals (t_s, areas, flows, pressures, positions, contact fractions)");
  add_value(c, "--wav", a->wav, "FILE.wav",
            "write the radiated pressure as 16-bit PCM at 44.1 kHz (50 Hz high-pass, 10 ms fades, peak 0.9)");
  add_value(c, "--figure", a->figure, "FILE.svg", "write the last cycles of area and flow, the flow spectrum (H1, H2) and the rest profile");
  add_value(c, "--replay", a->replay, "TRACE.csv",
            "drive the phonation step with a per-sample parameter trace (columns PL_sim,Lg,Tg,Tu,Tl,xi_01,xi_02,ku,kl,kc,"
            "kb,mu,ml,mb,a_PGO), no posture, noise off; --signals then adds vu_ms,vl_ms,vb_ms");
  add_value(c, "-o,--output", a->output, "FILE.json", "write the JSON result to FILE (whole or not at all) instead of stdout");
  a->cmd = c;
  return [a]() { return run(*a); };
}

}  // namespace vfbeam::cli
