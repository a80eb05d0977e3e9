#include "beam_command.hpp"

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "command_options.hpp"
#include "command_output.hpp"
#include "vfbeam/cli/number_parse.hpp"
#include "vfbeam/cli/output_file.hpp"
#include "vfbeam/core/invalid_input.hpp"
#include "vfbeam/core/posture_parameters.hpp"
#include "vfbeam/core/warnings.hpp"
#include "vfbeam/io/beam_summary.hpp"

namespace vfbeam::cli {

namespace {

struct BeamArgs {
  std::string strain, theta_g, a_ta, format = "json", output = "-", accuracy,
              max_newton = std::to_string(BeamSolverOptions{}.max_newton_iterations),
              tolerance = format_value(BeamSolverOptions{}.relative_residual_tol), set = CoupledSettings{}.set;
  BeamSetupArgs setup;
  bool allow_unconverged = false;
  const CLI::App* cmd = nullptr;
};

int run_beam_command(const BeamArgs& a) {
  BeamOptions in;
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
  const BeamResult out = run_beam(in);
  print_warnings("beam", joined(out.solution.warnings, notes));
  return report("beam", out.result.status, out.result.message, a.allow_unconverged, a.output, [&] {
    return json ? beam_summary_json(in, out, notes).dump(2) + "\n" : beam_profile_csv(out);
  });
}

}  // namespace

std::function<int()> add_beam_command(CLI::App& app) {
  auto beam = std::make_shared<BeamArgs>();
  CLI::App* beam_cmd = app.add_subcommand("beam", "Solve the contact beam for given strain, glottal angle and TA activation");
  add_value(beam_cmd, "--strain", beam->strain, "E", "nominal strain eps_bar [-], in (-1, 10]")->required();
  add_value(beam_cmd, "--theta-g", beam->theta_g, "RAD", "glottal half-angle theta_G [rad], in [-1.5, 1.5]")->required();
  add_value(beam_cmd, "--a-ta", beam->a_ta, "A", "TA activation in the TA layer's law [-], in [0, 1]")->required();
  beam->setup.add_to(beam_cmd);
  add_value(beam_cmd, "--format", beam->format, "json|csv", "a JSON summary, or the CSV profile (one row per node)");
  add_value(beam_cmd, "-o,--output", beam->output, "FILE", "write the result to FILE (whole or not at all) instead of stdout");
  add_value(beam_cmd, "--max-newton-iterations", beam->max_newton, "K", "Newton iteration cap, in [1, 100000]");
  add_value(beam_cmd, "--tolerance", beam->tolerance, "T", "relative residual tolerance [-], in [1e-16, 1e-2]");
  add_value(beam_cmd, "--accuracy", beam->accuracy, "M",
            "choose the mesh from 100 elements up so that the discretisation error's estimate is at most M [m], "
            "in [1e-9, 1e-4] (not with --elements)");
  beam_cmd->add_flag("--allow-unconverged", beam->allow_unconverged, "print the best iterate when the solve does not converge (exit code stays 1)");
  add_value(beam_cmd, "--set", beam->set, "NAME", "posture parameter set whose rest angle --theta0 posture uses");
  beam->cmd = beam_cmd;
  return [beam] { return run_beam_command(*beam); };
}

}  // namespace vfbeam::cli
