#include "sweep_command.hpp"

#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "command_options.hpp"
#include "command_output.hpp"
#include "vfbeam/cli/activation_path.hpp"
#include "vfbeam/cli/interrupt.hpp"
#include "vfbeam/cli/number_parse.hpp"
#include "vfbeam/cli/output_folder.hpp"
#include "vfbeam/cli/sweep_output.hpp"
#include "vfbeam/continuation/engine.hpp"
#include "vfbeam/core/warnings.hpp"
#include "vfbeam/solvers/coupled/coupled_branch.hpp"

namespace vfbeam::cli {

namespace {

struct SweepArgs {
  std::string accuracy;
  std::string start, end, at, max_step = format_value(SweepOptions{}.engine.max_step),
              max_points = std::to_string(SweepOptions{}.engine.max_points), output = "sweep-output";
  bool figures = false;
};

int run_sweep_command(const SweepArgs& sa, const CoupledArgs& ca) {
  SweepOptions o;
  o.path.start = parse_activation_list("--start", sa.start);
  o.path.end = parse_activation_list("--end", sa.end);
  o.at = parse_lambda_list("--at", sa.at);
  o.engine.max_step = parse_number_in("--max-step", sa.max_step, 1e-6, 1.0);
  o.engine.max_points = parse_int_in("--max-points", sa.max_points, 1, 100000000);
  o.accuracy_m = parse_accuracy(ca.cmd, sa.accuracy);
  const CoupledSettings settings = ca.settings();
  const std::vector<std::string> notes = ca.ineffective("sweep");
  check_output_folder("-o", sa.output);  // before the branch is traced, not after
  catch_interrupts();
  int last_pct = -1;
  const SweepResult r = run_sweep(settings, o, [&](const Progress& at) {
    const double l = at.lambda;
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

}  // namespace

std::function<int()> add_sweep_command(CLI::App& app) {
  auto sweep = std::make_shared<SweepArgs>();
  auto sweep_coupled = std::make_shared<CoupledArgs>();
  CLI::App* sweep_cmd = app.add_subcommand("sweep", "Trace glottal shapes by continuation along a straight activation path");
  add_value(sweep_cmd, "--start", sweep->start, "LIST", "start activations, e.g. lca=0,ia=0 (values in [0, 1]; omitted muscles are 0)")->required();
  add_value(sweep_cmd, "--end", sweep->end, "LIST", "end activations, e.g. lca=1,ia=1 (values in [0, 1]; omitted muscles are 0)")->required();
  add_value(sweep_cmd, "--at", sweep->at, "LAMBDAS", "lambda values in [0, 1] with an exact point and a profile file, e.g. 0,0.5,1");
  add_value(sweep_cmd, "--max-step", sweep->max_step, "H", "largest arclength step [-], in [1e-6, 1]");
  add_value(sweep_cmd, "--max-points", sweep->max_points, "N",
            "largest number of branch points, in [1, 100000000]; reaching it writes the branch traced so far with "
            "status max_points (exit code 1)");
  add_value(sweep_cmd, "--accuracy", sweep->accuracy, "M",
            std::string(kAccuracyHelp) + " at every point of the branch (traced again on a finer mesh where needed)");
  add_value(sweep_cmd, "-o,--output", sweep->output, "DIR", "output folder");
  sweep_cmd->add_flag("--figures", sweep->figures, "also write shapes.svg (glottal shapes at the --at values, or at lambda = 0 and 1) and moments.svg (induced moments along lambda)");
  sweep_coupled->add_to(sweep_cmd);
  return [sweep, sweep_coupled] { return run_sweep_command(*sweep, *sweep_coupled); };
}

}  // namespace vfbeam::cli
