#pragma once
/// \file sweep_output.hpp
/// File formats of `vfbeam shape` and `vfbeam sweep`.
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "vfbeam/solvers/coupled_branch.hpp"
#include "vfbeam/solvers/coupled_model.hpp"

namespace vfbeam::cli {

/// {"status": …, "warnings": […], "posture": {…keys of `vfbeam posture`…}, "beam": {…keys of
/// `vfbeam beam`…}}; the top-level warnings are the solution's (posture, then beam), then
/// `extra_warnings` (the front end's).
nlohmann::json shape_json(const CoupledSettings& settings, const Activations& a, const CoupledSolution& s,
                          const std::vector<std::string>& extra_warnings = {});

/// branch.csv: one row per continuation point.
std::string branch_csv(const SweepResult& r);

/// The result columns that branch.csv and the batch CSV share, in this order:
/// strain,theta_g,gap_area,contact_length,max_gap,posterior_gap,pattern,curvature,xi02,mu_c,M_ta,M_muc,M_r
extern const char* const kResultColumns;
/// Appends those 13 fields, comma-separated, without a leading or trailing comma (all empty
/// when `usable` is false).
void append_result_columns(std::string& csv, const PostureOutputs& posture, const SectionProperties& section,
                           const BeamSolution& shape, bool usable = true);
/// events.csv: kind,lambda,a_lca,a_ia,a_pca,a_ct,a_ta,detail,lambda_before,in_jump.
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
/// Write every file of `files` into `dir` (created if missing), each with write_file (whole or
/// not at all). Throws OutputFailure naming the path.
void write_files(const std::string& dir, const std::map<std::string, std::string>& files);

}  // namespace vfbeam::cli
