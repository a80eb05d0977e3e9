#pragma once
/// \file result_table.hpp
/// Results as a table of named columns, the form of the CSV files (branch.csv, events.csv, the
/// batch CSV) and of a binding's column arrays: numbers (NaN where a row has no value, written
/// as an empty CSV field), integers, or text.
#include <cstdint>
#include <string>
#include <vector>

#include "vfbeam/solvers/coupled/coupled_batch.hpp"
#include "vfbeam/solvers/coupled/coupled_branch.hpp"
#include "vfbeam/solvers/posture/posture_relaxation.hpp"

namespace vfbeam {

/// Doubles as text with round-trip precision (%.17g).
std::string format_double(double v);

struct TableColumn {
  enum class Kind { number, integer, text };
  std::string name;
  Kind kind = Kind::number;
  std::vector<double> numbers;        ///< kind number (NaN: no value)
  std::vector<std::int64_t> integers; ///< kind integer
  std::vector<std::string> text;      ///< kind text
  std::size_t size() const;
};

struct ResultTable {
  std::vector<TableColumn> columns;
  std::size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }
  /// The column called `name`; throws std::out_of_range when there is none.
  const TableColumn& column(const std::string& name) const;
  /// CSV: a header row with the names, then one row per entry (numbers with format_double,
  /// NaN as an empty field).
  std::string to_csv() const;
};

/// The result columns that the branch and batch tables share, in this order:
/// strain,theta_g,gap_area,contact_length,max_gap,posterior_gap,pattern,curvature,xi02,mu_c,
/// M_ta,M_muc,M_r (SI units: m, m², rad, N·m², N·m).
extern const char* const kResultColumns;

/// One row per continuation point: lambda,a_lca,a_ia,a_pca,a_ct,a_ta, the result columns, kind.
ResultTable branch_table(const SweepResult& r);
/// One row per event: kind,lambda,a_lca,a_ia,a_pca,a_ct,a_ta,detail,lambda_before,in_jump.
ResultTable events_table(const SweepResult& r);
/// One row per input row, in input order: row (from 1),a_lca,…,a_ta, the result columns,
/// max_abs_slope,status,posture_status. A row without a usable solution (its status) has no
/// values in the result columns and max_abs_slope.
ResultTable batch_table(const BatchResult& r);
/// One row per recorded posture state: t [s], then the posture outputs (posture_output_keys).
ResultTable trajectory_table(const std::vector<PostureTrajectoryPoint>& trajectory);

}  // namespace vfbeam
