// vfbeam: the command-line front end. It only parses, calls and prints.
//
// Exit codes: 0 success; 1 a solve did not converge or could not give a result; 2 bad input
// or usage; 3 an output could not be written; 4 an internal error (a bug: please report it).
#include <algorithm>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <functional>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <CLI/CLI.hpp>

#include "vfbeam/cli/batch_output.hpp"
#include "vfbeam/solvers/beam_run.hpp"
#include "vfbeam/cli/field_flags.hpp"
#include "vfbeam/cli/input_file.hpp"
#include "vfbeam/cli/interrupt.hpp"
#include "vfbeam/cli/number_parse.hpp"
#include "vfbeam/cli/output_file.hpp"
#include "vfbeam/cli/output_folder.hpp"
#include "vfbeam/solvers/parameter_file.hpp"
#include "vfbeam/solvers/posture_run.hpp"
#include "vfbeam/solvers/result_table.hpp"
#include "vfbeam/solvers/shape_summary.hpp"
#include "vfbeam/solvers/fit_summary.hpp"
#include "vfbeam/cli/activation_path.hpp"
#include "vfbeam/cli/boundaries_output.hpp"
#include "vfbeam/cli/compare.hpp"
#include "vfbeam/cli/fit_figure.hpp"
#include "vfbeam/cli/fit_input.hpp"
#include "vfbeam/cli/fit_profile.hpp"
#include "commands/command_options.hpp"
#include "vfbeam/cli/paper.hpp"
#include "vfbeam/cli/sweep_output.hpp"
#include "vfbeam/core/warnings.hpp"
#include "vfbeam/core/errors.hpp"
#include "vfbeam/core/invalid_input.hpp"
#include "vfbeam/version.hpp"
#include "commands/phonate_command.hpp"
#include "commands/voice_command.hpp"

namespace {

using namespace vfbeam;
using namespace vfbeam::cli;

constexpr int kExitNotConverged = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitOutput = 3;
constexpr int kExitInternal = 4;
/// Standard output closed by its reader: quietly, with the status a shell shows for a process
/// ended by SIGPIPE (128 + 13).
constexpr int kExitStdoutClosed = 141;

/// The largest noise of an observed half-gap [m].
constexpr double kMaxObservationNoise_m = 1e-3;

/// Print each warning on stderr.
void print_warnings(const char* command, const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings) std::fprintf(stderr, "vfbeam %s: warning: %s\n", command, w.c_str());
}

/// Send text to -o FILE or, with "-", stdout.
void emit(const std::string& out_path, const std::string& text) { write_output("-o", out_path, text); }

/// --format json|csv.
bool is_json(const std::string& format) {
  return parse_choice<bool>("--format", format, {{"json", true}, {"csv", false}});
}

/// The five activation options, shared by posture and shape (omitted activations are 0).
struct ActivationArgs {
  std::string lca = "0", ia = "0", pca = "0", ct = "0", ta = "0";
  void add_to(CLI::App* cmd, const std::string& ta_note = "") {
    add_value(cmd, "--lca", lca, "A", "lateral cricoarytenoid activation [-], in [0, 1]");
    add_value(cmd, "--ia", ia, "A", "interarytenoid activation [-], in [0, 1]");
    add_value(cmd, "--pca", pca, "A", "posterior cricoarytenoid activation [-], in [0, 1]");
    add_value(cmd, "--ct", ct, "A", "cricothyroid activation [-], in [0, 1]");
    add_value(cmd, "--ta", ta, "A", "thyroarytenoid activation [-], in [0, 1]" + ta_note);
  }
  Activations parse() const {
    return {parse_number_in("--lca", lca, 0.0, 1.0), parse_number_in("--ia", ia, 0.0, 1.0),
            parse_number_in("--pca", pca, 0.0, 1.0), parse_number_in("--ct", ct, 0.0, 1.0),
            parse_number_in("--ta", ta, 0.0, 1.0)};
  }
};

/// The posture model options shared by posture, shape, sweep, batch and paper.
struct PostureModelArgs {
  std::string set = CoupledSettings{}.set, collision = PostureModelOptions{}.collision ? "on" : "off",
              search = PostureModelOptions{}.search == CollisionSearch::original ? "original" : "closed-form";
  void add_to(CLI::App* cmd) {
    add_value(cmd, "--set", set, "NAME", "posture parameter set: Alzamendi2020 | Titze2006 | Palaparthi2019");
    add_value(cmd, "--collision", collision, "on|off", "arytenoid (vocal-process) collision reaction");
    add_value(cmd, "--collision-search", search, "original|closed-form",
              "collision angle: the original capped gradient descent, or the converged closed form");
  }
  /// Options given that have no effect.
  std::vector<std::string> ineffective(const CLI::App* cmd) const {
    if (collision == "off" && given(cmd, "--collision-search"))
      return {"--collision-search has no effect with --collision off"};
    return {};
  }
  PostureModelOptions parse() const {
    posture_parameter_set(set);  // validates the name
    PostureModelOptions o;
    o.collision = parse_choice<bool>("--collision", collision, {{"on", true}, {"off", false}});
    o.search = parse_choice<CollisionSearch>("--collision-search", search,
                                             {{"original", CollisionSearch::original},
                                              {"closed-form", CollisionSearch::closed_form}});
    return o;
  }
};

struct PostureArgs {
  ActivationArgs activations;
  PostureModelArgs model;
  std::string method = to_string(PostureRunInput{}.method), format = "json", trajectory,
              trajectory_interval = format_value(kDefaultTrajectoryInterval_s), output = "-",
              fs = format_value(PostureRunInput{}.fs_hz), duration = format_value(PostureRunInput{}.duration_s), params;
  const CLI::App* cmd = nullptr;
};

