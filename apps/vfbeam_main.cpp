// vfbeam: the command-line front end. It only parses, calls and prints.
//
// Exit codes: 0 success; 1 a solve did not converge or could not give a result; 2 bad input
// or usage; 3 an output could not be written; 4 an internal error (a bug: please report it).
#include <csignal>
#include <cstdio>
#include <exception>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "commands/batch_command.hpp"
#include "commands/beam_command.hpp"
#include "commands/boundaries_command.hpp"
#include "commands/command_output.hpp"
#include "commands/compare_command.hpp"
#include "commands/fit_command.hpp"
#include "commands/help_command.hpp"
#include "commands/paper_command.hpp"
#include "commands/params_command.hpp"
#include "commands/phonate_command.hpp"
#include "commands/posture_command.hpp"
#include "commands/shape_command.hpp"
#include "commands/sweep_command.hpp"
#include "commands/voice_command.hpp"
#include "vfbeam/cli/field_flags.hpp"
#include "vfbeam/cli/output_file.hpp"
#include "vfbeam/core/errors.hpp"
#include "vfbeam/core/invalid_input.hpp"
#include "vfbeam/version.hpp"

using namespace vfbeam;
using namespace vfbeam::cli;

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

  // The commands in the order of the help and of the unknown-command message; each file under
  // commands/ declares one's options and returns the function that runs it.
  const std::vector<std::pair<std::string, std::function<int()>>> commands = {
      {"beam", add_beam_command(app)},
      {"posture", add_posture_command(app)},
      {"shape", add_shape_command(app)},
      {"sweep", add_sweep_command(app)},
      {"batch", add_batch_command(app)},
      {"paper", add_paper_command(app)},
      {"compare", add_compare_command(app)},
      {"boundaries", add_boundaries_command(app)},
      {"fit", add_fit_command(app)},
      {"params", add_params_command(app)},
      {"phonate", add_phonate_command(app)},
      {"voice", add_voice_command(app)},
      {"help", add_help_command(app)},
  };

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
    for (const auto& [name, run] : commands)
      if (app.got_subcommand(name)) return run();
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
