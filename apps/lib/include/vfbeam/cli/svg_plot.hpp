#pragma once
/// \file svg_plot.hpp
/// A small, dependency-free SVG line plot: axes with ticks, labelled series, a legend.
#include <string>
#include <vector>

namespace vfbeam::cli {

struct PlotSeries {
  std::string name;          ///< legend text; empty: not in the legend
  std::vector<double> x, y;
  std::string color = "#1f77b4";
  bool dashed = false;
  bool markers = false;      ///< a circle at every point
};

struct Plot {
  std::string title, xlabel, ylabel;
  std::vector<PlotSeries> series;
  bool equal_aspect = false;  ///< same scale on both axes (glottal shapes)
  double width_px = 640, height_px = 420;
};

/// Deterministic SVG text of the plot.
std::string render_svg(const Plot& plot);

/// A colour from a fixed palette.
const char* palette(int i);

}  // namespace vfbeam::cli
