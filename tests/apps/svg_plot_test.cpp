// Axis labels of the SVG figures: every tick label is the value at its tick, so the labels
// of an axis are an exact linear function of their pixel positions.
#include <catch2/catch.hpp>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include "vfbeam/cli/svg_plot.hpp"

using namespace vfbeam::cli;

namespace {

/// (pixel position along the axis, label value) of the numeric labels of one axis: the x axis
/// labels share a y coordinate and are centred; the y axis labels share an x and end there.
std::map<std::string, std::vector<std::pair<double, double>>> axis_labels(const std::string& svg) {
  std::map<std::string, std::vector<std::pair<double, double>>> axes;
  const std::regex text(R"re(<text x="([-0-9.]+)" y="([-0-9.]+)" text-anchor="(middle|end)">(-?[0-9]+(\.[0-9]+)?)</text>)re");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), text); it != std::sregex_iterator(); ++it) {
    const std::smatch& m = *it;
    const bool x_axis = m[3] == "middle";
    const std::string key = x_axis ? "x@" + m[2].str() : "y@" + m[1].str();
    axes[key].push_back({std::stod(x_axis ? m[1].str() : m[2].str()), std::stod(m[4].str())});
  }
  return axes;
}

void check_linear(const std::string& svg) {
  int checked = 0;
  for (const auto& [axis, labels] : axis_labels(svg)) {
    if (labels.size() < 3) continue;
    INFO(axis);
    const auto [p0, v0] = labels.front();
    const auto [p1, v1] = labels[1];
    for (const auto& [p, v] : labels) {
      const double expected = v0 + (v1 - v0) * (p - p0) / (p1 - p0);
      CHECK(v == Approx(expected).margin(1e-3 * std::abs(v1 - v0)));
    }
    ++checked;
  }
  CHECK(checked == 2);
}

}  // namespace

TEST_CASE("tick labels are the values at their ticks, whatever the step", "[apps]") {
  // Ranges whose tick steps are 2.5, 0.25, 0.5 and 2.5e-4.
  for (const auto& [xmax, ymax] : std::vector<std::pair<double, double>>{{15.0, 1.5}, {1.5, 3.0}, {1.5e-3, 12.0}}) {
    INFO("x to " << xmax << ", y to " << ymax);
    Plot p;
    p.title = "t";
    p.series.push_back({"s", {0.0, xmax}, {0.0, ymax}});
    check_linear(render_svg(p));
  }
  CategoryMap m;
  m.x = {0.0, 0.5, 1.0};
  m.y = {0.0, 0.5, 1.0};
  m.cell = {0, 0, 1, 0, 1, 1, 1, 1, 1};
  m.categories = {"open", "complete"};
  check_linear(render_svg(m));
}
