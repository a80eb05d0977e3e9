#include "fit_command.hpp"

#include <cstddef>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "command_options.hpp"
#include "command_output.hpp"
#include "vfbeam/cli/activation_path.hpp"
#include "vfbeam/cli/boundaries_output.hpp"
#include "vfbeam/cli/fit_figure.hpp"
#include "vfbeam/cli/fit_input.hpp"
#include "vfbeam/cli/fit_profile.hpp"
#include "vfbeam/cli/input_file.hpp"
#include "vfbeam/cli/interrupt.hpp"
#include "vfbeam/cli/number_parse.hpp"
#include "vfbeam/cli/output_file.hpp"
#include "vfbeam/core/invalid_input.hpp"
#include "vfbeam/core/warnings.hpp"
#include "vfbeam/io/fit_summary.hpp"
#include "vfbeam/io/observation_json.hpp"
#include "vfbeam/solvers/inverse/glottis_fit.hpp"

namespace vfbeam::cli {

namespace {

/// The largest noise of an observed half-gap [m].
constexpr double kMaxObservationNoise_m = 1e-3;

struct FitArgs {
  std::string extent = to_string(ObservationExtent::partial);
  std::string observed, features, noise = format_value(GlottisObservation{}.noise_m), free = "lca,ia,pca,ct,ta", fixed,
              bounds, starts = std::to_string(FitOptions{}.starts), prior, threads = "0",
              max_iterations = std::to_string(FitOptions{}.max_iterations), output = "-", figure, profile,
              search = "reduced", accuracy;
  bool allow_unconverged = false;
  const CLI::App* cmd = nullptr;
};

int run_fit_command(const FitArgs& fa, const CoupledArgs& ca) {
  if (!given(fa.cmd, "--observed") && !given(fa.cmd, "--features"))
    throw InvalidInput("--observed", "is required (or --features): the observed points, a CSV with header x1,x2 [m]");
  const CoupledSettings settings = ca.settings();
  GlottisObservation obs;
  obs.noise_m = parse_length_in("--noise", fa.noise, 0.0, kMaxObservationNoise_m);
  if (!(obs.noise_m > 0.0))
    throw InvalidInput("--noise", fa.noise, "(0, " + format_value(kMaxObservationNoise_m) + "] m (the unit is metres: 20 um is 2e-5)");
  std::vector<std::string> input_warnings;
  if (given(fa.cmd, "--observed"))
    parse_observed_csv("--observed " + fa.observed, read_input_file("--observed", fa.observed), obs, &input_warnings);
  obs.extent = parse_choice<ObservationExtent>("--extent", fa.extent,
                                               {{"partial", ObservationExtent::partial}, {"whole", ObservationExtent::whole}});
  if (given(fa.cmd, "--features"))
    read_features_json("--features " + fa.features, read_input_file("--features", fa.features), obs);
  FitOptions o;
  const std::vector<Muscle> free = parse_muscle_list("--free", fa.free);
  o.parameters.free = {false, false, false, false, false};
  for (Muscle k : free) o.parameters.free[index_of(k)] = true;
  if (given(fa.cmd, "--fixed")) {
    o.parameters.fixed = parse_activation_list("--fixed", fa.fixed);
    for (const Muscle k : named_muscles(fa.fixed)) {
      if (o.parameters.free[index_of(k)])
        throw InvalidInput("--fixed", "sets " + std::string(to_string(k)) + ", which --free fits (a muscle is either free or fixed)");
    }
  }
  if (given(fa.cmd, "--bounds")) {
    parse_bounds("--bounds", fa.bounds, o.lower, o.upper);
    for (const Muscle k : kMuscles)
      if (!o.parameters.free[index_of(k)] && (o.lower[index_of(k)] != 0.0 || o.upper[index_of(k)] != 1.0))
        throw InvalidInput("--bounds", "bounds " + std::string(to_string(k)) + ", which --free does not fit");
  }
  if (given(fa.cmd, "--prior")) {
    parse_priors("--prior", fa.prior, o.parameters.priors);
    for (const Muscle k : kMuscles)
      if (o.parameters.priors[index_of(k)] && !o.parameters.free[index_of(k)])
        throw InvalidInput("--prior", "gives a prior for " + std::string(to_string(k)) + ", which --free does not fit");
  }
  o.starts = parse_int_in("--starts", fa.starts, 1, 10000);
  o.threads = parse_int_in("--threads", fa.threads, 0, 256);
  o.max_iterations = parse_int_in("--max-iterations", fa.max_iterations, 1, 10000);
  o.reduced_search = parse_choice<bool>("--search", fa.search, {{"reduced", true}, {"activations", false}});
  o.accuracy_m = parse_accuracy(fa.cmd, fa.accuracy);
  obs.validate(settings.beam.L0_m);
  o.validate();
  const std::vector<std::string> notes = joined(input_warnings, ca.ineffective("fit"));
  print_warnings("fit", input_warnings);
  check_output_file("-o", fa.output);
  if (!fa.figure.empty()) check_output_file("--figure", fa.figure);
  if (!fa.profile.empty()) check_output_file("--profile", fa.profile);
  for (const auto& [flag, path] : {std::pair<const char*, const std::string&>{"--figure", fa.figure}, {"--profile", fa.profile}})
    if (path == "-" && fa.output == "-")
      throw InvalidInput(flag, std::string("- would mix it with the JSON on standard output; give -o FILE.json for the JSON"));
  catch_interrupts();
  const FitResult r = run_fit(settings, obs, o, [](const Progress& p) {
    std::fprintf(stderr, "vfbeam fit: %s\n", p.message.c_str());
    return !interrupt_requested();
  });
  nlohmann::json j = fit_summary_json(settings, obs, o, r);
  j["warnings"] = notes;
  for (std::size_t i = 0; i < r.solutions.size() && i < 1; ++i) print_warnings("fit", r.solutions[i].warnings);
  const bool ok = r.status == SolverStatus::converged;
  if (r.status == SolverStatus::interrupted) {
    // Ctrl-C: the minima found so far (their intervals linearised), whatever --allow-unconverged says.
    if (!fa.figure.empty() && !r.solutions.empty()) write_output("--figure", fa.figure, fit_figure_svg(obs, r));
    if (!fa.profile.empty()) write_output("--profile", fa.profile, fit_profile_csv(r));
    emit(fa.output, j.dump(2) + "\n");
    std::fprintf(stderr, "vfbeam fit: interrupted (%s): the %zu minima found so far were written to %s\n", r.message.c_str(),
                 r.solutions.size(), fa.output == "-" ? "standard output" : fa.output.c_str());
    return kExitInterrupted;
  }
  if (!ok) {
    std::fprintf(stderr, "vfbeam fit: the fit did not converge: %s (%s)\n", to_string(r.status), r.message.c_str());
    if (!fa.allow_unconverged) {
      std::fprintf(stderr, "vfbeam fit: no output written; pass --allow-unconverged to write the best points reached\n");
      return kExitNotConverged;
    }
  }
  if (!fa.figure.empty()) write_output("--figure", fa.figure, fit_figure_svg(obs, r));
  if (!fa.profile.empty()) write_output("--profile", fa.profile, fit_profile_csv(r));
  emit(fa.output, j.dump(2) + "\n");
  return ok ? 0 : kExitNotConverged;
}

}  // namespace

std::function<int()> add_fit_command(CLI::App& app) {
  auto fit = std::make_shared<FitArgs>();
  auto fit_coupled = std::make_shared<CoupledArgs>();
  CLI::App* fit_cmd = app.add_subcommand(
      "fit", "The inverse problem: the muscle activations that explain an observed glottis, with their uncertainty");
  add_value(fit_cmd, "--observed", fit->observed, "FILE.csv",
            "observed points of the left fold's medial edge: a CSV with header x1,x2 [m] (x1 along the medial plane "
            "from the anterior commissure, x2 the half-gap), any number >= 2 and spacing, part of the fold allowed; "
            "- reads standard input");
  add_value(fit_cmd, "--features", fit->features, "FILE.json",
            "observed features instead of (or with) points: a JSON object with any of pattern (a name or "
            "{\"value\": name, \"sigma\": m}), posterior_gap, max_gap [m], gap_area [m^2], glottic_angle_deg [deg], each "
            "{\"value\": v, \"sigma\": s}");
  add_value(fit_cmd, "--noise", fit->noise, "SIGMA", "standard deviation of each observed x2 [m], in (0, " + format_value(kMaxObservationNoise_m) + "]");
  add_value(fit_cmd, "--free", fit->free, "MUSCLES", "the activations fitted, e.g. lca,ia,ta");
  add_value(fit_cmd, "--fixed", fit->fixed, "MUSCLE=VALUE,...", "values of the activations not fitted (omitted: 0)");
  add_value(fit_cmd, "--bounds", fit->bounds, "MUSCLE=LO:HI,...",
            "bounds of fitted activations, 0 <= LO < HI <= 1 (omitted: 0:1)");
  add_value(fit_cmd, "--starts", fit->starts, "N", "starting points spread over the bounds (Halton sequence), in [1, 10000]");
  add_value(fit_cmd, "--prior", fit->prior, "MUSCLE=MEAN:SIGMA,...",
            "Gaussian priors on fitted activations (MEAN in [0, 1], SIGMA in (0, 100])");
  add_value(fit_cmd, "--threads", fit->threads, "N", "threads running the starts, in [0, 256]; 0: one per hardware thread");
  add_value(fit_cmd, "--max-iterations", fit->max_iterations, "K", "Ceres iterations per start, in [1, 10000]");
  add_value(fit_cmd, "--search", fit->search, "reduced|activations",
            "the global search: reduced (in the drive (strain, theta_g, a_ta) on beam solves, where it applies: all "
            "five free, no priors, one-way coupling; else the next) or activations (multi-start in the free activations)");
  add_value(fit_cmd, "-o,--output", fit->output, "FILE.json", "write the JSON result to FILE (whole or not at all) instead of stdout");
  add_value(fit_cmd, "--figure", fit->figure, "FILE.svg",
            "write the observed points, the fitted shapes of the distinct minima and the best one's one-sigma band");
  add_value(fit_cmd, "--extent", fit->extent, "partial|whole",
            "what the observed points cover: partial (any part of the fold) or whole (from the anterior "
            "commissure to the vocal process, so that the fold's end is observed at the largest x1)");
  add_value(fit_cmd, "--profile", fit->profile, "FILE.csv",
            "write the fitted half-gap of every minimum with its one-sigma band: columns "
            "solution,x1_m,x2_m,band_lo_m,band_hi_m");
  add_value(fit_cmd, "--accuracy", fit->accuracy, "M",
            std::string(kAccuracyHelp) + " for every reported solution (fitted again on a finer mesh where needed; "
                                         "the JSON's elements, fit_runs, discretisation_error_m)");
  fit_cmd->add_flag("--allow-unconverged", fit->allow_unconverged,
                    "write the best points reached when no start converges (exit code stays 1)");
  fit_coupled->add_to(fit_cmd);
  fit->cmd = fit_cmd;
  return [fit, fit_coupled] { return run_fit_command(*fit, *fit_coupled); };
}

}  // namespace vfbeam::cli