int run_posture_command(const PostureArgs& a) {
  PostureRunInput in;
  in.activations = a.activations.parse();
  in.model = a.model.parse();
  in.set = a.model.set;
  if (!a.params.empty()) {
    const ParameterFile file = read_parameter_file(a.params);
    in.overrides = file.posture;
    in.set = posture_set_with_file(file, in.set, given(a.cmd, "--set"));
  }
  in.method = parse_choice<PostureMethod>("--method", a.method,
                                          {{"static", PostureMethod::static_solve},
                                           {"dynamic", PostureMethod::dynamic},
                                           {"fixed-step", PostureMethod::fixed_step}});
  in.fs_hz = parse_number_in("--fs", a.fs, 2000.0, 1e6);
  in.duration_s = parse_number_in("--duration", a.duration, 0.0, 100.0);
  const bool json = is_json(a.format);
  check_output_file("-o", a.output);
  if (given(a.cmd, "--trajectory")) {
    check_output_file("--trajectory", a.trajectory);  // refuses an empty name
    if (a.trajectory == "-" && a.output == "-")
      throw InvalidInput("--trajectory", "- would mix the time history with the summary on standard output; "
                                         "give -o FILE for the summary");
    if (in.method == PostureMethod::static_solve)
      throw InvalidInput("--trajectory", "needs --method dynamic or fixed-step (the static solve has no time history)");
    in.relaxation.trajectory_interval_s = parse_number_in("--trajectory-interval", a.trajectory_interval, 1e-5, 1.0);
  }
  std::vector<std::string> notes = a.model.ineffective(a.cmd);
  if (in.method != PostureMethod::fixed_step)
    for (const char* flag : {"--fs", "--duration"})
      if (given(a.cmd, flag)) notes.push_back(std::string(flag) + " has no effect without --method fixed-step");
  if (a.trajectory.empty() && given(a.cmd, "--trajectory-interval"))
    notes.push_back("--trajectory-interval has no effect without --trajectory");
  const PostureRunOutput out = run_posture(in);
  print_warnings("posture", joined(out.warnings, notes));
  const bool ok = succeeded(out.status);
  if (!ok)
    std::fprintf(stderr, "vfbeam posture: %s (%s); the result below is the last state\n",
                 to_string(out.status), out.message.c_str());
  std::string text;
  if (json) {
    text = posture_summary_json(in, out, notes).dump(2) + "\n";
  } else {
    text = "status,set,method," + posture_outputs_csv_header() + "\n" + to_string(out.status) + "," +
           in.set + "," + to_string(in.method) + "," + posture_outputs_csv_row(out.outputs) + "\n";
  }
  if (!a.trajectory.empty()) {
    write_output("--trajectory", a.trajectory, trajectory_table(out.trajectory).to_csv());
  }
  emit(a.output, text);
  return ok ? 0 : kExitNotConverged;
}

/// Print the result, or only a diagnosis when the solve did not converge (unless asked).
int report(const char* command, SolverStatus status, const std::string& message, bool allow_unconverged,
           const std::string& output, const std::function<std::string()>& text) {
  const bool ok = succeeded(status);
  if (!ok) {
    std::fprintf(stderr, "vfbeam %s: the solve did not converge: %s (%s)\n", command, to_string(status), message.c_str());
    if (!allow_unconverged) {
      std::fprintf(stderr, "vfbeam %s: no output written; pass --allow-unconverged to print the best iterate\n", command);
      return kExitNotConverged;
    }
  }
  emit(output, text());
  return ok ? 0 : kExitNotConverged;
}

struct BeamArgs {
  std::string strain, theta_g, a_ta, format = "json", output = "-", accuracy,
              max_newton = std::to_string(BeamSolverOptions{}.max_newton_iterations),
              tolerance = format_value(BeamSolverOptions{}.relative_residual_tol), set = CoupledSettings{}.set;
  BeamSetupArgs setup;
  bool allow_unconverged = false;
  const CLI::App* cmd = nullptr;
};

int run_beam_command(const BeamArgs& a) {
  BeamRunInput in;
  posture_parameter_set(a.set);  // validates the name, used or not
  std::string set = a.set;
  PostureOverrides overrides;
  a.setup.apply(set, given(a.cmd, "--set"), overrides, in.params, in.elements, in.anterior, in.pattern);
  in.load.strain = parse_number("--strain", a.strain);
  if (!(1.0 + in.load.strain > 0.0) || in.load.strain > 10.0)
    throw InvalidInput("--strain", a.strain, "(-1, 10] (1 + strain must be > 0)");
  in.load.theta_g_rad = parse_number_in("--theta-g", a.theta_g, -1.5, 1.5);
  in.load.a_ta = parse_number_in("--a-ta", a.a_ta, 0.0, 1.0);
  in.solver.max_newton_iterations = parse_int_in("--max-newton-iterations", a.max_newton, 1, 100000);
  in.solver.relative_residual_tol = parse_number_in("--tolerance", a.tolerance, 1e-16, 1e-2);
  if (given(a.cmd, "--accuracy")) {
    if (given(a.cmd, "--elements"))
      throw InvalidInput("--accuracy", "cannot be given with --elements: it chooses the mesh itself");
    in.accuracy_m = parse_length_in("--accuracy", a.accuracy, kMinAccuracy_m, kMaxAccuracy_m);
  }
  const bool json = is_json(a.format);
  check_output_file("-o", a.output);
  std::vector<std::string> notes;
  if (given(a.cmd, "--set") && a.setup.theta0 != "posture")
    notes.push_back("--set has no effect without --theta0 posture (the beam alone has no posture)");
  const BeamRunOutput out = run_beam(in);
  print_warnings("beam", joined(out.solution.warnings, notes));
  return report("beam", out.result.status, out.result.message, a.allow_unconverged, a.output, [&] {
    return json ? beam_summary_json(in, out, notes).dump(2) + "\n" : beam_profile_csv(out);
  });
}

