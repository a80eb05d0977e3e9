#include "voice_command.hpp"

#include "command_options.hpp"
#include "phonation_figures.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "vfbeam/cli/number_parse.hpp"
#include "vfbeam/cli/output_file.hpp"
#include "vfbeam/cli/output_folder.hpp"
#include "vfbeam/cli/svg_plot.hpp"
#include "vfbeam/cli/sweep_output.hpp"
#include "vfbeam/core/beam_parameters.hpp"
#include "vfbeam/core/invalid_input.hpp"
#include "vfbeam/solvers/phonation/phonation_run.hpp"
#include "vfbeam/io/phonation_summary.hpp"
#include "vfbeam/solvers/phonation/phonation_threshold.hpp"

namespace vfbeam::cli {

namespace {

using namespace vfbeam::phonation;

/// The four rest glottises of the study: the paper's maneuvers, with CT where the fold needs
/// it to be bowed (checked: `vfbeam shape` gives each pattern named).
struct VoiceCase {
  const char* id;
  const char* title;
  Activations a;
};
const std::vector<VoiceCase>& voice_cases() {
  static const std::vector<VoiceCase> cases{
      {"bowed", "bowed (LCA = IA = 1, CT = 0.3)", {1.0, 1.0, 0.0, 0.3, 0.0}},
      // CT 0.2 for phonation: without it neither glottis oscillates at 800 Pa (a steady leak of 0.5 l/s).
      {"posterior_opening", "posterior opening (LCA = IA = 0.45, PCA = 0.1, CT = 0.2, TA = 0.7)", {0.45, 0.45, 0.1, 0.2, 0.7}},
      {"hourglass", "hourglass (LCA = IA = 0.6, TA = 0.1)", {0.6, 0.6, 0.0, 0.0, 0.1}},
      {"complete", "complete closure (LCA = IA = 0.45, TA = 0.7)", {0.45, 0.45, 0.0, 0.0, 0.7}},
  };
  return cases;
}

struct VoiceArgs {
  std::string output = "voice-output", lung_pressure = "800", duration = "0.5", analysis = "0.2", noise = "on", seed = "1";
};

struct Outcome {
  PhonationResult run;
  ThresholdResult threshold;
};

std::string num(double v, const char* f = "%.6g") {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}
std::string num(const std::optional<double>& v, const char* f = "%.6g") { return v ? num(*v, f) : ""; }

/// The last `cycles` cycles of the flow of a run [ms, ml/s], starting at t = 0.
PlotSeries flow_series(const PhonationResult& r, const std::string& name, const char* color, bool dashed) {
  PlotSeries s{name, {}, {}, color, dashed};
  const auto& x = r.signals.samples;
  const double fs = r.signals.fs_hz;
  const double f0 = r.measures.f0_hz.value_or(100.0);
  const std::size_t n = std::min(x.size(), static_cast<std::size_t>(std::lround(3.0 / f0 * fs)));
  for (std::size_t k = x.size() - n; k < x.size(); ++k) {
    s.x.push_back(1e3 * static_cast<double>(k - (x.size() - n)) / fs);
    s.y.push_back(x[k].U_t_m3s * 1e6);
  }
  return s;
}

/// A sentence comparing one measure between the beam and the triangular glottis; `decibels`
/// states the change as a difference in dB rather than a percentage.
std::string compare(const char* what, const std::optional<double>& beam, const std::optional<double>& tri, double scale,
                    const char* unit, const char* fmt, bool decibels = false) {
  if (!beam && !tri) return "";
  const std::string u = *unit ? std::string(" ") + unit : std::string();
  if (!beam || !tri)
    return std::string("- ") + what + ": " +
           (beam ? num(*beam * scale, fmt) + u + " with the curved glottis, none with the straight one"
                 : "none with the curved glottis, " + num(*tri * scale, fmt) + u + " with the straight one") + ".\n";
  const double b = *beam * scale, t = *tri * scale;
  if (num(b, fmt) == num(t, fmt)) return std::string("- ") + what + ": the same with both, " + num(b, fmt) + u + ".\n";
  std::string s = std::string("- ") + what + ": the curved glottis " + (b > t ? "raises" : "lowers") + " it from " +
                  num(t, fmt) + " to " + num(b, fmt) + u;
  if (decibels)
    s += " (" + num(b - t, "%+.1f") + " dB)";
  else if (t != 0)
    s += " (" + num(100.0 * (b - t) / std::abs(t), "%+.0f") + " %)";
  return s + ".\n";
}

/// The threshold sentence: a pressure, or where the search found none.
std::string threshold_sentence(const ThresholdResult& b, const ThresholdResult& t) {
  auto say = [](const ThresholdResult& r) {
    return r.threshold_pressure_Pa ? num(*r.threshold_pressure_Pa, "%.0f") + " Pa" : "none found (" + r.message + ")";
  };
  if (b.threshold_pressure_Pa && t.threshold_pressure_Pa)
    return compare("phonation threshold pressure", b.threshold_pressure_Pa, t.threshold_pressure_Pa, 1, "Pa", "%.0f");
  return "- phonation threshold pressure: " + say(b) + " with the curved glottis, " + say(t) + " with the straight one.\n";
}

int run(const VoiceArgs& a) {
  const auto t0 = std::chrono::steady_clock::now();
  PhonationOptions base;
  base.lung_pressure_Pa = parse_number_in("--lung-pressure", a.lung_pressure, 0, 20000);
  base.duration_s = parse_number_in("--duration", a.duration, 0.05, 60);
  base.analysis_s = parse_number_in("--analysis", a.analysis, 0.01, 60);
  if (base.analysis_s > base.duration_s)
    throw InvalidInput("--analysis", format_value(base.analysis_s), "(0, --duration = " + format_value(base.duration_s) + "]");
  base.noise = parse_choice<bool>("--noise", a.noise, {{"on", true}, {"off", false}});
  base.seed = static_cast<std::uint64_t>(parse_number_in("--seed", a.seed, 0, 9007199254740992.0));
  check_output_folder("-o", a.output);

  std::map<std::string, std::string> files;
  std::string csv = "case,model,pattern,length_m,xi02_m,pgo_area_m2,status,oscillates,threshold_pressure_pa,onset_f0_hz";
  const nlohmann::json keys = phonation_measures_json(PhonationMeasures{});
  for (auto it = keys.begin(); it != keys.end(); ++it) csv += "," + it.key();
  csv += "\n";
  std::string md = "# What the curved rest glottis changes in the voice\n\n"
                   "Each rest glottis is phonated twice: with the coupled beam's curved rest half-gap (`beam`) and with "
                   "the triangular body-cover model's straight edge at the same fold length and vocal-process gap "
                   "(`triangular`), so that the difference is the curvature alone (docs/phonation.md). Lung pressure " +
                   num(base.lung_pressure_Pa) + " Pa, " + num(base.duration_s) + " s, measures on the last " +
                   num(base.analysis_s) + " s, noise " + a.noise + ".\n\n";
  std::vector<Plot> waves, spectra;
  nlohmann::json cases = nlohmann::json::array();
  int failed = 0;
  for (const VoiceCase& c : voice_cases()) {
    std::fprintf(stderr, "vfbeam voice: %s\n", c.title);
    std::map<std::string, Outcome> out;
    for (GlottisModel g : {GlottisModel::beam, GlottisModel::triangular}) {
      PhonationOptions o = base;
      o.activations = c.a;
      o.glottis = g;
      if (g == GlottisModel::triangular) o.fold_rest_length_m = BeamParameters{}.L0_m;  // choice 7
      Outcome& r = out[to_string(g)];
      r.run = run_phonation(o);
      r.threshold = phonation_threshold(o);
      if (r.run.status != PhonationStatus::converged) ++failed;
      const PhonationMeasures& m = r.run.measures;
      csv += std::string(c.id) + "," + to_string(g) + "," + to_string(r.run.rest_glottis.pattern) + "," +
             num(r.run.rest_glottis.length_m) + "," + num(r.run.rest_glottis.xi02_m) + "," +
             num(r.run.rest_glottis.pgo_area_m2) + "," + to_string(r.run.status) + "," + (m.oscillates ? "true" : "false") +
             "," + num(r.threshold.threshold_pressure_Pa) + "," + num(r.threshold.onset_f0_hz);
      const nlohmann::json mj = phonation_measures_json(m);
      for (auto it = mj.begin(); it != mj.end(); ++it) csv += "," + (it->is_number() ? num(it->get<double>()) : std::string());
      csv += "\n";
    }
    const PhonationResult& b = out["beam"].run;
    const PhonationResult& t = out["triangular"].run;
    const PhonationMeasures& mb = b.measures;
    const PhonationMeasures& mt = t.measures;
    md += "## " + std::string(c.title) + "\n\n";
    md += "The beam's rest glottis is " + std::string(to_string(b.rest_glottis.pattern)) + " (fold length " +
          num(b.rest_glottis.length_m * 1e3, "%.2f") + " mm, vocal-process half-gap " + num(b.rest_glottis.xi02_m * 1e3, "%.3f") +
          " mm, posterior opening " + num(b.rest_glottis.pgo_area_m2 * 1e6, "%.2f") + " mm²); the straight one at the same "
          "length and gap is " + to_string(t.rest_glottis.pattern) + ". ";
    md += std::string("With the curved glottis the folds ") + (mb.oscillates ? "oscillate" : "do not oscillate") +
          "; with the straight one they " + (mt.oscillates ? "oscillate" : "do not") + ".\n\n";
    md += compare("f0 [Hz]", mb.f0_hz, mt.f0_hz, 1, "Hz", "%.1f");
    md += compare("mean (DC) flow", mb.flow_mean_m3s, mt.flow_mean_m3s, 1e6, "ml/s", "%.1f");
    md += compare("smallest membranous area", mb.membranous_area_min_m2, mt.membranous_area_min_m2, 1e6, "mm²", "%.2f");
    md += compare("closed fraction", mb.closed_fraction, mt.closed_fraction, 1, "", "%.3f");
    md += compare("MFDR", mb.mfdr_m3s2, mt.mfdr_m3s2, 1e3, "l/s²", "%.0f");
    md += compare("H1−H2", mb.h1_h2_db, mt.h1_h2_db, 1, "dB", "%.1f", true);
    if (mb.oscillates && mt.oscillates)  // the level of a steady leak is that of its rounding noise
      md += compare("SPL at the lips", mb.spl_lips_db, mt.spl_lips_db, 1, "dB", "%.1f", true);
    md += compare("peak collision pressure", mb.collision_pressure_max_pa, mt.collision_pressure_max_pa, 1, "Pa", "%.0f");
    md += threshold_sentence(out["beam"].threshold, out["triangular"].threshold);
    md += "\n";
    if (!b.signals.samples.empty() && !t.signals.samples.empty()) {
      waves.push_back(Plot{std::string(c.title) + ": flow, last 3 cycles", "t [ms]", "U [ml/s]",
                           {flow_series(b, "beam", palette(0), false), flow_series(t, "triangular", palette(1), true)}, false, 640, 300});
      spectra.push_back(Plot{std::string(c.title) + ": flow spectrum", "f [Hz]", "level [dB re max]",
                             {flow_spectrum_series(b.signals, base.analysis_s, 3000, 10, "beam", palette(0), false),
                              flow_spectrum_series(t.signals, base.analysis_s, 3000, 10, "triangular", palette(1), true)}, false, 640, 300});
    }
    nlohmann::json cj{{"case", c.id}, {"title", c.title}};
    for (const auto& [model, o] : out)
      cj[model] = {{"status", to_string(o.run.status)},
                   {"oscillates", o.run.measures.oscillates},
                   {"pattern", to_string(o.run.rest_glottis.pattern)},
                   {"threshold_pressure_pa", o.threshold.threshold_pressure_Pa ? nlohmann::json(*o.threshold.threshold_pressure_Pa) : nlohmann::json(nullptr)},
                   {"measures", phonation_measures_json(o.run.measures)}};
    cases.push_back(cj);
  }
  md += "Measures are defined in docs/phonation.md §9; measures.csv holds every one for every run, "
        "waveforms.svg and spectra.svg the flows.\n";
  files["measures.csv"] = csv;
  files["summary.md"] = md;
  files["waveforms.svg"] = render_svg(Figure{waves});
  files["spectra.svg"] = render_svg(Figure{spectra});
  write_files(a.output, files, "vfbeam voice");
  nlohmann::json j;
  j["status"] = failed == 0 ? "finished" : "unfinished";
  j["directory"] = a.output;
  j["cases"] = cases;
  nlohmann::json names = nlohmann::json::array();
  for (const auto& [name, content] : files) names.push_back(name);
  j["files"] = names;
  j["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  write_output("-o", "-", j.dump(2) + "\n");
  return failed == 0 ? 0 : 1;
}

}  // namespace

std::function<int()> add_voice_command(CLI::App& app) {
  auto a = std::make_shared<VoiceArgs>();
  CLI::App* c = app.add_subcommand(
      "voice", "The voice of a bowed, a posterior-opening, an hourglass and a closed rest glottis, curved vs straight: "
               "measures, thresholds, figures, summary.md");
  add_value(c, "-o,--output", a->output, "DIR", "output folder");
  add_value(c, "--lung-pressure", a->lung_pressure, "PA", "lung pressure [Pa], in [0, 20000]");
  add_value(c, "--duration", a->duration, "S", "simulated time of each run [s], in [0.05, 60]");
  add_value(c, "--analysis", a->analysis, "S", "the analysed tail [s], in (0, --duration]");
  add_value(c, "--noise", a->noise, "on|off", "aspiration noise");
  add_value(c, "--seed", a->seed, "N", "seed of the noise generator, in [0, 2^53]");
  return [a]() { return run(*a); };
}

}  // namespace vfbeam::cli
