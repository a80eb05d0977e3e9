#pragma once
/// \file sweep_output.hpp
/// File formats of `vfbeam shape` and `vfbeam sweep`.
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "vfbeam/solvers/coupled_branch.hpp"
#include "vfbeam/solvers/coupled_model.hpp"

namespace vfbeam::cli {

/// {"posture": {…keys of `vfbeam posture`…}, "beam": {…keys of `vfbeam beam`…}}.
nlohmann::json shape_json(const CoupledSettings& settings, const Activations& a, const CoupledSolution& s);

/// branch.csv: one row per continuation point.
std::string branch_csv(const SweepResult& r);
/// events.csv: kind,lambda,a_lca,a_ia,a_pca,a_ct,a_ta,detail.
std::string events_csv(const SweepResult& r);
/// profile file name for a requested λ: profile_lambda_0.200000.csv.
std::string profile_file_name(double lambda);
/// All files of a sweep (name → content): branch.csv, events.csv, one profile per requested λ.
std::map<std::string, std::string> sweep_files(const SweepOptions& o, const SweepResult& r);
/// JSON summary of a sweep.
nlohmann::json sweep_summary_json(const SweepOptions& o, const SweepResult& r,
                                  const std::map<std::string, std::string>& files, const std::string& dir);
/// Write every file of `files` into `dir` (created if missing), each atomically. Throws
/// std::runtime_error naming the path.
void write_files(const std::string& dir, const std::map<std::string, std::string>& files);

}  // namespace vfbeam::cli