/// Options shared by shape, sweep and paper.
struct CoupledArgs {
  PostureModelArgs posture;
  BeamSetupArgs beam;
  std::string coupling = to_string(CoupledSettings{}.coupling);
  const CLI::App* cmd = nullptr;
  void add_to(CLI::App* c, bool for_compare = false) {
    posture.add_to(c);
    beam.add_to(c, for_compare);
    if (!for_compare)
      add_value(c, "--coupling", coupling, "one-way|two-way",
                "one-way (the paper: posture -> beam) or two-way (the fold's posterior reaction also acts on the "
                "arytenoid; posture and beam solved together, from the one-way solution)");
    cmd = c;
  }
  /// Options given that have no effect; printed on stderr.
  std::vector<std::string> ineffective(const char* command) const {
    std::vector<std::string> notes = posture.ineffective(cmd);
    print_warnings(command, notes);
    return notes;
  }
  CoupledSettings settings() const {
    CoupledSettings c;
    c.posture = posture.parse();
    c.set = posture.set;
    beam.apply(c.set, given(cmd, "--set"), c.posture_overrides, c.beam, c.elements, c.anterior, c.pattern);
    c.coupling = parse_choice<Coupling>("--coupling", coupling, {{"one-way", Coupling::one_way}, {"two-way", Coupling::two_way}});
    return c;
  }
};

int run_shape_command(const ActivationArgs& aa, const CoupledArgs& ca, const std::string& format,
                      const std::string& output, bool allow_unconverged, const std::string& accuracy) {
  const Activations a = aa.parse();
  CoupledSettings settings = ca.settings();
  const bool json = is_json(format);
  double accuracy_m = 0;
  if (!accuracy.empty()) {
    if (given(ca.cmd, "--elements"))
      throw InvalidInput("--accuracy", "cannot be given with --elements: it chooses the mesh itself");
    accuracy_m = parse_length_in("--accuracy", accuracy, kMinAccuracy_m, kMaxAccuracy_m);
  }
  check_output_file("-o", output);
  const std::vector<std::string> notes = ca.ineffective("shape");
  CoupledSolution s = solve_with_accuracy(settings, a, accuracy_m, settings.elements);
  if (s.posture.status == SolverStatus::sliding_equilibrium)
    std::fprintf(stderr, "vfbeam shape: note: %s\n", s.posture.message.c_str());
  print_warnings("shape", s.warnings());
  return report("shape", s.status, s.message, allow_unconverged, output, [&] {
    return json ? shape_summary_json(settings, a, s, notes).dump(2) + "\n" : beam_profile_csv(s.shape);
  });
}

struct SweepArgs {
  std::string start, end, at, max_step = format_value(SweepOptions{}.max_step),
              max_points = std::to_string(SweepOptions{}.engine.max_points), output = "sweep-output";
  bool figures = false;
};

int run_sweep_command(const SweepArgs& sa, const CoupledArgs& ca) {
  SweepOptions o;
  o.path.start = parse_activation_list("--start", sa.start);
  o.path.end = parse_activation_list("--end", sa.end);
  o.at = parse_lambda_list("--at", sa.at);
  o.max_step = parse_number_in("--max-step", sa.max_step, 1e-6, 1.0);
  o.engine.max_points = parse_int_in("--max-points", sa.max_points, 1, 100000000);
  const CoupledSettings settings = ca.settings();
  const std::vector<std::string> notes = ca.ineffective("sweep");
  check_output_folder("-o", sa.output);  // before the branch is traced, not after
  catch_interrupts();
  int last_pct = -1;
  const SweepResult r = run_sweep(settings, o, [&](double l) {
    const int pct = static_cast<int>(100 * l);
    if (pct / 10 != last_pct / 10) {
      std::fprintf(stderr, "vfbeam sweep: lambda = %.3f\n", l);
      last_pct = pct;
    }
    return !interrupt_requested();
  });
  // The branch traced so far is kept when the point limit or Ctrl-C ended it.
  const bool partial = r.status == continuation::Status::max_points || r.status == continuation::Status::stopped_by_callback;
  if (r.status != continuation::Status::finished && !partial) {
    std::fprintf(stderr, "vfbeam sweep: the branch was not traced to lambda = 1: %s (%s); nothing written\n",
                 continuation::to_string(r.status), r.message.c_str());
    return kExitNotConverged;
  }
  const auto files = sweep_files(o, r, sa.figures);
  write_files(sa.output, files, "vfbeam sweep");
  print_warnings("sweep", r.warnings);
  nlohmann::json summary = sweep_summary_json(o, r, files, sa.output, notes);
  summary["coupling"] = to_string(settings.coupling);
  emit("-", summary.dump(2) + "\n");
  if (!partial) return 0;
  const double reached = r.points.empty() ? 0.0 : r.points.back().lambda;
  if (r.status == continuation::Status::max_points) {
    std::fprintf(stderr, "vfbeam sweep: the branch reached the point limit (--max-points %d) at lambda = %.6g; the %zu points "
                 "traced so far were written to %s\n", o.engine.max_points, reached, r.points.size(), sa.output.c_str());
    return kExitNotConverged;
  }
  std::fprintf(stderr, "vfbeam sweep: interrupted at lambda = %.6g; the %zu points traced so far were written to %s\n",
               reached, r.points.size(), sa.output.c_str());
  return kExitInterrupted;
}

struct BatchArgs {
  std::string input, grid, output = "-", threads = std::to_string(BatchOptions{}.threads), map;
};


