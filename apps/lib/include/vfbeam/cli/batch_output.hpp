#pragma once
/// \file batch_output.hpp
/// The batch command's output: one CSV row per activation vector, a JSON summary, and a map of
/// the glottal pattern when the batch is a 2-D grid.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "vfbeam/cli/svg_plot.hpp"
#include "vfbeam/solvers/coupled/coupled_batch.hpp"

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

/// The two axes of a batch laid out as a full 2-D grid: every combination of an x value and a
/// y value exactly once, every other activation fixed. Muscles whose values are equal in every
/// row share an axis (e.g. a_lca = a_ia).
struct MapAxes {
  std::vector<Muscle> x_muscles, y_muscles;
  std::vector<double> x, y;            ///< the distinct values, increasing
  std::vector<Muscle> fixed_muscles;   ///< the others, constant over the batch
};
/// Throws InvalidInput(option, …) when the rows are not such a grid (y: the axis of the
/// earlier muscle in the order lca, ia, pca, ct, ta).
MapAxes pattern_map_axes(const std::string& option, const std::vector<Activations>& rows);

/// "a_lca = a_ia" for the muscles tied to a map axis.
std::string axis_label(const std::vector<Muscle>& muscles);
/// A pattern map over cell centres x, y with the axes' labels and the five patterns as its
/// categories; every cell −1 (not converged) until set.
CategoryMap pattern_category_map(const std::vector<double>& x, const std::vector<double>& y,
                                 const std::vector<Muscle>& x_muscles, const std::vector<Muscle>& y_muscles);
/// ", a_pca = 0.45, a_ct = 0" for `muscles` at activations a (a map title's fixed muscles).
std::string fixed_activations_text(const std::vector<Muscle>& muscles, const Activations& a);

/// SVG map of the glottal pattern of every row over the two axes (rows that did not converge
/// are blank cells).
std::string pattern_map_svg(const BatchResult& r, const MapAxes& axes, const std::string& set);

}  // namespace vfbeam::cli
