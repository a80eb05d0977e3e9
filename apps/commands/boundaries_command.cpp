#include "boundaries_command.hpp"

#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

#include "command_options.hpp"
#include "command_output.hpp"
#include "vfbeam/cli/activation_path.hpp"
#include "vfbeam/cli/boundaries_output.hpp"
#include "vfbeam/cli/interrupt.hpp"
#include "vfbeam/cli/number_parse.hpp"
#include "vfbeam/cli/output_folder.hpp"
#include "vfbeam/core/invalid_input.hpp"
#include "vfbeam/core/warnings.hpp"
#include "vfbeam/solvers/maps/boundary_tracing.hpp"

namespace vfbeam::cli {

namespace {

struct BoundariesArgs {
  std::string x = "lca,ia", y = "ta", x_range = "0:1", y_range = "0:1", fixed,
              resolution = format_value(BoundaryOptions{}.resolution), coarse = std::to_string(BoundaryOptions{}.coarse),
              output = "boundaries-output";
};

int run_boundaries_command(const BoundariesArgs& ba, const CoupledArgs& ca) {
  BoundaryOptions o;
  o.x_muscles = parse_muscle_list("--x", ba.x);
  o.y_muscles = parse_muscle_list("--y", ba.y);
  for (Muscle a : o.x_muscles)
    for (Muscle b : o.y_muscles)
      if (a == b) throw InvalidInput("--y", "names " + std::string(to_string(b)) + ", which --x names too");
  std::tie(o.x_min, o.x_max) = parse_range("--x-range", ba.x_range);
  std::tie(o.y_min, o.y_max) = parse_range("--y-range", ba.y_range);
  if (!ba.fixed.empty()) {
    o.fixed = parse_activation_list("--fixed", ba.fixed);
    for (const Muscle k : named_muscles(ba.fixed)) {
      for (Muscle a : o.x_muscles) if (a == k) throw InvalidInput("--fixed", "sets " + std::string(to_string(k)) + ", which is on --x");
      for (Muscle a : o.y_muscles) if (a == k) throw InvalidInput("--fixed", "sets " + std::string(to_string(k)) + ", which is on --y");
    }
  }
  o.resolution = parse_number_in("--resolution", ba.resolution, 1e-4, 0.5);
  o.coarse = parse_int_in("--coarse", ba.coarse, 3, 201);
  const CoupledSettings settings = ca.settings();
  ca.ineffective("boundaries");
  check_output_folder("-o", ba.output);
  catch_interrupts();
  const BoundaryResult r = run_boundaries(settings, o, [](const Progress& at) {
    std::fprintf(stderr, "vfbeam boundaries: %s\n", at.message.c_str());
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

}  // namespace

std::function<int()> add_boundaries_command(CLI::App& app) {
  auto boundaries = std::make_shared<BoundariesArgs>();
  auto boundaries_coupled = std::make_shared<CoupledArgs>();
  CLI::App* boundaries_cmd = app.add_subcommand(
      "boundaries", "Trace the boundaries between glottal patterns in a plane of two activations by continuation");
  add_value(boundaries_cmd, "--x", boundaries->x, "MUSCLES", "muscles tied to the x axis, e.g. lca,ia (a_lca = a_ia = x)");
  add_value(boundaries_cmd, "--y", boundaries->y, "MUSCLES", "muscles tied to the y axis");
  add_value(boundaries_cmd, "--x-range", boundaries->x_range, "A:B", "x from A to B, 0 <= A < B <= 1");
  add_value(boundaries_cmd, "--y-range", boundaries->y_range, "A:B", "y from A to B, 0 <= A < B <= 1");
  add_value(boundaries_cmd, "--fixed", boundaries->fixed, "MUSCLE=VALUE,...",
            "activations of the muscles on neither axis (omitted: 0)");
  add_value(boundaries_cmd, "--resolution", boundaries->resolution, "H",
            "largest step along a curve, in activation, in [1e-4, 0.5]");
  add_value(boundaries_cmd, "--coarse", boundaries->coarse, "N",
            "points per axis of the coarse grid of point solves that finds the boundaries, in [3, 201]");
  add_value(boundaries_cmd, "-o,--output", boundaries->output, "DIR", "output folder (boundaries.csv, map.svg)");
  boundaries_coupled->add_to(boundaries_cmd);
  return [boundaries, boundaries_coupled] { return run_boundaries_command(*boundaries, *boundaries_coupled); };
}

}  // namespace vfbeam::cli