int run_batch_command(const BatchArgs& ba, const CoupledArgs& ca) {
  if (ba.input.empty() == ba.grid.empty())
    throw InvalidInput("--input/--grid", "give exactly one of --input FILE.csv and --grid SPEC");
  std::vector<std::string> input_warnings;
  const std::vector<Activations> rows = ba.grid.empty()
                                            ? parse_activation_table(ba.input == "-" ? "stdin" : ba.input,
                                                                     read_input_file("--input", ba.input), &input_warnings)
                                            : parse_activation_grid("--grid", ba.grid);
  print_warnings("batch", input_warnings);
  BatchOptions o;
  o.threads = parse_int_in("--threads", ba.threads, 0, 1024);
  const CoupledSettings settings = ca.settings();
  ca.ineffective("batch");
  std::optional<MapAxes> axes;
  const bool map = given(ca.cmd, "--map");
  // Before the solves, not after.
  check_output_file("-o", ba.output);
  if (map) {
    check_output_file("--map", ba.map);  // refuses an empty name
    if (ba.map == "-" && ba.output == "-")
      throw InvalidInput("--map", "- would mix the map with the CSV on standard output; give -o FILE.csv for the CSV");
    axes = pattern_map_axes("--map", rows);
  }
  int last_tenth = 0;
  o.progress = [&](std::size_t done, std::size_t total) {
    const int tenth = static_cast<int>(10 * done / total);
    if (total >= 100 && tenth > last_tenth) {
      std::fprintf(stderr, "vfbeam batch: %zu of %zu rows\n", done, total);
      last_tenth = tenth;
    }
    return !interrupt_requested();
  };
  catch_interrupts();
  const BatchResult r = solve_batch(settings, rows, o);
  if (axes) write_output("--map", ba.map, pattern_map_svg(r, *axes, settings.set));
  emit(ba.output, batch_csv(r));
  const std::size_t failed = r.rows.size() - r.succeeded;
  if (ba.output != "-") {
    nlohmann::json summary = batch_summary_json(r, ba.output);
    summary["coupling"] = to_string(settings.coupling);
    emit("-", summary.dump(2) + "\n");
  }
  if (r.interrupted) {
    const auto unsolved = static_cast<std::size_t>(std::count_if(
        r.rows.begin(), r.rows.end(), [](const BatchRow& row) { return row.status == SolverStatus::interrupted; }));
    std::fprintf(stderr, "vfbeam batch: interrupted: the %zu rows solved were written to %s, the other %zu with status "
                 "interrupted\n", r.rows.size() - unsolved, ba.output == "-" ? "standard output" : ba.output.c_str(),
                 unsolved);
    return kExitInterrupted;
  }
  if (failed > 0) {
    std::fprintf(stderr, "vfbeam batch: %zu of %zu rows did not converge (see their status column)\n", failed,
                 r.rows.size());
    return kExitNotConverged;
  }
  return 0;
}

int run_paper_command(const std::string& dir, const CoupledArgs& ca) {
  const CoupledSettings settings = ca.settings();
  ca.ineffective("paper");
  check_output_folder("-o", dir);
  const PaperResult r = run_paper(settings, [](const std::string& line) { std::fprintf(stderr, "vfbeam paper: %s\n", line.c_str()); });
  write_files(dir, r.files, "vfbeam paper");
  const std::vector<Maneuver> maneuvers = paper_maneuvers();
  for (std::size_t k = 0; k < r.sweeps.size() && k < maneuvers.size(); ++k)
    for (const std::string& w : r.sweeps[k].warnings) print_warnings("paper", {maneuvers[k].id + ": " + w});
  // The summary table on stdout.
  emit("-", r.files.at("summary.md"));
  std::fprintf(stderr, "vfbeam paper: %zu files written to %s\n", r.files.size(), dir.c_str());
  return r.all_converged ? 0 : kExitNotConverged;
}

int run_compare_command(const std::string& dir, const CoupledArgs& ca) {
  const CoupledSettings base = ca.settings();
  ca.ineffective("compare");
  // The flag's or the parameter file's value, else the documented default.
  const double k_f = given(ca.cmd, "--foundation") || base.beam.foundation_N_per_m2 != 0.0 ? base.beam.foundation_N_per_m2
                                                                                         : kCompareFoundation_N_per_m2;
  const double K_p = given(ca.cmd, "--posterior-spring") || base.beam.K_p_N_m_per_rad != 0.0 ? base.beam.K_p_N_m_per_rad
                                                                                            : kComparePosteriorSpring_N_m_per_rad;
  if (!(k_f > 0.0)) throw InvalidInput("--foundation", format_value(k_f), "(0, " + format_value(kMaxFoundation_N_per_m2) + "] (compare needs a foundation to compare)");
  if (!(K_p > 0.0)) throw InvalidInput("--posterior-spring", format_value(K_p), "(0, " + format_value(kMaxPosteriorSpring_N_m_per_rad) + "] (compare needs a spring to compare)");
  check_output_folder("-o", dir);
  catch_interrupts();
  const CompareResult r = run_compare(
      base, k_f, K_p, [](const std::string& line) { std::fprintf(stderr, "vfbeam compare: %s\n", line.c_str()); },
      [] { return interrupt_requested(); });
  write_files(dir, r.files, "vfbeam compare");
  nlohmann::json j;
  j["status"] = r.unfinished.empty() ? "finished" : "unfinished";
  j["directory"] = dir;
  j["seconds"] = r.seconds;
  j["unfinished"] = r.unfinished;
  nlohmann::json models = nlohmann::json::array();
  for (std::size_t i = 0; i < r.models.size(); ++i) {
    const ModelVariant& m = r.models[i];
    nlohmann::json claims = nlohmann::json::object();
    for (const ClaimCheck& c : r.claims[i]) claims[c.claim] = c.holds;
    nlohmann::json ct = nlohmann::json::object();
    if (r.ct[i].traced)
      ct = {{"direction", r.ct[i].direction}, {"theta_g_ct0", r.ct[i].theta_g0_rad}, {"theta_g_ct1", r.ct[i].theta_g1_rad},
            {"pattern_ct1", to_string(r.ct[i].pattern1)}, {"curvature_ct1", to_string(r.ct[i].curvature1)}};
    models.push_back({{"id", m.id},
                      {"title", m.title},
                      {"theory", to_string(m.settings.beam.theory)},
                      {"foundation", m.settings.beam.foundation_N_per_m2},
                      {"posterior_spring", m.settings.beam.K_p_N_m_per_rad},
                      {"coupling", to_string(m.settings.coupling)},
                      {"claims", claims},
                      {"ct_alone", ct}});
  }
  j["models"] = models;
  nlohmann::json names = nlohmann::json::array();
  for (const auto& [name, content] : r.files) names.push_back(name);
  j["files"] = names;
  emit("-", j.dump(2) + "\n");
  std::fprintf(stderr, "vfbeam compare: %zu files written to %s\n", r.files.size(), dir.c_str());
  if (r.interrupted) {
    std::fprintf(stderr, "vfbeam compare: interrupted: the branches traced so far were written, %zu sweeps are unfinished\n",
                 r.unfinished.size());
    return kExitInterrupted;
  }
  return r.unfinished.empty() ? 0 : kExitNotConverged;
}

