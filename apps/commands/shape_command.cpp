#include "shape_command.hpp"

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
#include "vfbeam/io/beam_summary.hpp"
#include "vfbeam/io/shape_summary.hpp"
#include "vfbeam/solvers/coupled/coupled_model.hpp"

namespace vfbeam::cli {

namespace {

struct ShapeArgs {
  ActivationArgs activations;
  CoupledArgs coupled;
  std::string format = "json", output = "-";
  bool allow_unconverged = false;
  std::string accuracy;
};

int run_shape_command(const ActivationArgs& aa, const CoupledArgs& ca, const std::string& format,
                      const std::string& output, bool allow_unconverged, const std::string& accuracy) {
  const Activations a = aa.parse();
  CoupledSettings settings = ca.settings();
  const bool json = is_json(format);
  const double accuracy_m = parse_accuracy(ca.cmd, accuracy);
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

}  // namespace

std::function<int()> add_shape_command(CLI::App& app) {
  auto shape = std::make_shared<ShapeArgs>();
  CLI::App* shape_cmd = app.add_subcommand("shape", "Coupled model: muscle activations to the glottal shape");
  shape->activations.add_to(shape_cmd, ", shared by the beam");
  shape->coupled.add_to(shape_cmd);
  add_value(shape_cmd, "--format", shape->format, "json|csv", "a JSON summary, or the beam's CSV profile");
  add_value(shape_cmd, "-o,--output", shape->output, "FILE", "write the result to FILE (whole or not at all) instead of stdout");
  add_value(shape_cmd, "--accuracy", shape->accuracy, "M", kAccuracyHelp);
  shape_cmd->add_flag("--allow-unconverged", shape->allow_unconverged, "print the best iterate when a solve does not converge (exit code stays 1)");
  return [shape] {
    return run_shape_command(shape->activations, shape->coupled, shape->format, shape->output, shape->allow_unconverged,
                             shape->accuracy);
  };
}

}  // namespace vfbeam::cli
