#include "vfbeam/io/result_table.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "vfbeam/core/invalid_input.hpp"
#include "vfbeam/solvers/posture/posture_run.hpp"

namespace vfbeam {

std::string format_double(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::size_t TableColumn::size() const {
  switch (kind) {
    case Kind::number: return numbers.size();
    case Kind::integer: return integers.size();
    case Kind::text: return text.size();
  }
  return 0;
}

const TableColumn& ResultTable::column(const std::string& name) const {
  for (const TableColumn& c : columns)
    if (c.name == name) return c;
  throw InvalidInput("column", "the table has no column '" + name + "'");
}

std::string ResultTable::to_csv() const {
  std::string csv;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (c) csv += ',';
    csv += columns[c].name;
  }
  csv += '\n';
  const std::size_t n = rows();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      if (c) csv += ',';
      const TableColumn& col = columns[c];
      switch (col.kind) {
        case TableColumn::Kind::number:
          if (!std::isnan(col.numbers[i])) csv += format_double(col.numbers[i]);
          break;
        case TableColumn::Kind::integer: csv += std::to_string(col.integers[i]); break;
        case TableColumn::Kind::text: csv += col.text[i]; break;
      }
    }
    csv += '\n';
  }
  return csv;
}

const char* const kResultColumns =
    "strain,theta_g,gap_area,contact_length,max_gap,posterior_gap,pattern,curvature,xi02,mu_c,M_ta,M_muc,M_r";

namespace {

/// Builds a table row by row; columns are created on first use, in order.
class TableBuilder {
public:
  void number(const char* name, double v) { col(name, TableColumn::Kind::number).numbers.push_back(v); }
  void integer(const char* name, std::int64_t v) { col(name, TableColumn::Kind::integer).integers.push_back(v); }
  void text(const char* name, std::string v) { col(name, TableColumn::Kind::text).text.push_back(std::move(v)); }
  void end_row() { next_ = 0; }
  ResultTable take() { return std::move(t_); }

  /// The table of `rows`, one write_row call each; with no rows, the header alone (the
  /// columns of a default row, whose values are dropped).
  template <class Row, class WriteRow>
  static ResultTable of(const std::vector<Row>& rows, WriteRow&& write_row) {
    TableBuilder b;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      write_row(b, rows[i], i);
      b.end_row();
    }
    if (rows.empty()) {
      write_row(b, Row{}, 0);
      for (TableColumn& c : b.t_.columns) {
        c.numbers.clear();
        c.integers.clear();
        c.text.clear();
      }
    }
    return b.take();
  }

private:
  ResultTable t_;
  std::size_t next_ = 0;
  TableColumn& col(const char* name, TableColumn::Kind kind) {
    if (next_ == t_.columns.size()) {
      TableColumn c;
      c.name = name;
      c.kind = kind;
      t_.columns.push_back(std::move(c));
    }
    return t_.columns[next_++];
  }
};

void activation_columns(TableBuilder& b, const Activations& a) {
  b.number("a_lca", a.lca);
  b.number("a_ia", a.ia);
  b.number("a_pca", a.pca);
  b.number("a_ct", a.ct);
  b.number("a_ta", a.ta);
}

void result_columns(TableBuilder& b, const PostureOutputs& posture, const SectionProperties& section,
                    const BeamSolution& shape, bool usable) {
  const double n = usable ? 1.0 : NAN;  // NaN propagates: an empty field
  b.number("strain", n * posture.strain);
  b.number("theta_g", n * posture.theta_g);
  b.number("gap_area", n * shape.gap_area_m2);
  b.number("contact_length", n * shape.contact.contact_length_m);
  b.number("max_gap", n * shape.max_gap_m);
  b.number("posterior_gap", n * shape.posterior_gap_m);
  b.text("pattern", usable ? to_string(shape.pattern) : "");
  b.text("curvature", usable ? to_string(shape.curvature) : "");
  b.number("xi02", n * posture.xi02);
  b.number("mu_c", n * section.mu_c_N_m2);
  b.number("M_ta", n * section.M_ta_N_m);
  b.number("M_muc", n * section.M_muc_N_m);
  b.number("M_r", n * section.M_r_N_m);
}

}  // namespace

ResultTable branch_table(const SweepResult& r) {
  return TableBuilder::of(r.points, [](TableBuilder& b, const BranchPoint& p, std::size_t) {
    b.number("lambda", p.lambda);
    activation_columns(b, p.activations);
    result_columns(b, p.posture, p.section, p.shape, true);
    b.text("kind", continuation::to_string(p.kind));
    b.number("discretisation_error_m", p.shape.discretisation_error_m);
  });
}

ResultTable events_table(const SweepResult& r) {
  return TableBuilder::of(r.events, [](TableBuilder& b, const BranchEvent& e, std::size_t) {
    b.text("kind", to_string(e.kind));
    b.number("lambda", e.lambda);
    activation_columns(b, e.activations);
    b.text("detail", e.detail);
    b.number("lambda_before", e.lambda_before);
    b.integer("in_jump", e.in_jump ? 1 : 0);
  });
}

ResultTable batch_table(const BatchResult& r) {
  return TableBuilder::of(r.rows, [](TableBuilder& b, const BatchRow& row, std::size_t i) {
    const bool usable = succeeded(row.status);
    b.integer("row", static_cast<std::int64_t>(i) + 1);
    activation_columns(b, row.activations);
    result_columns(b, row.posture, row.section, row.shape, usable);
    b.number("max_abs_slope", usable ? row.shape.max_abs_slope : NAN);
    b.text("status", to_string(row.status));
    b.text("posture_status", to_string(row.posture_status));
    b.number("discretisation_error_m", usable ? row.shape.discretisation_error_m : NAN);
    b.integer("elements", row.elements);
  });
}

ResultTable trajectory_table(const std::vector<PostureTrajectoryPoint>& trajectory) {
  ResultTable t;
  t.columns.reserve(1 + kPostureOutputColumns);
  t.columns.push_back(TableColumn{"t", TableColumn::Kind::number, {}, {}, {}});
  for (const char* key : posture_output_keys()) t.columns.push_back(TableColumn{key, TableColumn::Kind::number, {}, {}, {}});
  for (const PostureTrajectoryPoint& p : trajectory) {
    t.columns[0].numbers.push_back(p.t_s);
    const auto v = posture_output_values(p.outputs);
    for (std::size_t k = 0; k < v.size(); ++k) t.columns[k + 1].numbers.push_back(v[k]);
  }
  return t;
}

}  // namespace vfbeam
