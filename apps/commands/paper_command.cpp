#include "paper_command.hpp"

#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "command_options.hpp"
#include "command_output.hpp"
#include "vfbeam/cli/output_folder.hpp"
#include "vfbeam/cli/paper.hpp"

namespace vfbeam::cli {

namespace {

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

}  // namespace

std::function<int()> add_paper_command(CLI::App& app) {
  auto paper_dir = std::make_shared<std::string>("paper-output");
  auto paper_coupled = std::make_shared<CoupledArgs>();
  CLI::App* paper_cmd = app.add_subcommand("paper", "Reproduce the paper's Section 4: figures, data and summary.md");
  add_value(paper_cmd, "-o,--output", *paper_dir, "DIR", "output folder");
  paper_coupled->add_to(paper_cmd);
  return [paper_dir, paper_coupled] { return run_paper_command(*paper_dir, *paper_coupled); };
}

}  // namespace vfbeam::cli
