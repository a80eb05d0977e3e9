#pragma once
/// \file boundaries_output.hpp
/// `vfbeam boundaries`: its parsers (muscle lists, ranges, fixed activations) and its outputs
/// (boundaries.csv, map.svg, the JSON summary).
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "vfbeam/solvers/maps/boundary_tracing.hpp"

namespace vfbeam::cli {

/// "lca,ia" → muscle indices; throws InvalidInput(option, …) for an unknown or repeated muscle.
std::vector<Muscle> parse_muscle_list(const std::string& option, const std::string& text);
/// "A:B" with 0 ≤ A < B ≤ 1.
std::pair<double, double> parse_range(const std::string& option, const std::string& text);

/// boundaries.csv: curve,index,a_x,a_y,from,to,indicator (one row per traced point; from/to the
/// patterns on the indicator's negative and positive side).
std::string boundaries_csv(const BoundaryResult& r);
/// The coarse grid's patterns with the traced curves over them, labelled "from|to".
std::string boundaries_map_svg(const BoundaryResult& r, const BoundaryOptions& o, const std::string& set);
/// The JSON summary: status, message, curves, points, solves, point_solves, linearizations,
/// residual_evaluations, seconds, and per curve its indicator, sides, points, closed and ends.
nlohmann::json boundaries_summary_json(const BoundaryResult& r, const BoundaryOptions& o);

}  // namespace vfbeam::cli
