#pragma once
/// \file batch_output.hpp
/// The batch command's output: one CSV row per activation vector and a JSON summary.
#include <string>

#include <nlohmann/json.hpp>

#include "vfbeam/solvers/coupled_batch.hpp"

namespace vfbeam::cli {

/// Header and one row per input row, in input order:
/// row,a_lca,a_ia,a_pca,a_ct,a_ta,strain,theta_g,gap_area,contact_length,max_gap,posterior_gap,
/// pattern,curvature,xi02,mu_c,M_ta,M_muc,M_r,max_abs_slope,status,posture_status
/// (SI units; `row` counts the input rows from 1). A row whose status is not a usable
/// solution has its result columns empty.
std::string batch_csv(const BatchResult& r);

/// rows, succeeded, not_converged, threads, seconds, patterns (count per pattern among the
/// usable rows), statuses (count per status), file (when written to one).
nlohmann::json batch_summary_json(const BatchResult& r, const std::string& file);

}  // namespace vfbeam::cli