struct BoundariesArgs {
  std::string x = "lca,ia", y = "ta", x_range = "0:1", y_range = "0:1", fixed,
              resolution = format_value(BoundaryOptions{}.resolution), coarse = std::to_string(BoundaryOptions{}.coarse),
              output = "boundaries-output";
};

int run_boundaries_command(const BoundariesArgs& ba, const CoupledArgs& ca) {
  BoundaryOptions o;
  o.x_muscles = parse_muscle_list("--x", ba.x);
  o.y_muscles = parse_muscle_list("--y", ba.y);
  for (int a : o.x_muscles)
    for (int b : o.y_muscles)
      if (a == b) throw InvalidInput("--y", "names " + std::string(muscle_key(b)) + ", which --x names too");
  std::tie(o.x_min, o.x_max) = parse_range("--x-range", ba.x_range);
  std::tie(o.y_min, o.y_max) = parse_range("--y-range", ba.y_range);
  if (!ba.fixed.empty()) {
    o.fixed = parse_activation_list("--fixed", ba.fixed);
    for (const int k : named_muscles(ba.fixed)) {
      for (int a : o.x_muscles) if (a == k) throw InvalidInput("--fixed", "sets " + std::string(muscle_key(k)) + ", which is on --x");
      for (int a : o.y_muscles) if (a == k) throw InvalidInput("--fixed", "sets " + std::string(muscle_key(k)) + ", which is on --y");
    }
  }
  o.resolution = parse_number_in("--resolution", ba.resolution, 1e-4, 0.5);
  o.coarse = parse_int_in("--coarse", ba.coarse, 3, 201);
  const CoupledSettings settings = ca.settings();
  ca.ineffective("boundaries");
  check_output_folder("-o", ba.output);
  catch_interrupts();
  const BoundaryResult r = trace_boundaries(settings, o, [](const std::string& line) {
    std::fprintf(stderr, "vfbeam boundaries: %s\n", line.c_str());
    return !interrupt_requested();
  });
  std::map<std::string, std::string> files;
  files["boundaries.csv"] = boundaries_csv(r);
  files["map.svg"] = boundaries_map_svg(r, o, settings.set);
  write_files(ba.output, files, "vfbeam boundaries");
  nlohmann::json j = boundaries_summary_json(r, o);
  j["directory"] = ba.output;
  j["files"] = {"boundaries.csv", "map.svg"};
  j["coupling"] = to_string(settings.coupling);
  emit("-", j.dump(2) + "\n");
  if (r.status == SolverStatus::interrupted) {
    std::fprintf(stderr, "vfbeam boundaries: interrupted: the %zu curves traced so far were written to %s\n", r.curves.size(),
                 ba.output.c_str());
    return kExitInterrupted;
  }
  return 0;
}

