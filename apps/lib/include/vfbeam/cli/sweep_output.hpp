#pragma once
/// \file sweep_output.hpp
/// File formats of `vfbeam shape` and `vfbeam sweep`.
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "vfbeam/solvers/coupled/coupled_branch.hpp"
#include "vfbeam/solvers/coupled/coupled_model.hpp"

namespace vfbeam::cli {

/// branch.csv: one row per continuation point (branch_table).
std::string branch_csv(const SweepResult& r);
/// events.csv: one row per event (events_table).
std::string events_csv(const SweepResult& r);
/// The profile file name for a requested λ among the requested values `at`:
/// profile_lambda_0.200000.csv, λ with 6 decimals or as many more as tell the distinct values
/// of `at` apart (equal values share a name), else in its shortest round-trip form.
std::string profile_file_name(double lambda, const std::vector<double>& at);
/// All files of a sweep (name → content): branch.csv, events.csv, one profile per requested λ,
/// and with `figures` shapes.svg and moments.svg (the paper's figures, λ as the varying quantity).
std::map<std::string, std::string> sweep_files(const SweepOptions& o, const SweepResult& r, bool figures = false);
/// JSON summary of a sweep; `warnings` lists the branch's, then `extra_warnings` (the front end's).
nlohmann::json sweep_summary_json(const SweepOptions& o, const SweepResult& r,
                                  const std::map<std::string, std::string>& files, const std::string& dir,
                                  const std::vector<std::string>& extra_warnings = {});

}  // namespace vfbeam::cli
