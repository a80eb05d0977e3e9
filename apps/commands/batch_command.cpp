#include "batch_command.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "command_options.hpp"
#include "command_output.hpp"
#include "vfbeam/cli/activation_path.hpp"
#include "vfbeam/cli/batch_output.hpp"
#include "vfbeam/cli/input_file.hpp"
#include "vfbeam/cli/interrupt.hpp"
#include "vfbeam/cli/number_parse.hpp"
#include "vfbeam/cli/output_file.hpp"
#include "vfbeam/core/invalid_input.hpp"
#include "vfbeam/solvers/coupled/coupled_batch.hpp"

namespace vfbeam::cli {

namespace {

struct BatchArgs {
  std::string input, grid, output = "-", threads = std::to_string(BatchOptions{}.threads), map, accuracy;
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
  o.accuracy_m = parse_accuracy(ca.cmd, ba.accuracy);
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
  o.progress = [&](const Progress& at) {
    const std::size_t done = at.done, total = at.total;
    const int tenth = static_cast<int>(10 * done / total);
    if (total >= 100 && tenth > last_tenth) {
      std::fprintf(stderr, "vfbeam batch: %zu of %zu rows\n", done, total);
      last_tenth = tenth;
    }
    return !interrupt_requested();
  };
  catch_interrupts();
  const BatchResult r = run_batch(settings, rows, o);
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

}  // namespace

std::function<int()> add_batch_command(CLI::App& app) {
  auto batch = std::make_shared<BatchArgs>();
  auto batch_coupled = std::make_shared<CoupledArgs>();
  CLI::App* batch_cmd = app.add_subcommand("batch", "Coupled point solves for many muscle combinations (a CSV table or a grid), one CSV row each");
  add_value(batch_cmd, "-i,--input", batch->input, "FILE.csv", "CSV file (- for standard input) with a header row naming columns among lca, ia, pca, ct, ta (or a_lca, ...)");
  add_value(batch_cmd, "--grid", batch->grid, "SPEC", "full-factorial grid, e.g. lca=0:1:11,ia=0:1:11,ta=0.3 (start:end:count or a value in [0, 1]; omitted muscles are 0)");
  add_value(batch_cmd, "--threads", batch->threads, "N", "worker threads, in [0, 1024]; 0: one per hardware thread");
  add_value(batch_cmd, "--accuracy", batch->accuracy, "M",
            std::string(kAccuracyHelp) + "; each row on its own mesh, the CSV's elements column");
  add_value(batch_cmd, "-o,--output", batch->output, "FILE.csv", "write the CSV to FILE (whole or not at all) and a JSON summary to stdout");
  add_value(batch_cmd, "--map", batch->map, "FILE.svg", "with a 2-D grid: write an SVG map of the glottal pattern over its two activations to FILE");
  batch_coupled->add_to(batch_cmd);
  return [batch, batch_coupled] { return run_batch_command(*batch, *batch_coupled); };
}

}  // namespace vfbeam::cli
