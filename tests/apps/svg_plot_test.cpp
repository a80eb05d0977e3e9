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

TEST_CASE("boundary labels are placed clear of each other, on a white ground", "[apps]") {
  using namespace vfbeam::cli;
  CategoryMap m;
  m.x = {0.0, 1.0};
  m.y = {0.0, 1.0};
  m.cell = {0, 1, 1, 0};
  m.categories = {"a", "b"};
  // Four curves through the same middle point: labelled at their middles, all would overlap.
  for (int i = 0; i < 4; ++i) {
    CategoryMap::Line l;
    for (int k = 0; k <= 20; ++k) {
      const double t = k / 20.0;
      l.x.push_back(t);
      l.y.push_back(0.5 + (t - 0.5) * (i - 1.5) * 0.5);
    }
    l.label = "open|bowed-" + std::to_string(i);
    m.lines.push_back(l);
  }
  const std::string svg = render_svg(m);
  struct Box { double x0, y0, x1, y1; };
  std::vector<Box> boxes;
  const std::string tag = "<rect class=\"boundary-label-ground\"";
  for (std::size_t at = svg.find(tag); at != std::string::npos; at = svg.find(tag, at + 1)) {
    auto attr = [&](const std::string& name) {
      const std::size_t b = svg.find(" " + name + "=\"", at) + name.size() + 3;
      return std::stod(svg.substr(b, svg.find('"', b) - b));
    };
    const double x = attr("x"), y = attr("y");
    boxes.push_back({x, y, x + attr("width"), y + attr("height")});
  }
  REQUIRE(boxes.size() == 4);
  for (std::size_t i = 0; i < boxes.size(); ++i)
    for (std::size_t j = i + 1; j < boxes.size(); ++j) {
      INFO(i << " and " << j);
      const bool apart = boxes[i].x1 <= boxes[j].x0 || boxes[j].x1 <= boxes[i].x0 || boxes[i].y1 <= boxes[j].y0 ||
                         boxes[j].y1 <= boxes[i].y0;
      CHECK(apart);
    }
}

TEST_CASE("a figure stacks its panels, each on its own scales", "[apps]") {
  using namespace vfbeam::cli;
  Plot top, bottom;
  top.height_px = 300;
  bottom.height_px = 200;
  top.series.push_back(PlotSeries{"a", {0, 1}, {0, 1}});
  bottom.series.push_back(PlotSeries{"b", {0, 1}, {0, 1e-3}});
  const std::string svg = render_svg(Figure{{top, bottom}});
  CHECK(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"640.00\" height=\"500.00\"", 0) == 0);
  CHECK(svg.find("<svg x=\"0\" y=\"0.00\" width=\"640.00\" height=\"300.00\"") != std::string::npos);
  CHECK(svg.find("<svg x=\"0\" y=\"300.00\" width=\"640.00\" height=\"200.00\"") != std::string::npos);
  // Three roots opened, three closed: well nested.
  std::size_t opened = 0, closed = 0;
  for (std::size_t p = svg.find("<svg"); p != std::string::npos; p = svg.find("<svg", p + 1)) ++opened;
  for (std::size_t p = svg.find("</svg>"); p != std::string::npos; p = svg.find("</svg>", p + 1)) ++closed;
  CHECK(opened == 3);
  CHECK(closed == 3);
}