struct FitArgs {
  std::string extent = to_string(ObservationExtent::partial);
  std::string observed, features, noise = format_value(GlottisObservation{}.noise_m), free = "lca,ia,pca,ct,ta", fixed,
              bounds, starts = std::to_string(FitOptions{}.starts), prior, threads = "0",
              max_iterations = std::to_string(FitOptions{}.max_iterations), output = "-", figure, profile,
              search = "reduced";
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
  const std::vector<int> free = parse_muscle_list("--free", fa.free);
  o.parameters.free = {false, false, false, false, false};
  for (int k : free) o.parameters.free[static_cast<std::size_t>(k)] = true;
  if (given(fa.cmd, "--fixed")) {
    o.parameters.fixed = parse_activation_list("--fixed", fa.fixed);
    for (const int k : named_muscles(fa.fixed)) {
      if (o.parameters.free[static_cast<std::size_t>(k)])
        throw InvalidInput("--fixed", "sets " + std::string(muscle_key(k)) + ", which --free fits (a muscle is either free or fixed)");
    }
  }
  if (given(fa.cmd, "--bounds")) {
    parse_bounds("--bounds", fa.bounds, o.lower, o.upper);
    for (int k = 0; k < 5; ++k)
      if (!o.parameters.free[static_cast<std::size_t>(k)] && (o.lower[static_cast<std::size_t>(k)] != 0.0 || o.upper[static_cast<std::size_t>(k)] != 1.0))
        throw InvalidInput("--bounds", "bounds " + std::string(muscle_key(k)) + ", which --free does not fit");
  }
  if (given(fa.cmd, "--prior")) {
    parse_priors("--prior", fa.prior, o.parameters.priors);
    for (int k = 0; k < 5; ++k)
      if (o.parameters.priors[static_cast<std::size_t>(k)] && !o.parameters.free[static_cast<std::size_t>(k)])
        throw InvalidInput("--prior", "gives a prior for " + std::string(muscle_key(k)) + ", which --free does not fit");
  }
  o.starts = parse_int_in("--starts", fa.starts, 1, 10000);
  o.threads = parse_int_in("--threads", fa.threads, 0, 256);
  o.max_iterations = parse_int_in("--max-iterations", fa.max_iterations, 1, 10000);
  o.reduced_search = parse_choice<bool>("--search", fa.search, {{"reduced", true}, {"activations", false}});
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
  const FitResult r = fit_activations(settings, obs, o, [](const std::string& line) {
    std::fprintf(stderr, "vfbeam fit: %s\n", line.c_str());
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

/// The subcommand called `name`, or null.
const CLI::App* find_command(const CLI::App& app, const std::string& name) {
  for (const CLI::App* c : app.get_subcommands({}))
    if (c->get_name() == name) return c;
  return nullptr;
}

}  // namespace

int main(int argc, char** argv) {
  // A file-size limit must fail the write (and leave the old file), not kill the process.
  std::signal(SIGXFSZ, SIG_IGN);
  // A reader that goes away must fail the write (EPIPE), not kill: exit 3 for a named FIFO,
  // and quietly 141 for standard output (`| head`).
  std::signal(SIGPIPE, SIG_IGN);
  CLI::App app{"vfbeam: prephonatory glottal shapes from a composite vocal-fold beam model.\n"
               "Exit codes: 0 success, 1 a solve did not converge, 2 bad input, 3 an output could not be "
               "written, 4 internal error.",
               "vfbeam"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("vfbeam ") + version_string);

  BeamArgs beam;
  CLI::App* beam_cmd = app.add_subcommand("beam", "Solve the contact beam for given strain, glottal angle and TA activation");
  add_value(beam_cmd, "--strain", beam.strain, "E", "nominal strain eps_bar [-], in (-1, 10]")->required();
  add_value(beam_cmd, "--theta-g", beam.theta_g, "RAD", "glottal half-angle theta_G [rad], in [-1.5, 1.5]")->required();
  add_value(beam_cmd, "--a-ta", beam.a_ta, "A", "TA activation in the TA layer's law [-], in [0, 1]")->required();
  beam.setup.add_to(beam_cmd);
  add_value(beam_cmd, "--format", beam.format, "json|csv", "a JSON summary, or the CSV profile (one row per node)");
  add_value(beam_cmd, "-o,--output", beam.output, "FILE", "write the result to FILE (whole or not at all) instead of stdout");
  add_value(beam_cmd, "--max-newton-iterations", beam.max_newton, "K", "Newton iteration cap, in [1, 100000]");
  add_value(beam_cmd, "--tolerance", beam.tolerance, "T", "relative residual tolerance [-], in [1e-16, 1e-2]");
  add_value(beam_cmd, "--accuracy", beam.accuracy, "M",
            "choose the mesh from 100 elements up so that the discretisation error's estimate is at most M [m], "
            "in [1e-9, 1e-4] (not with --elements)");
  beam_cmd->add_flag("--allow-unconverged", beam.allow_unconverged, "print the best iterate when the solve does not converge (exit code stays 1)");
  add_value(beam_cmd, "--set", beam.set, "NAME", "posture parameter set whose rest angle --theta0 posture uses");
  beam.cmd = beam_cmd;

  PostureArgs posture;
  CLI::App* posture_cmd = app.add_subcommand("posture", "Posture model: five muscle activations to strain and glottal angle");
  posture.activations.add_to(posture_cmd);
  posture.model.add_to(posture_cmd);
  add_value(posture_cmd, "--method", posture.method, "static|dynamic|fixed-step",
            "static (Newton on the equilibrium), dynamic (odeint relaxation) or fixed-step (the original explicit scheme)");
  add_value(posture_cmd, "--fs", posture.fs, "HZ", "fixed-step: sampling rate [Hz], in [2000, 1e6]");
  add_value(posture_cmd, "--duration", posture.duration, "S", "fixed-step: simulated time [s], in [0, 100]");
  add_value(posture_cmd, "--format", posture.format, "json|csv", "a JSON summary, or a CSV header and one row");
  add_value(posture_cmd, "--trajectory", posture.trajectory, "FILE.csv",
            "with --method dynamic or fixed-step: write the time history to FILE.csv");
  add_value(posture_cmd, "--trajectory-interval", posture.trajectory_interval, "S",
            "sampling interval of --trajectory [s], in [1e-5, 1]");
  add_value(posture_cmd, "-o,--output", posture.output, "FILE", "write the result to FILE (whole or not at all) instead of stdout");
  add_params_option(posture_cmd, posture.params);
  posture.cmd = posture_cmd;

  ActivationArgs shape_activations;
  CoupledArgs shape_coupled;
  std::string shape_format = "json", shape_output = "-";
  bool shape_allow = false;
  std::string shape_accuracy;
  CLI::App* shape_cmd = app.add_subcommand("shape", "Coupled model: muscle activations to the glottal shape");
  shape_activations.add_to(shape_cmd, ", shared by the beam");
  shape_coupled.add_to(shape_cmd);
  add_value(shape_cmd, "--format", shape_format, "json|csv", "a JSON summary, or the beam's CSV profile");
  add_value(shape_cmd, "-o,--output", shape_output, "FILE", "write the result to FILE (whole or not at all) instead of stdout");
  add_value(shape_cmd, "--accuracy", shape_accuracy, "M",
            "choose the mesh from --elements' default up so that the discretisation error's estimate is at most M [m], "
            "in [1e-9, 1e-4] (not with --elements)");
  shape_cmd->add_flag("--allow-unconverged", shape_allow, "print the best iterate when a solve does not converge (exit code stays 1)");

  SweepArgs sweep;
  CoupledArgs sweep_coupled;
  CLI::App* sweep_cmd = app.add_subcommand("sweep", "Trace glottal shapes by continuation along a straight activation path");
  add_value(sweep_cmd, "--start", sweep.start, "LIST", "start activations, e.g. lca=0,ia=0 (values in [0, 1]; omitted muscles are 0)")->required();
  add_value(sweep_cmd, "--end", sweep.end, "LIST", "end activations, e.g. lca=1,ia=1 (values in [0, 1]; omitted muscles are 0)")->required();
  add_value(sweep_cmd, "--at", sweep.at, "LAMBDAS", "lambda values in [0, 1] with an exact point and a profile file, e.g. 0,0.5,1");
  add_value(sweep_cmd, "--max-step", sweep.max_step, "H", "largest arclength step [-], in [1e-6, 1]");
  add_value(sweep_cmd, "--max-points", sweep.max_points, "N",
            "largest number of branch points, in [1, 100000000]; reaching it writes the branch traced so far with "
            "status max_points (exit code 1)");
  add_value(sweep_cmd, "-o,--output", sweep.output, "DIR", "output folder");
  sweep_cmd->add_flag("--figures", sweep.figures, "also write shapes.svg (glottal shapes at the --at values, or at lambda = 0 and 1) and moments.svg (induced moments along lambda)");
  sweep_coupled.add_to(sweep_cmd);

  BatchArgs batch;
  CoupledArgs batch_coupled;
  CLI::App* batch_cmd = app.add_subcommand("batch", "Coupled point solves for many muscle combinations (a CSV table or a grid), one CSV row each");
  add_value(batch_cmd, "-i,--input", batch.input, "FILE.csv", "CSV file (- for standard input) with a header row naming columns among lca, ia, pca, ct, ta (or a_lca, ...)");
  add_value(batch_cmd, "--grid", batch.grid, "SPEC", "full-factorial grid, e.g. lca=0:1:11,ia=0:1:11,ta=0.3 (start:end:count or a value in [0, 1]; omitted muscles are 0)");
  add_value(batch_cmd, "--threads", batch.threads, "N", "worker threads, in [0, 1024]; 0: one per hardware thread");
  add_value(batch_cmd, "-o,--output", batch.output, "FILE.csv", "write the CSV to FILE (whole or not at all) and a JSON summary to stdout");
  add_value(batch_cmd, "--map", batch.map, "FILE.svg", "with a 2-D grid: write an SVG map of the glottal pattern over its two activations to FILE");
  batch_coupled.add_to(batch_cmd);

  std::string paper_dir = "paper-output";
  CoupledArgs paper_coupled;
  CLI::App* paper_cmd = app.add_subcommand("paper", "Reproduce the paper's Section 4: figures, data and summary.md");
  add_value(paper_cmd, "-o,--output", paper_dir, "DIR", "output folder");
  paper_coupled.add_to(paper_cmd);

  std::string compare_dir = "compare-output";
  CoupledArgs compare_coupled;
  CLI::App* compare_cmd = app.add_subcommand(
      "compare", "The paper's maneuvers and CT alone under the paper's model and each refinement: claims, figures, summary.md");
  add_value(compare_cmd, "-o,--output", compare_dir, "DIR", "output folder");
  compare_coupled.add_to(compare_cmd, /*for_compare=*/true);

  BoundariesArgs boundaries;
  CoupledArgs boundaries_coupled;
  CLI::App* boundaries_cmd = app.add_subcommand(
      "boundaries", "Trace the boundaries between glottal patterns in a plane of two activations by continuation");
  add_value(boundaries_cmd, "--x", boundaries.x, "MUSCLES", "muscles tied to the x axis, e.g. lca,ia (a_lca = a_ia = x)");
  add_value(boundaries_cmd, "--y", boundaries.y, "MUSCLES", "muscles tied to the y axis");
  add_value(boundaries_cmd, "--x-range", boundaries.x_range, "A:B", "x from A to B, 0 <= A < B <= 1");
  add_value(boundaries_cmd, "--y-range", boundaries.y_range, "A:B", "y from A to B, 0 <= A < B <= 1");
  add_value(boundaries_cmd, "--fixed", boundaries.fixed, "MUSCLE=VALUE,...",
            "activations of the muscles on neither axis (omitted: 0)");
  add_value(boundaries_cmd, "--resolution", boundaries.resolution, "H",
            "largest step along a curve, in activation, in [1e-4, 0.5]");
  add_value(boundaries_cmd, "--coarse", boundaries.coarse, "N",
            "points per axis of the coarse grid of point solves that finds the boundaries, in [3, 201]");
  add_value(boundaries_cmd, "-o,--output", boundaries.output, "DIR", "output folder (boundaries.csv, map.svg)");
  boundaries_coupled.add_to(boundaries_cmd);

  FitArgs fit;
  CoupledArgs fit_coupled;
  CLI::App* fit_cmd = app.add_subcommand(
      "fit", "The inverse problem: the muscle activations that explain an observed glottis, with their uncertainty");
  add_value(fit_cmd, "--observed", fit.observed, "FILE.csv",
            "observed points of the left fold's medial edge: a CSV with header x1,x2 [m] (x1 along the medial plane "
            "from the anterior commissure, x2 the half-gap), any number >= 2 and spacing, part of the fold allowed; "
            "- reads standard input");
  add_value(fit_cmd, "--features", fit.features, "FILE.json",
            "observed features instead of (or with) points: a JSON object with any of pattern (a name or "
            "{\"value\": name, \"sigma\": m}), posterior_gap, max_gap [m], gap_area [m^2], glottic_angle_deg [deg], each "
            "{\"value\": v, \"sigma\": s}");
  add_value(fit_cmd, "--noise", fit.noise, "SIGMA", "standard deviation of each observed x2 [m], in (0, " + format_value(kMaxObservationNoise_m) + "]");
  add_value(fit_cmd, "--free", fit.free, "MUSCLES", "the activations fitted, e.g. lca,ia,ta");
  add_value(fit_cmd, "--fixed", fit.fixed, "MUSCLE=VALUE,...", "values of the activations not fitted (omitted: 0)");
  add_value(fit_cmd, "--bounds", fit.bounds, "MUSCLE=LO:HI,...",
            "bounds of fitted activations, 0 <= LO < HI <= 1 (omitted: 0:1)");
  add_value(fit_cmd, "--starts", fit.starts, "N", "starting points spread over the bounds (Halton sequence), in [1, 10000]");
  add_value(fit_cmd, "--prior", fit.prior, "MUSCLE=MEAN:SIGMA,...",
            "Gaussian priors on fitted activations (MEAN in [0, 1], SIGMA in (0, 100])");
  add_value(fit_cmd, "--threads", fit.threads, "N", "threads running the starts, in [0, 256]; 0: one per hardware thread");
  add_value(fit_cmd, "--max-iterations", fit.max_iterations, "K", "Ceres iterations per start, in [1, 10000]");
  add_value(fit_cmd, "--search", fit.search, "reduced|activations",
            "the global search: reduced (in the drive (strain, theta_g, a_ta) on beam solves, where it applies: all "
            "five free, no priors, one-way coupling; else the next) or activations (multi-start in the free activations)");
  add_value(fit_cmd, "-o,--output", fit.output, "FILE.json", "write the JSON result to FILE (whole or not at all) instead of stdout");
  add_value(fit_cmd, "--figure", fit.figure, "FILE.svg",
            "write the observed points, the fitted shapes of the distinct minima and the best one's one-sigma band");
  add_value(fit_cmd, "--extent", fit.extent, "partial|whole",
            "what the observed points cover: partial (any part of the fold) or whole (from the anterior "
            "commissure to the vocal process, so that the fold's end is observed at the largest x1)");
  add_value(fit_cmd, "--profile", fit.profile, "FILE.csv",
            "write the fitted half-gap of every minimum with its one-sigma band: columns "
            "solution,x1_m,x2_m,band_lo_m,band_hi_m");
  fit_cmd->add_flag("--allow-unconverged", fit.allow_unconverged,
                    "write the best points reached when no start converges (exit code stays 1)");
  fit_coupled.add_to(fit_cmd);
  fit.cmd = fit_cmd;

  std::string params_out = "-", params_set = CoupledSettings{}.set;
  CLI::App* params_cmd = app.add_subcommand("params", "Print the full default parameter file (JSON): the paper's beam and a posture set");
  add_value(params_cmd, "-o,--output", params_out, "FILE", "write to FILE instead of stdout");
  add_value(params_cmd, "--set", params_set, "NAME", "the posture parameter set to print: Alzamendi2020 | Titze2006 | Palaparthi2019");

  const auto run_phonate_command = add_phonate_command(app);
  const auto run_voice_command = add_voice_command(app);

  CLI::App* help_cmd = app.add_subcommand("help", "Print this help, or a command's: vfbeam help COMMAND");
  std::string help_topic;
  help_cmd->add_option("command", help_topic, "the command to describe")->type_name("COMMAND");

  // An unknown command is named (CLI11 would only say that a subcommand is required).
  if (argc > 1 && argv[1][0] != '-' && !find_command(app, argv[1])) {
    std::string names;
    for (const CLI::App* c : app.get_subcommands({})) names += (names.empty() ? "" : ", ") + c->get_name();
    std::fprintf(stderr, "vfbeam: error: unknown command '%s'; the commands are %s (vfbeam help lists them)\n",
                 argv[1], names.c_str());
    return kExitBadInput;
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    const std::vector<CLI::App*> selected = app.get_subcommands();
    const std::string command = selected.empty() ? std::string() : " " + selected.front()->get_name();
    std::fprintf(stderr, "vfbeam: error: %s (vfbeam help%s lists the options)\n", e.what(), command.c_str());
    return kExitBadInput;
  }

  try {
    if (*help_cmd) {
      if (help_topic.empty()) {
        std::fputs(app.get_formatter()->make_help(&app, "vfbeam", CLI::AppFormatMode::Normal).c_str(), stdout);
        return 0;
      }
      const CLI::App* topic = find_command(app, help_topic);
      if (!topic) throw InvalidInput("help", "unknown command '" + help_topic + "'");
      std::fputs(app.get_formatter()->make_help(topic, "vfbeam " + help_topic, CLI::AppFormatMode::Normal).c_str(),
                 stdout);
      return 0;
    }
    if (*beam_cmd) return run_beam_command(beam);
    if (*posture_cmd) return run_posture_command(posture);
    if (*shape_cmd)
      return run_shape_command(shape_activations, shape_coupled, shape_format, shape_output, shape_allow, shape_accuracy);
    if (*sweep_cmd) return run_sweep_command(sweep, sweep_coupled);
    if (*batch_cmd) return run_batch_command(batch, batch_coupled);
    if (*paper_cmd) return run_paper_command(paper_dir, paper_coupled);
    if (*compare_cmd) return run_compare_command(compare_dir, compare_coupled);
    if (*boundaries_cmd) return run_boundaries_command(boundaries, boundaries_coupled);
    if (*fit_cmd) return run_fit_command(fit, fit_coupled);
    if (app.got_subcommand("phonate")) return run_phonate_command();
    if (app.got_subcommand("voice")) return run_voice_command();
    if (*params_cmd) {
      check_output_file("-o", params_out);
      const std::string text = to_json(BeamParameters{}, params_set).dump(2) + "\n";
      emit(params_out, text);
      return 0;
    }
  } catch (const InvalidInput& e) {
    const std::vector<CLI::App*> selected = app.get_subcommands();
    const std::string command = selected.empty() ? std::string() : selected.front()->get_name();
    std::fprintf(stderr, "vfbeam: error: %s\n", message_with_flag(command, e).c_str());
    return kExitBadInput;
  } catch (const StandardOutputClosed&) {
    return kExitStdoutClosed;  // `| head`: the reader has what it wanted
  } catch (const OutputFailure& e) {
    std::fprintf(stderr, "vfbeam: error: %s\n", e.what());
    return kExitOutput;
  } catch (const SolverFailure& e) {
    std::fprintf(stderr, "vfbeam: error: %s\n", e.what());
    return kExitNotConverged;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vfbeam: internal error: %s (please report it)\n", e.what());
    return kExitInternal;
  } catch (...) {
    std::fprintf(stderr, "vfbeam: internal error: an unknown exception (please report it)\n");
    return kExitInternal;
  }
  return kExitBadInput;
}
