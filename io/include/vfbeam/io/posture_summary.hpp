#pragma once
/// \file posture_summary.hpp
/// A posture run's JSON summary and its outputs as a CSV row (the columns of
/// posture_output_keys()).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "vfbeam/io/posture_json.hpp"
#include "vfbeam/solvers/posture/posture_run.hpp"

namespace vfbeam {

/// The JSON summary; `warnings` lists out.warnings, then `extra_warnings` (the front end's).
nlohmann::json posture_summary_json(const PostureOptions& in, const PostureResult& out,
                                    const std::vector<std::string>& extra_warnings = {});
std::string posture_outputs_csv_header();
std::string posture_outputs_csv_row(const PostureOutputs& o);

}  // namespace vfbeam
