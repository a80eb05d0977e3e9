// vfbeam: the command-line front end. It only parses, calls and prints.
//
// Exit codes: 0 success; 1 a solve did not converge; 2 bad input or usage; 3 output error.
#include <csignal>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "vfbeam/cli/beam_run.hpp"
#include "vfbeam/cli/number_parse.hpp"
#include "vfbeam/cli/output_file.hpp"
#include "vfbeam/cli/parameter_file.hpp"
#include "vfbeam/cli/posture_run.hpp"
#include "vfbeam/cli/activation_path.hpp"
#include "vfbeam/cli/paper.hpp"
#include "vfbeam/cli/sweep_output.hpp"
#include "vfbeam/core/invalid_input.hpp"

namespace {

using namespace vfbeam;
using namespace vfbeam::cli;

constexpr int kExitNotConverged = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitOutput = 3;

/// Send text to -o FILE (atomically) or stdout.
void emit(const std::string& out_path, const std::string& text) {
  if (out_path.empty()) {
    std::fwrite(text.data(), 1, text.size(), stdout);
    std::fflush(stdout);
  } else {
    write_file_atomically(out_path, text);
  }
}

struct BeamArgs {
  std::string strain, theta_g, a_ta, elements = "100", anterior = "full",
      closure_threshold = "1e-4", params, format = "json", output, max_newton = "60",
      tolerance = "1e-9";
  std::string theta0, set = "Alzamendi2020";
  bool allow_unconverged = false;
};

/// --theta0 VALUE|posture: a number [rad], or the rest half-angle of the posture set.
double parse_theta0(const std::string& text, const std::string& set) {
  if (text == "posture") return posture_rest_theta_g(set);
  return parse_number_in("--theta0", text, -1.5, 1.5);
}

struct PostureArgs {
  std::string lca = "0", ia = "0", pca = "0", ct = "0", ta = "0", set = "Alzamendi2020",
              method = "static", collision = "on", search = "original", format = "json",
              trajectory, trajectory_interval = "0.001", output, fs = "8820", duration = "2";
};

PostureRunInput posture_input(const PostureArgs& a) {
  PostureRunInput in;
  in.activations.lca = parse_number_in("--lca", a.lca, 0.0, 1.0);
  in.activations.ia = parse_number_in("--ia", a.ia, 0.0, 1.0);
  in.activations.pca = parse_number_in("--pca", a.pca, 0.0, 1.0);
  in.activations.ct = parse_number_in("--ct", a.ct, 0.0, 1.0);
  in.activations.ta = parse_number_in("--ta", a.ta, 0.0, 1.0);
  posture_parameter_set(a.set);  // validates the name
  in.set = a.set;
  if (a.method == "static") in.method = PostureMethod::static_solve;
  else if (a.method == "dynamic") in.method = PostureMethod::dynamic;
  else if (a.method == "fixed-step") in.method = PostureMethod::fixed_step;
  else throw InvalidInput("--method", "'" + a.method + "'", "{static, dynamic, fixed-step}");
  in.fs_hz = parse_number_in("--fs", a.fs, 2000.0, 1e6);
  in.duration_s = parse_number_in("--duration", a.duration, 0.0, 100.0);
  if (a.collision == "on") in.model.collision = true;
  else if (a.collision == "off") in.model.collision = false;
  else throw InvalidInput("--collision", "'" + a.collision + "'", "{on, off}");
  if (a.search == "original") in.model.search = CollisionSearch::original;
  else if (a.search == "closed-form") in.model.search = CollisionSearch::closed_form;
  else throw InvalidInput("--collision-search", "'" + a.search + "'", "{original, closed-form}");
  return in;
}

int run_posture_command(const PostureArgs& a) {
  PostureRunInput in = posture_input(a);
  if (a.format != "json" && a.format != "csv")
    throw InvalidInput("--format", "'" + a.format + "'", "{json, csv}");
  if (!a.trajectory.empty()) {
    if (in.method == PostureMethod::static_solve)
      throw InvalidInput("--trajectory", "needs --method dynamic or fixed-step (the static solve has no time history)");
    in.relaxation.trajectory_interval_s = parse_number_in("--trajectory-interval", a.trajectory_interval, 1e-5, 1.0);
  }
  const PostureRunOutput out = run_posture(in);
  const bool ok = succeeded(out.status);
  if (!ok)
    std::fprintf(stderr, "vfbeam posture: %s (%s); the result below is the last state\n",
                 to_string(out.status), out.message.c_str());
  std::string text;
  if (a.format == "json") {
    text = posture_summary_json(in, out).dump(2) + "\n";
  } else {
    text = "status,set,method," + posture_outputs_csv_header() + "\n" + to_string(out.status) + "," +
           in.set + "," + to_string(in.method) + "," + posture_outputs_csv_row(out.outputs) + "\n";
  }
  if (!a.trajectory.empty()) {
    std::string csv = "t," + posture_outputs_csv_header() + "\n";
    for (const auto& p : out.trajectory) csv += format_double(p.t_s) + "," + posture_outputs_csv_row(p.outputs) + "\n";
    write_file_atomically(a.trajectory, csv);
  }
  emit(a.output, text);
  return ok ? 0 : kExitNotConverged;
}

int run_beam_command(const BeamArgs& a) {
  BeamRunInput in;
  if (!a.params.empty()) in.params = load_parameter_file(a.params).beam;
  in.load.strain = parse_number("--strain", a.strain);
  if (!(1.0 + in.load.strain > 0.0))
    throw InvalidInput("--strain", a.strain, "(-1, 10] (1 + strain must be > 0)");
  in.load.strain = parse_number_in("--strain", a.strain, -1.0, 10.0);
  in.load.theta_g_rad = parse_number_in("--theta-g", a.theta_g, -1.5, 1.5);
  in.load.a_ta = parse_number_in("--a-ta", a.a_ta, 0.0, 1.0);
  in.elements = parse_int_in("--elements", a.elements, 1, 1000000);
  if (a.anterior == "full") in.anterior = AnteriorCondition::full;
  else if (a.anterior == "simplified") in.anterior = AnteriorCondition::simplified;
  else throw InvalidInput("--anterior", "'" + a.anterior + "'", "{full, simplified}");
  in.pattern.closure_threshold_m = parse_number_in("--closure-threshold", a.closure_threshold, 0.0, 1.0);
  if (!a.theta0.empty()) in.params.theta0_rad = parse_theta0(a.theta0, a.set);
  in.solver.max_newton_iterations = parse_int_in("--max-newton-iterations", a.max_newton, 1, 100000);
  in.solver.relative_residual_tol = parse_number_in("--tolerance", a.tolerance, 1e-16, 1e-2);
  if (a.format != "json" && a.format != "csv")
    throw InvalidInput("--format", "'" + a.format + "'", "{json, csv}");

  const BeamRunOutput out = run_beam(in);
  const bool ok = succeeded(out.result.status);
  if (!ok) {
    std::fprintf(stderr, "vfbeam beam: the solve did not converge: %s (%s)\n",
                 to_string(out.result.status), out.result.message.c_str());
    if (!a.allow_unconverged) {
      std::fprintf(stderr, "vfbeam beam: no output written; pass --allow-unconverged to print the best iterate\n");
      return kExitNotConverged;
    }
  }
  const std::string text = a.format == "json" ? beam_summary_json(in, out).dump(2) + "\n"
                                              : beam_profile_csv(out);
  emit(a.output, text);
  return ok ? 0 : kExitNotConverged;
}

/// Options shared by shape, sweep and paper: the posture set and collision, the beam mesh,
/// conditions, parameters and θ0.
struct CoupledArgs {
  std::string set = "Alzamendi2020", collision = "on", search = "original", elements = "100", anterior = "full",
              closure_threshold = "1e-4", params, theta0;
  void add_to(CLI::App* cmd) {
    cmd->add_option("--set", set, "posture parameter set: Alzamendi2020 | Titze2006 | Palaparthi2019");
    cmd->add_option("--collision", collision, "arytenoid collision: on | off (default on)");
    cmd->add_option("--collision-search", search, "collision angle: original | closed-form (default original)");
    cmd->add_option("--elements", elements, "beam elements (default 100)");
    cmd->add_option("--anterior", anterior, "anterior moment condition: full | simplified (default full)");
    cmd->add_option("--closure-threshold", closure_threshold, "closure threshold delta [m] (default 1e-4)");
    cmd->add_option("--params", params, "JSON parameter file (see `vfbeam params`)");
    cmd->add_option("--theta0", theta0, "beam rest half-angle [rad] or 'posture' (default 0.2540, the paper's)");
  }
  CoupledSettings settings() const {
    CoupledSettings c;
    posture_parameter_set(set);
    c.set = set;
    if (collision == "on") c.posture.collision = true;
    else if (collision == "off") c.posture.collision = false;
    else throw InvalidInput("--collision", "'" + collision + "'", "{on, off}");
    if (search == "original") c.posture.search = CollisionSearch::original;
    else if (search == "closed-form") c.posture.search = CollisionSearch::closed_form;
    else throw InvalidInput("--collision-search", "'" + search + "'", "{original, closed-form}");
    c.elements = parse_int_in("--elements", elements, 1, 1000000);
    if (anterior == "full") c.anterior = AnteriorCondition::full;
    else if (anterior == "simplified") c.anterior = AnteriorCondition::simplified;
    else throw InvalidInput("--anterior", "'" + anterior + "'", "{full, simplified}");
    c.pattern.closure_threshold_m = parse_number_in("--closure-threshold", closure_threshold, 0.0, 1.0);
    if (!params.empty()) c.beam = load_parameter_file(params).beam;
    if (!theta0.empty()) c.beam.theta0_rad = parse_theta0(theta0, set);
    return c;
  }
};

Activations activations_from(const PostureArgs& a) {
  return {parse_number_in("--lca", a.lca, 0.0, 1.0), parse_number_in("--ia", a.ia, 0.0, 1.0),
          parse_number_in("--pca", a.pca, 0.0, 1.0), parse_number_in("--ct", a.ct, 0.0, 1.0),
          parse_number_in("--ta", a.ta, 0.0, 1.0)};
}

int run_shape_command(const PostureArgs& pa, const CoupledArgs& ca, const std::string& format, const std::string& output,
                      bool allow_unconverged) {
  const Activations a = activations_from(pa);
  const CoupledSettings settings = ca.settings();
  if (format != "json" && format != "csv") throw InvalidInput("--format", "'" + format + "'", "{json, csv}");
  CoupledModel model(settings);
  const CoupledSolution s = model.solve(a);
  const bool ok = succeeded(s.status);
  if (!ok) {
    std::fprintf(stderr, "vfbeam shape: the solve did not converge: %s (%s)\n", to_string(s.status), s.message.c_str());
    if (!allow_unconverged) {
      std::fprintf(stderr, "vfbeam shape: no output written; pass --allow-unconverged to print the best iterate\n");
      return kExitNotConverged;
    }
  }
  if (s.posture.status == SolverStatus::sliding_equilibrium)
    std::fprintf(stderr, "vfbeam shape: note: %s\n", s.posture.message.c_str());
  const std::string text = format == "json" ? shape_json(settings, a, s).dump(2) + "\n" : beam_profile_csv(s.shape);
  emit(output, text);
  return ok ? 0 : kExitNotConverged;
}

struct SweepArgs {
  std::string start, end, at, max_step = "0.05", output = "sweep-output";
};

int run_sweep_command(const SweepArgs& sa, const CoupledArgs& ca) {
  SweepOptions o;
  o.path.start = parse_activation_list("--start", sa.start);
  o.path.end = parse_activation_list("--end", sa.end);
  o.at = parse_lambda_list("--at", sa.at);
  o.max_step = parse_number_in("--max-step", sa.max_step, 1e-6, 1.0);
  const CoupledSettings settings = ca.settings();
  int last_pct = -1;
  const SweepResult r = run_sweep(settings, o, [&](double l) {
    const int pct = static_cast<int>(100 * l);
    if (pct / 10 != last_pct / 10) {
      std::fprintf(stderr, "vfbeam sweep: lambda = %.3f\n", l);
      last_pct = pct;
    }
  });
  if (r.status != continuation::Status::finished) {
    std::fprintf(stderr, "vfbeam sweep: the branch was not traced to lambda = 1: %s (%s); nothing written\n",
                 continuation::to_string(r.status), r.message.c_str());
    return kExitNotConverged;
  }
  const auto files = sweep_files(o, r);
  write_files(sa.output, files);
  emit("", sweep_summary_json(o, r, files, sa.output).dump(2) + "\n");
  return 0;
}

int run_paper_command(const std::string& dir, const CoupledArgs& ca) {
  const CoupledSettings settings = ca.settings();
  const PaperResult r = run_paper(settings, [](const std::string& line) { std::fprintf(stderr, "vfbeam paper: %s\n", line.c_str()); });
  write_files(dir, r.files);
  // The summary table on stdout.
  const std::string& md = r.files.at("summary.md");
  std::fwrite(md.data(), 1, md.size(), stdout);
  std::fprintf(stderr, "vfbeam paper: %zu files written to %s\n", r.files.size(), dir.c_str());
  return r.all_converged ? 0 : kExitNotConverged;
}

}  // namespace

