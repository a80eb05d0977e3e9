#pragma once
/// \file beam_summary.hpp
/// A beam run's JSON summary and its nodal CSV profile.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "vfbeam/io/beam_json.hpp"
#include "vfbeam/solvers/beam/beam_run.hpp"

namespace vfbeam {

/// JSON summary (keys documented in the README); `warnings` lists the solution's, then
/// `extra_warnings` (the front end's).
nlohmann::json beam_summary_json(const BeamOptions& in, const BeamResult& out,
                                 const std::vector<std::string>& extra_warnings = {});
/// CSV, one row per node: x,w,dw,d2w,Mc,q,x1,x2 (SI units).
std::string beam_profile_csv(const BeamResult& out);
std::string beam_profile_csv(const BeamSolution& solution);

}  // namespace vfbeam
