#include "params_command.hpp"

#include <functional>
#include <memory>
#include <string>

#include "command_options.hpp"
#include "command_output.hpp"
#include "vfbeam/cli/output_file.hpp"
#include "vfbeam/core/beam_parameters.hpp"
#include "vfbeam/io/parameter_file.hpp"
#include "vfbeam/solvers/coupled/coupled_model.hpp"

namespace vfbeam::cli {

namespace {

struct ParamsArgs {
  std::string output = "-", set = CoupledSettings{}.set;
};

int run_params_command(const ParamsArgs& a) {
  check_output_file("-o", a.output);
  const std::string text = to_json(BeamParameters{}, a.set).dump(2) + "\n";
  emit(a.output, text);
  return 0;
}

}  // namespace

std::function<int()> add_params_command(CLI::App& app) {
  auto params = std::make_shared<ParamsArgs>();
  CLI::App* params_cmd = app.add_subcommand("params", "Print the full default parameter file (JSON): the paper's beam and a posture set");
  add_value(params_cmd, "-o,--output", params->output, "FILE", "write to FILE instead of stdout");
  add_value(params_cmd, "--set", params->set, "NAME", "the posture parameter set to print: Alzamendi2020 | Titze2006 | Palaparthi2019");
  return [params] { return run_params_command(*params); };
}

}  // namespace vfbeam::cli
