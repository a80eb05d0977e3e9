#include "vfbeam/cli/activation_path.hpp"

#include <algorithm>
#include <cstring>

#include "vfbeam/cli/csv_table.hpp"
#include "vfbeam/cli/number_parse.hpp"
#include "vfbeam/core/invalid_input.hpp"

namespace vfbeam::cli {
namespace {






}  // namespace

const char* muscle_key(int k) { return kMuscleNames[static_cast<std::size_t>(k)]; }

int muscle_index(const std::string& key) {
  for (int i = 0; i < 5; ++i)
    if (key == kMuscleNames[static_cast<std::size_t>(i)]) return i;
  return -1;
}

std::vector<Muscle> named_muscles(const std::string& text) {
  std::vector<Muscle> out;
  for (const std::string& item : split_fields(text, ','))
    if (const auto m = muscle_named(trimmed_field(item.substr(0, item.find('='))))) out.push_back(*m);
  return out;
}

Activations parse_activation_list(const std::string& option, const std::string& text) {
  if (text.empty()) throw InvalidInput(option, "empty activation list (expected e.g. lca=0.5,ia=0.5,ta=0.2)");
  Activations a;
  PerMuscle<bool> seen;
  for (const std::string& item : split_fields(text, ',')) {
    const auto eq = item.find('=');
    if (eq == std::string::npos)
      throw InvalidInput(option, "'" + item + "' is not of the form key=value (keys: lca, ia, pca, ct, ta)");
    const std::string key = trimmed_field(item.substr(0, eq)), value = trimmed_field(item.substr(eq + 1));
    const std::optional<Muscle> k = muscle_named(key);
    if (!k) throw InvalidInput(option, "unknown muscle '" + key + "' (keys: lca, ia, pca, ct, ta)");
    if (seen[*k]) throw InvalidInput(option, "muscle '" + key + "' is given twice");
    seen[*k] = true;
    a[*k] = parse_number_in(option + " " + to_string(*k), value, 0.0, 1.0);
  }
  return a;
}

std::vector<double> parse_lambda_list(const std::string& option, const std::string& text) {
  std::vector<double> out;
  if (text.empty()) return out;
  for (const std::string& item : split_fields(text, ',')) out.push_back(parse_number_in(option, trimmed_field(item), 0.0, 1.0));
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<Activations> parse_activation_grid(const std::string& option, const std::string& text,
                                               std::size_t max_rows) {
  if (text.empty()) throw InvalidInput(option, "empty grid (expected e.g. lca=0:1:11,ia=0:1:11,ta=0.3)");
  struct Axis {
    Muscle muscle;
    std::vector<double> values;
  };
  std::vector<Axis> axes;
  PerMuscle<bool> seen;
  std::size_t rows = 1;
  for (const std::string& item : split_fields(text, ',')) {
    const auto eq = item.find('=');
    if (eq == std::string::npos)
      throw InvalidInput(option, "'" + item + "' is not of the form key=start:end:count or key=value (keys: lca, ia, pca, ct, ta)");
    const std::string key = trimmed_field(item.substr(0, eq));
    const std::optional<Muscle> k = muscle_named(key);
    if (!k) throw InvalidInput(option, "unknown muscle '" + key + "' (keys: lca, ia, pca, ct, ta)");
    if (seen[*k]) throw InvalidInput(option, "muscle '" + key + "' is given twice");
    seen[*k] = true;
    const std::string name = option + " " + to_string(*k);
    std::vector<std::string> range = split_fields(item.substr(eq + 1), ':');
    for (std::string& part : range) part = trimmed_field(part);
    Axis axis{*k, {}};
    if (range.size() == 1) {
      axis.values.push_back(parse_number_in(name, range[0], 0.0, 1.0));
    } else if (range.size() == 3) {
      const double start = parse_number_in(name + " start", range[0], 0.0, 1.0);
      const double end = parse_number_in(name + " end", range[1], 0.0, 1.0);
      const int count = parse_int_in(name + " count", range[2], 1, 1000000);
      if (count == 1 && start != end)
        throw InvalidInput(name + " count", "1", "2 … 1000000 when start and end differ");
      for (int i = 0; i < count; ++i) {
        // Both ends exactly as written; the values in between evenly spaced.
        const double v = i == count - 1 ? end : start + (end - start) * (static_cast<double>(i) / (count - 1));
        axis.values.push_back(v);
      }
    } else {
      throw InvalidInput(option, "'" + item + "' is not of the form key=start:end:count or key=value");
    }
    rows *= axis.values.size();
    if (rows > max_rows)
      throw InvalidInput(option, "the grid would have at least " + std::to_string(rows) + " rows; at most " +
                                     std::to_string(max_rows) + " are allowed");
    axes.push_back(std::move(axis));
  }
  std::vector<Activations> out;
  out.reserve(rows);
  std::vector<std::size_t> index(axes.size(), 0);
  for (std::size_t r = 0; r < rows; ++r) {
    Activations a;
    for (std::size_t d = 0; d < axes.size(); ++d) a[axes[d].muscle] = axes[d].values[index[d]];
    out.push_back(a);
    // The last axis varies fastest.
    for (std::size_t d = axes.size(); d-- > 0;) {
      if (++index[d] < axes[d].values.size()) break;
      index[d] = 0;
    }
  }
  return out;
}

std::vector<Activations> parse_activation_table(const std::string& source, const std::string& csv,
                                                std::vector<std::string>* warnings) {
  const CsvTable t = read_csv_table(source, csv, "e.g. lca,ia,pca,ct,ta");
  std::vector<std::optional<Muscle>> columns;  // the muscle of each column (none: ignored)
  std::vector<double> scale;        // activation per unit of the column's values
  std::vector<std::string> ignored;
  const std::string header_where = source + " line " + std::to_string(t.header_line);
  PerMuscle<bool> seen;
  for (const std::string& field : t.header) {
    const ColumnHeader h = parse_column_header(field, {});
    const std::optional<Muscle> k = muscle_named(h.name);
    if (!k) {
      ignored.push_back(field);
      columns.push_back(std::nullopt);
      scale.push_back(0.0);
      continue;
    }
    if (!h.unit.empty() && h.unit != "-" && h.unit != "%")
      throw InvalidInput(header_where, "column '" + field + "' has the unit '" + h.unit +
                                           "'; an activation is a fraction in [0, 1] ('-', or '%' for percent)");
    if (seen[*k]) throw InvalidInput(header_where, "column '" + field + "' is given twice");
    seen[*k] = true;
    columns.push_back(k);
    scale.push_back(h.unit == "%" ? 0.01 : 1.0);
  }
  if (ignored.size() == t.header.size())
    throw InvalidInput(header_where, "no column names a muscle (unknown column '" + ignored.front() +
                                         "'; columns: lca, ia, pca, ct, ta, or a_lca, …, a_ta)");
  if (!ignored.empty() && warnings) {
    std::string names;
    for (const std::string& n : ignored) names += (names.empty() ? "'" : ", '") + n + "'";
    warnings->push_back(source + ": column" + (ignored.size() == 1 ? " " : "s ") + names +
                        (ignored.size() == 1 ? " names" : " name") + " no muscle and " +
                        (ignored.size() == 1 ? "is" : "are") + " ignored");
  }
  std::vector<Activations> out;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const std::string where = source + " line " + std::to_string(t.lines[r]);
    Activations a;
    for (std::size_t c = 0; c < columns.size(); ++c) {
      if (!columns[c]) continue;
      const std::string column = where + " column " + to_string(*columns[c]);
      const double v = parse_number(column, t.rows[r][c]) * scale[c];
      require_in_closed(column, v, 0.0, 1.0);
      a[*columns[c]] = v;
    }
    out.push_back(a);
  }
  if (out.empty()) throw InvalidInput(source, "no data rows after the header");
  return out;
}

}  // namespace vfbeam::cli
