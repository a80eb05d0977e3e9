#include "vfbeam/cli/boundaries_output.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <vector>

#include "vfbeam/cli/activation_path.hpp"
#include "vfbeam/cli/batch_output.hpp"
#include "vfbeam/cli/csv_table.hpp"
#include "vfbeam/cli/number_parse.hpp"
#include "vfbeam/cli/svg_plot.hpp"
#include "vfbeam/core/invalid_input.hpp"
#include "vfbeam/io/result_table.hpp"

namespace vfbeam::cli {

std::vector<Muscle> parse_muscle_list(const std::string& option, const std::string& text) {
  std::vector<Muscle> out;
  std::stringstream ss(text);
  for (std::string key; std::getline(ss, key, ',');) {
    const std::optional<Muscle> k = muscle_named(trimmed_field(key));
    if (!k) throw InvalidInput(option, "'" + key + "' is not a muscle (lca, ia, pca, ct, ta)");
    for (Muscle m : out)
      if (m == *k) throw InvalidInput(option, "names '" + key + "' twice");
    out.push_back(*k);
  }
  if (out.empty()) throw InvalidInput(option, "must name at least one muscle (lca, ia, pca, ct, ta)");
  return out;
}

std::pair<double, double> parse_range(const std::string& option, const std::string& text) {
  const std::size_t colon = text.find(':');
  if (colon == std::string::npos) throw InvalidInput(option, "'" + text + "' is not a range A:B");
  const double a = parse_number_in(option, text.substr(0, colon), 0.0, 1.0);
  const double b = parse_number_in(option, text.substr(colon + 1), 0.0, 1.0);
  if (!(a < b)) throw InvalidInput(option, "'" + text + "': the range A:B needs A < B");
  return {a, b};
}


std::string boundaries_csv(const BoundaryResult& r) {
  std::string csv = "curve,index,a_x,a_y,from,to,indicator\n";
  for (std::size_t c = 0; c < r.curves.size(); ++c) {
    const BoundaryCurve& curve = r.curves[c];
    for (std::size_t k = 0; k < curve.points.size(); ++k)
      csv += std::to_string(c) + "," + std::to_string(k) + "," + format_double(curve.points[k].a_x) + "," +
             format_double(curve.points[k].a_y) + "," + to_string(curve.from) + "," + to_string(curve.to) + "," +
             to_string(curve.indicator) + "\n";
  }
  return csv;
}

std::string boundaries_map_svg(const BoundaryResult& r, const BoundaryOptions& o, const std::string& set) {
  CategoryMap m = pattern_category_map(r.grid_x, r.grid_y, o.x_muscles, o.y_muscles);
  m.cell = r.grid_pattern;
  m.cell.resize(r.grid_x.size() * r.grid_y.size(), -1);  // an interrupted grid: the cells not solved are blank
  std::vector<Muscle> fixed;
  for (Muscle k : kMuscles)
    if (std::find(o.x_muscles.begin(), o.x_muscles.end(), k) == o.x_muscles.end() &&
        std::find(o.y_muscles.begin(), o.y_muscles.end(), k) == o.y_muscles.end())
      fixed.push_back(k);
  m.title = "Pattern boundaries (" + set + fixed_activations_text(fixed, o.fixed) + ") over the coarse grid";
  // Each pair of patterns is labelled once, on its longest curve (short pieces meet at junctions).
  auto pair_key = [](const BoundaryCurve& c) {
    const int a = static_cast<int>(c.from), b = static_cast<int>(c.to);
    return std::min(a, b) * 16 + std::max(a, b);
  };
  auto length = [](const BoundaryCurve& c) {
    double len = 0;
    for (std::size_t k = 1; k < c.points.size(); ++k)
      len += std::hypot(c.points[k].a_x - c.points[k - 1].a_x, c.points[k].a_y - c.points[k - 1].a_y);
    return len;
  };
  std::vector<double> lengths;
  for (const BoundaryCurve& c : r.curves) lengths.push_back(length(c));
  std::map<int, std::size_t> longest;
  for (std::size_t i = 0; i < r.curves.size(); ++i) {
    const auto it = longest.find(pair_key(r.curves[i]));
    if (it == longest.end() || lengths[i] > lengths[it->second]) longest[pair_key(r.curves[i])] = i;
  }
  for (std::size_t i = 0; i < r.curves.size(); ++i) {
    const BoundaryCurve& c = r.curves[i];
    CategoryMap::Line line;
    for (const BoundaryPoint& p : c.points) {
      line.x.push_back(p.a_x);
      line.y.push_back(p.a_y);
    }
    if (longest[pair_key(c)] == i) line.label = std::string(to_string(c.from)) + "|" + to_string(c.to);
    m.lines.push_back(std::move(line));
  }
  return render_svg(m);
}

nlohmann::json boundaries_summary_json(const BoundaryResult& r, const BoundaryOptions& o) {
  nlohmann::json j;
  j["status"] = to_string(r.status);
  j["message"] = r.message;
  std::size_t points = 0;
  nlohmann::json curves = nlohmann::json::array();
  for (std::size_t c = 0; c < r.curves.size(); ++c) {
    const BoundaryCurve& curve = r.curves[c];
    points += curve.points.size();
    curves.push_back({{"curve", c},
                      {"indicator", to_string(curve.indicator)},
                      {"from", to_string(curve.from)},
                      {"to", to_string(curve.to)},
                      {"points", curve.points.size()},
                      {"closed", curve.closed},
                      {"ends", ends_text(curve)}});
  }
  j["curves"] = r.curves.size();
  j["points"] = points;
  // A linearisation is one Newton step, a point solve several: counting each as a solve is
  // the conservative comparison with a grid of point solves.
  j["solves"] = r.point_solves + r.linearizations;
  j["point_solves"] = r.point_solves;
  j["linearizations"] = r.linearizations;
  j["residual_evaluations"] = r.residual_evaluations;
  j["seconds"] = r.seconds;
  j["x"] = {{"muscles", axis_label(o.x_muscles)}, {"range", {o.x_min, o.x_max}}};
  j["y"] = {{"muscles", axis_label(o.y_muscles)}, {"range", {o.y_min, o.y_max}}};
  j["coarse"] = o.coarse;
  j["resolution"] = o.resolution;
  j["curve_list"] = curves;
  return j;
}

}  // namespace vfbeam::cli
