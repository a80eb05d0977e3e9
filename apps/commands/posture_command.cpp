#include "posture_command.hpp"

#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "command_options.hpp"
#include "command_output.hpp"
#include "vfbeam/cli/number_parse.hpp"
#include "vfbeam/cli/output_file.hpp"
#include "vfbeam/core/invalid_input.hpp"
#include "vfbeam/core/warnings.hpp"
#include "vfbeam/io/posture_summary.hpp"
#include "vfbeam/io/result_table.hpp"

namespace vfbeam::cli {

namespace {

struct PostureArgs {
  ActivationArgs activations;
  PostureModelArgs model;
  std::string method = to_string(PostureOptions{}.method), format = "json", trajectory,
              trajectory_interval = format_value(kDefaultTrajectoryInterval_s), output = "-",
              fs = format_value(PostureOptions{}.fs_hz), duration = format_value(PostureOptions{}.duration_s), params;
  const CLI::App* cmd = nullptr;
};

int run_posture_command(const PostureArgs& a) {
  PostureOptions in;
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
  const PostureResult out = run_posture(in);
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

}  // namespace

std::function<int()> add_posture_command(CLI::App& app) {
  auto posture = std::make_shared<PostureArgs>();
  CLI::App* posture_cmd = app.add_subcommand("posture", "Posture model: five muscle activations to strain and glottal angle");
  posture->activations.add_to(posture_cmd);
  posture->model.add_to(posture_cmd);
  add_value(posture_cmd, "--method", posture->method, "static|dynamic|fixed-step",
            "static (Newton on the equilibrium), dynamic (odeint relaxation) or fixed-step (the original explicit scheme)");
  add_value(posture_cmd, "--fs", posture->fs, "HZ", "fixed-step: sampling rate [Hz], in [2000, 1e6]");
  add_value(posture_cmd, "--duration", posture->duration, "S", "fixed-step: simulated time [s], in [0, 100]");
  add_value(posture_cmd, "--format", posture->format, "json|csv", "a JSON summary, or a CSV header and one row");
  add_value(posture_cmd, "--trajectory", posture->trajectory, "FILE.csv",
            "with --method dynamic or fixed-step: write the time history to FILE.csv");
  add_value(posture_cmd, "--trajectory-interval", posture->trajectory_interval, "S",
            "sampling interval of --trajectory [s], in [1e-5, 1]");
  add_value(posture_cmd, "-o,--output", posture->output, "FILE", "write the result to FILE (whole or not at all) instead of stdout");
  add_params_option(posture_cmd, posture->params);
  posture->cmd = posture_cmd;
  return [posture] { return run_posture_command(*posture); };
}

}  // namespace vfbeam::cli
