#include "vfbeam/cli/batch_output.hpp"

#include <algorithm>
#include <cstdio>
#include <map>

#include "vfbeam/cli/activation_path.hpp"
#include "vfbeam/solvers/beam/beam_run.hpp"
#include "vfbeam/io/result_table.hpp"
#include "vfbeam/cli/svg_plot.hpp"
#include "vfbeam/cli/sweep_output.hpp"
#include "vfbeam/core/invalid_input.hpp"

namespace vfbeam::cli {

std::string batch_csv(const BatchResult& r) { return batch_table(r).to_csv(); }

nlohmann::json batch_summary_json(const BatchResult& r, const std::string& file) {
  nlohmann::json patterns = nlohmann::json::object(), statuses = nlohmann::json::object();
  for (const BatchRow& row : r.rows) {
    const std::string st = to_string(row.status);
    statuses[st] = statuses.value(st, 0) + 1;
    if (!succeeded(row.status)) continue;
    const std::string p = to_string(row.shape.pattern);
    patterns[p] = patterns.value(p, 0) + 1;
  }
  nlohmann::json j;
  j["rows"] = r.rows.size();
  j["succeeded"] = r.succeeded;
  j["not_converged"] = r.rows.size() - r.succeeded;
  j["threads"] = r.threads;
  j["seconds"] = r.seconds;
  j["patterns"] = patterns;
  j["statuses"] = statuses;
  if (!file.empty()) j["file"] = file;
  return j;
}

namespace {

std::vector<double> distinct_sorted(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}


}  // namespace

MapAxes pattern_map_axes(const std::string& option, const std::vector<Activations>& rows) {
  // Group the varying muscles by their column of values.
  std::vector<std::vector<Muscle>> groups;
  MapAxes axes;
  for (Muscle k : kMuscles) {
    bool varies = false;
    for (const Activations& a : rows) varies = varies || a[k] != rows.front()[k];
    if (!varies) {
      axes.fixed_muscles.push_back(k);
      continue;
    }
    bool placed = false;
    for (auto& g : groups) {
      bool same = true;
      for (const Activations& a : rows) same = same && a[k] == a[g.front()];
      if (same) {
        g.push_back(k);
        placed = true;
        break;
      }
    }
    if (!placed) groups.push_back({k});
  }
  if (groups.size() != 2)
    throw InvalidInput(option, "the rows vary " + std::to_string(groups.size()) +
                                   (groups.size() == 1 ? " activation" : " activations") + " independently, but a map needs exactly 2 (a 2-D grid, e.g. "
                                   "--grid lca=0:1:11,ta=0:1:11)");
  axes.y_muscles = groups[0];
  axes.x_muscles = groups[1];
  std::vector<double> xs, ys;
  for (const Activations& a : rows) {
    xs.push_back(a[axes.x_muscles.front()]);
    ys.push_back(a[axes.y_muscles.front()]);
  }
  axes.x = distinct_sorted(xs);
  axes.y = distinct_sorted(ys);
  std::map<std::pair<double, double>, int> seen;
  for (std::size_t i = 0; i < rows.size(); ++i) ++seen[{xs[i], ys[i]}];
  const bool full = seen.size() == axes.x.size() * axes.y.size() && seen.size() == rows.size();
  if (!full)
    throw InvalidInput(option, "the " + std::to_string(rows.size()) + " rows are not every combination of the " +
                                   std::to_string(axes.x.size()) + " values of " + axis_label(axes.x_muscles) +
                                   " and the " + std::to_string(axes.y.size()) + " values of " +
                                   axis_label(axes.y_muscles) + " exactly once, which a map needs");
  return axes;
}

std::string axis_label(const std::vector<Muscle>& muscles) {
  std::string s;
  for (Muscle k : muscles) s += (s.empty() ? "a_" : " = a_") + std::string(to_string(k));
  return s;
}

CategoryMap pattern_category_map(const std::vector<double>& x, const std::vector<double>& y,
                                 const std::vector<Muscle>& x_muscles, const std::vector<Muscle>& y_muscles) {
  CategoryMap m;
  m.x = x;
  m.y = y;
  m.xlabel = axis_label(x_muscles);
  m.ylabel = axis_label(y_muscles);
  for (Pattern p : {Pattern::complete, Pattern::hourglass, Pattern::bowed, Pattern::posterior_opening, Pattern::open})
    m.categories.push_back(to_string(p));
  m.cell.assign(x.size() * y.size(), -1);
  return m;
}

std::string fixed_activations_text(const std::vector<Muscle>& muscles, const Activations& a) {
  std::string text;
  for (Muscle k : muscles) {
    char value[32];
    std::snprintf(value, sizeof value, "%.4g", a[k]);
    text += ", a_" + std::string(to_string(k)) + " = " + value;
  }
  return text;
}

std::string pattern_map_svg(const BatchResult& r, const MapAxes& axes, const std::string& set) {
  CategoryMap m = pattern_category_map(axes.x, axes.y, axes.x_muscles, axes.y_muscles);
  for (const BatchRow& row : r.rows) {
    const double xv = row.activations[axes.x_muscles.front()];
    const double yv = row.activations[axes.y_muscles.front()];
    const auto i = static_cast<std::size_t>(std::lower_bound(m.x.begin(), m.x.end(), xv) - m.x.begin());
    const auto j = static_cast<std::size_t>(std::lower_bound(m.y.begin(), m.y.end(), yv) - m.y.begin());
    if (succeeded(row.status)) m.cell[j * m.x.size() + i] = static_cast<int>(row.shape.pattern);
  }
  m.title = "Glottal pattern (" + set + fixed_activations_text(axes.fixed_muscles, r.rows.front().activations) + ")";
  return render_svg(m);
}

}  // namespace vfbeam::cli
