#pragma once
/// \file svg_plot.hpp
/// Small, dependency-free SVG plots: a line plot (axes with ticks, labelled series, a legend)
/// and a map of categories on a 2-D grid.
#include <string>
#include <vector>

namespace vfbeam::cli {

struct PlotSeries {
  std::string name;          ///< legend text; empty: not in the legend
  std::vector<double> x, y;
  std::string color = "#1f77b4";
  bool dashed = false;
  bool markers = false;      ///< a circle at every point
  bool line = true;          ///< the polyline through the points (false: markers alone)
};

struct Plot {
  std::string title, xlabel, ylabel;
  std::vector<PlotSeries> series;
  bool equal_aspect = false;  ///< same scale on both axes (glottal shapes)
  double width_px = 640, height_px = 420;
};

/// Deterministic SVG text of the plot.
std::string render_svg(const Plot& plot);

/// Plots stacked top to bottom in one figure, each on its own scales (e.g. the glottal shape at
/// equal aspect above the half-gap on a scale of its own), as nested SVG viewports.
struct Figure {
  std::vector<Plot> panels;
};
std::string render_svg(const Figure& figure);

/// Categories on a regular 2-D grid (e.g. the glottal pattern over two activations): one
/// coloured cell per grid point, with a legend.
struct CategoryMap {
  std::string title, xlabel, ylabel;
  std::vector<double> x, y;             ///< cell centres along each axis, strictly increasing (≥ 2 each)
  std::vector<int> cell;                ///< category of the cell at (x[i], y[j]) in cell[j·x.size() + i]; −1: none
  std::vector<std::string> categories;  ///< legend names; category k has palette(k)
  std::string none_name = "not converged";  ///< legend name of −1 cells (shown when any is present)
  /// Curves drawn over the cells (e.g. traced boundaries), in the axes' units, each with a
  /// label written at its middle point.
  struct Line {
    std::vector<double> x, y;
    std::string label;
  };
  std::vector<Line> lines;
  double width_px = 640, height_px = 480;
};

/// Deterministic SVG text of the map. Throws std::invalid_argument if the sizes do not match.
std::string render_svg(const CategoryMap& map);

/// A colour from a fixed palette.
const char* palette(int i);

}  // namespace vfbeam::cli
