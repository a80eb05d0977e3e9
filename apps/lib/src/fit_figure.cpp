#include "vfbeam/cli/fit_figure.hpp"

#include <cmath>
#include <cstdio>

#include "vfbeam/cli/svg_plot.hpp"

namespace vfbeam::cli {

std::string fit_figure_svg(const GlottisObservation& o, const FitResult& r) {
  constexpr double mm = 1e3;
  Plot p;
  p.title = "vfbeam fit: observed medial edge and fitted half-gap";
  p.xlabel = "x1 [mm] (anterior commissure to vocal process)";
  p.ylabel = "x2 (half-gap) [mm]";
  p.width_px = 900;  // the plot keeps at least two thirds of the width beside the legend
  p.height_px = 480;
  const std::size_t shown = std::min<std::size_t>(r.solutions.size(), 5);
  for (std::size_t s = 0; s < shown; ++s) {
    const FitSolution& f = r.solutions[s];
    PlotSeries line;
    char name[160];
    std::snprintf(name, sizeof name, "%s #%zu (%s, rms %.1f \u00b5m)", s == 0 ? "best fit" : "minimum", s + 1,
                  to_string(f.pattern), f.rms_m * 1e6);
    line.name = std::isfinite(f.rms_m) ? name : (s == 0 ? "best fit" : "minimum #" + std::to_string(s + 1));
    line.color = palette(static_cast<int>(s));
    for (std::size_t i = 0; i < f.band_x1_m.size(); ++i) {
      line.x.push_back(f.band_x1_m[i] * mm);
      line.y.push_back(f.band_gap_m[i] * mm);
    }
    if (s == 0) {
      PlotSeries lo, hi;
      lo.name = "best fit \u00b1 1 \u03c3 (activations)";
      lo.color = hi.color = line.color;
      lo.dashed = hi.dashed = true;
      for (std::size_t i = 0; i < f.band_x1_m.size(); ++i) {
        const double sd = f.band_sigma_m[i];
        lo.x.push_back(f.band_x1_m[i] * mm);
        hi.x.push_back(f.band_x1_m[i] * mm);
        lo.y.push_back((f.band_gap_m[i] - sd) * mm);
        hi.y.push_back((f.band_gap_m[i] + sd) * mm);
      }
      p.series.push_back(lo);
      p.series.push_back(hi);
    }
    p.series.push_back(line);
  }
  if (!o.x1_m.empty()) {
    PlotSeries obs;
    obs.name = "observed";
    obs.color = "#000000";
    obs.line = false;
    for (std::size_t i = 0; i < o.x1_m.size(); ++i) {
      obs.x.push_back(o.x1_m[i] * mm);
      obs.y.push_back(o.x2_m[i] * mm);
    }
    p.series.push_back(obs);
  }
  return render_svg(p);
}

}  // namespace vfbeam::cli
