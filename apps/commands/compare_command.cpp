#include "compare_command.hpp"

#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "command_options.hpp"
#include "command_output.hpp"
#include "vfbeam/cli/compare.hpp"
#include "vfbeam/cli/interrupt.hpp"
#include "vfbeam/cli/output_folder.hpp"
#include "vfbeam/core/invalid_input.hpp"
#include "vfbeam/core/warnings.hpp"

namespace vfbeam::cli {

namespace {

int run_compare_command(const std::string& dir, const CoupledArgs& ca) {
  const CoupledSettings base = ca.settings();
  ca.ineffective("compare");
  // The flag's or the parameter file's value, else the documented default.
  const double k_f = given(ca.cmd, "--foundation") || base.beam.foundation_N_per_m2 != 0.0 ? base.beam.foundation_N_per_m2
                                                                                         : kCompareFoundation_N_per_m2;
  const double K_p = given(ca.cmd, "--posterior-spring") || base.beam.K_p_N_m_per_rad != 0.0 ? base.beam.K_p_N_m_per_rad
                                                                                            : kComparePosteriorSpring_N_m_per_rad;
  if (!(k_f > 0.0)) throw InvalidInput("--foundation", format_value(k_f), "(0, " + format_value(kMaxFoundation_N_per_m2) + "] (compare needs a foundation to compare)");
  if (!(K_p > 0.0)) throw InvalidInput("--posterior-spring", format_value(K_p), "(0, " + format_value(kMaxPosteriorSpring_N_m_per_rad) + "] (compare needs a spring to compare)");
  check_output_folder("-o", dir);
  catch_interrupts();
  const CompareResult r = run_compare(
      base, k_f, K_p, [](const std::string& line) { std::fprintf(stderr, "vfbeam compare: %s\n", line.c_str()); },
      [] { return interrupt_requested(); });
  write_files(dir, r.files, "vfbeam compare");
  nlohmann::json j;
  j["status"] = r.unfinished.empty() ? "finished" : "unfinished";
  j["directory"] = dir;
  j["seconds"] = r.seconds;
  j["unfinished"] = r.unfinished;
  nlohmann::json models = nlohmann::json::array();
  for (std::size_t i = 0; i < r.models.size(); ++i) {
    const ModelVariant& m = r.models[i];
    nlohmann::json claims = nlohmann::json::object();
    for (const ClaimCheck& c : r.claims[i]) claims[c.claim] = c.holds;
    nlohmann::json ct = nlohmann::json::object();
    if (r.ct[i].traced)
      ct = {{"direction", r.ct[i].direction}, {"theta_g_ct0", r.ct[i].theta_g0_rad}, {"theta_g_ct1", r.ct[i].theta_g1_rad},
            {"pattern_ct1", to_string(r.ct[i].pattern1)}, {"curvature_ct1", to_string(r.ct[i].curvature1)}};
    models.push_back({{"id", m.id},
                      {"title", m.title},
                      {"theory", to_string(m.settings.beam.theory)},
                      {"foundation", m.settings.beam.foundation_N_per_m2},
                      {"posterior_spring", m.settings.beam.K_p_N_m_per_rad},
                      {"coupling", to_string(m.settings.coupling)},
                      {"claims", claims},
                      {"ct_alone", ct}});
  }
  j["models"] = models;
  nlohmann::json names = nlohmann::json::array();
  for (const auto& [name, content] : r.files) names.push_back(name);
  j["files"] = names;
  emit("-", j.dump(2) + "\n");
  std::fprintf(stderr, "vfbeam compare: %zu files written to %s\n", r.files.size(), dir.c_str());
  if (r.interrupted) {
    std::fprintf(stderr, "vfbeam compare: interrupted: the branches traced so far were written, %zu sweeps are unfinished\n",
                 r.unfinished.size());
    return kExitInterrupted;
  }
  return r.unfinished.empty() ? 0 : kExitNotConverged;
}

}  // namespace

std::function<int()> add_compare_command(CLI::App& app) {
  auto compare_dir = std::make_shared<std::string>("compare-output");
  auto compare_coupled = std::make_shared<CoupledArgs>();
  CLI::App* compare_cmd = app.add_subcommand(
      "compare", "The paper's maneuvers and CT alone under the paper's model and each refinement: claims, figures, summary.md");
  add_value(compare_cmd, "-o,--output", *compare_dir, "DIR", "output folder");
  compare_coupled->add_to(compare_cmd, /*for_compare=*/true);
  return [compare_dir, compare_coupled] { return run_compare_command(*compare_dir, *compare_coupled); };
}

}  // namespace vfbeam::cli