int main(int argc, char** argv) {
  // A file-size limit must fail the write (and leave the old file), not kill the process.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"vfbeam: prephonatory glottal shapes from a composite vocal-fold beam model"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "vfbeam 0.1.0");

  BeamArgs beam;
  CLI::App* beam_cmd = app.add_subcommand("beam", "Solve the contact beam for given strain, glottal angle and TA activation");
  beam_cmd->add_option("--strain", beam.strain, "nominal strain eps_bar [-], 1 + eps_bar > 0")->required();
  beam_cmd->add_option("--theta-g", beam.theta_g, "glottal half-angle theta_G [rad]")->required();
  beam_cmd->add_option("--a-ta", beam.a_ta, "TA activation in [0, 1]")->required();
  beam_cmd->add_option("--elements", beam.elements, "number of cubic Hermite elements (default 100)");
  beam_cmd->add_option("--anterior", beam.anterior, "anterior moment condition: full | simplified (default full)");
  beam_cmd->add_option("--closure-threshold", beam.closure_threshold, "closure threshold delta [m] (default 1e-4)");
  beam_cmd->add_option("--params", beam.params, "JSON parameter file (see `vfbeam params`)");
  beam_cmd->add_option("--format", beam.format, "json | csv (default json)");
  beam_cmd->add_option("-o,--output", beam.output, "write the result to FILE (whole or not at all)");
  beam_cmd->add_option("--max-newton-iterations", beam.max_newton, "Newton iteration cap (default 60)");
  beam_cmd->add_option("--tolerance", beam.tolerance, "relative residual tolerance (default 1e-9)");
  beam_cmd->add_flag("--allow-unconverged", beam.allow_unconverged, "print the best iterate when the solve does not converge (exit code stays 1)");

  beam_cmd->add_option("--theta0", beam.theta0, "rest half-angle theta0 [rad], or 'posture' for the rest angle of --set (default: the parameter file's, 0.2540)");
  beam_cmd->add_option("--set", beam.set, "posture parameter set for --theta0 posture (default Alzamendi2020)");

  PostureArgs posture;
  CLI::App* posture_cmd = app.add_subcommand("posture", "Posture model: five muscle activations to strain and glottal angle");
  posture_cmd->add_option("--lca", posture.lca, "LCA activation in [0, 1] (default 0)");
  posture_cmd->add_option("--ia", posture.ia, "IA activation in [0, 1] (default 0)");
  posture_cmd->add_option("--pca", posture.pca, "PCA activation in [0, 1] (default 0)");
  posture_cmd->add_option("--ct", posture.ct, "CT activation in [0, 1] (default 0)");
  posture_cmd->add_option("--ta", posture.ta, "TA activation in [0, 1] (default 0)");
  posture_cmd->add_option("--set", posture.set, "parameter set: Alzamendi2020 | Titze2006 | Palaparthi2019");
  posture_cmd->add_option("--method", posture.method, "static (Newton on the equilibrium) | dynamic (odeint relaxation) | fixed-step (the original explicit scheme)");
  posture_cmd->add_option("--fs", posture.fs, "fixed-step: sampling rate [Hz], >= 2000 (default 8820, the original drivers')");
  posture_cmd->add_option("--duration", posture.duration, "fixed-step: simulated time [s] (default 2)");
  posture_cmd->add_option("--collision", posture.collision, "arytenoid collision: on | off (default on)");
  posture_cmd->add_option("--collision-search", posture.search, "collision angle: original (capped gradient descent) | closed-form");
  posture_cmd->add_option("--format", posture.format, "json | csv (default json)");
  posture_cmd->add_option("--trajectory", posture.trajectory, "with --method dynamic: write the time history to FILE.csv");
  posture_cmd->add_option("--trajectory-interval", posture.trajectory_interval, "sampling interval of --trajectory [s] (default 0.001)");
  posture_cmd->add_option("-o,--output", posture.output, "write the result to FILE (whole or not at all)");

  PostureArgs shape_posture;
  CoupledArgs shape_coupled;
  std::string shape_format = "json", shape_output;
  bool shape_allow = false;
  CLI::App* shape_cmd = app.add_subcommand("shape", "Coupled model: muscle activations to the glottal shape");
  shape_cmd->add_option("--lca", shape_posture.lca, "LCA activation in [0, 1] (default 0)");
  shape_cmd->add_option("--ia", shape_posture.ia, "IA activation in [0, 1] (default 0)");
  shape_cmd->add_option("--pca", shape_posture.pca, "PCA activation in [0, 1] (default 0)");
  shape_cmd->add_option("--ct", shape_posture.ct, "CT activation in [0, 1] (default 0)");
  shape_cmd->add_option("--ta", shape_posture.ta, "TA activation in [0, 1] (default 0), shared by the beam");
  shape_coupled.add_to(shape_cmd);
  shape_cmd->add_option("--format", shape_format, "json | csv (the beam profile) (default json)");
  shape_cmd->add_option("-o,--output", shape_output, "write the result to FILE (whole or not at all)");
  shape_cmd->add_flag("--allow-unconverged", shape_allow, "print the best iterate when a solve does not converge");

  SweepArgs sweep;
  CoupledArgs sweep_coupled;
  CLI::App* sweep_cmd = app.add_subcommand("sweep", "Trace glottal shapes by continuation along a straight activation path");
  sweep_cmd->add_option("--start", sweep.start, "start activations, e.g. lca=0,ia=0 (omitted muscles are 0)")->required();
  sweep_cmd->add_option("--end", sweep.end, "end activations, e.g. lca=1,ia=1 (omitted muscles are 0)")->required();
  sweep_cmd->add_option("--at", sweep.at, "lambda values in [0, 1] with an exact point and a profile file, e.g. 0,0.5,1");
  sweep_cmd->add_option("--max-step", sweep.max_step, "largest arclength step (default 0.05)");
  sweep_cmd->add_option("-o,--output", sweep.output, "output folder (default sweep-output)");
  sweep_coupled.add_to(sweep_cmd);

  std::string paper_dir = "paper-output";
  CoupledArgs paper_coupled;
  CLI::App* paper_cmd = app.add_subcommand("paper", "Reproduce the paper's Section 4: figures, data and summary.md");
  paper_cmd->add_option("-o,--output", paper_dir, "output folder (default paper-output)");
  paper_coupled.add_to(paper_cmd);

  std::string params_out;
  CLI::App* params_cmd = app.add_subcommand("params", "Print the full default parameter file (JSON)");
  params_cmd->add_option("-o,--output", params_out, "write to FILE instead of stdout");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitBadInput;
  }

  try {
    if (*beam_cmd) return run_beam_command(beam);
    if (*posture_cmd) return run_posture_command(posture);
    if (*shape_cmd) return run_shape_command(shape_posture, shape_coupled, shape_format, shape_output, shape_allow);
    if (*sweep_cmd) return run_sweep_command(sweep, sweep_coupled);
    if (*paper_cmd) return run_paper_command(paper_dir, paper_coupled);
    if (*params_cmd) {
      emit(params_out, to_json(ParameterFile{}).dump(2) + "\n");
      return 0;
    }
  } catch (const InvalidInput& e) {
    std::fprintf(stderr, "vfbeam: error: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "vfbeam: error: %s\n", e.what());
    return kExitOutput;
  }
  return kExitBadInput;
}
