#pragma once
/// \file fit_input.hpp
/// The inputs of `vfbeam fit`: the observed points (CSV) and the --bounds and --prior lists
/// (the features file is read_features_json's, vfbeam/io/observation_json.hpp).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "vfbeam/solvers/inverse/glottis_misfit.hpp"

namespace vfbeam::cli {

/// Points of a CSV whose header names the columns x1 and x2 (in any order and letter case, with
/// an optional length unit: "x1 [mm]", "x1_mm", "X1 (um)"; none is metres) and one row per
/// point, into o.x1_m and o.x2_m in metres. Other columns are ignored, and `warnings` (when
/// given) receives a sentence naming them: `vfbeam shape --format csv` can be read as it is.
/// The table is read by read_csv_table (',', ';' or tab between fields). `source` names the
/// input in messages, with its line ("obs.csv line 4 column x1"). Throws InvalidInput; no data
/// rows is an error.
void parse_observed_csv(const std::string& source, const std::string& csv, GlottisObservation& o,
                        std::vector<std::string>* warnings = nullptr);

/// "lca=0:1,ta=0.2:0.8" into the bounds of the muscles named (the others keep theirs).
void parse_bounds(const std::string& option, const std::string& text, std::array<double, 5>& lower,
                  std::array<double, 5>& upper);

/// "lca=0.5:0.2,…" (mean:sigma) into the priors of the muscles named.
void parse_priors(const std::string& option, const std::string& text,
                  std::array<std::optional<ActivationPrior>, 5>& priors);

}  // namespace vfbeam::cli
