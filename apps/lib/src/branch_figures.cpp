#include "vfbeam/cli/branch_figures.hpp"

#include <cmath>
#include <cstdio>

#include "vfbeam/cli/svg_plot.hpp"

namespace vfbeam::cli {

void add_folds(Plot& plot, const BeamSolution& shape, const std::string& name, const std::string& color, bool dashed) {
  PlotSeries left, right;
  left.name = name;
  left.color = right.color = color;
  left.dashed = right.dashed = dashed;
  const NodalFields& n = shape.nodes;
  for (Eigen::Index i = 0; i < n.size(); ++i) {
    left.x.push_back(1e3 * n.x1_m[i]);
    left.y.push_back(1e3 * n.x2_m[i]);
    right.x.push_back(1e3 * n.x1_m[i]);
    right.y.push_back(-1e3 * n.x2_m[i]);
  }
  plot.series.push_back(std::move(left));
  plot.series.push_back(std::move(right));
}

const BranchPoint* branch_point_at(const SweepResult& r, double lambda) {
  for (const BranchPoint& p : r.points)
    if (std::abs(p.lambda - lambda) <= 1e-9) return &p;
  return nullptr;
}

std::string shapes_svg(const Maneuver& m, const SweepResult& r) {
  Plot plot;
  plot.title = m.title;
  plot.xlabel = "x1 along the medial plane, anterior to posterior [mm]";
  plot.ylabel = "x2 [mm] (both folds)";
  plot.equal_aspect = true;
  plot.height_px = 460;
  plot.width_px = 900;
  int k = 0;
  for (double level : m.levels) {
    const BranchPoint* p = branch_point_at(r, m.lambda_of(level));
    if (!p) continue;
    char label[32];
    std::snprintf(label, sizeof label, "%g", level);
    add_folds(plot, p->shape, m.varying + " = " + label + " (" + to_string(p->shape.pattern) + ")", palette(k++));
  }
  return render_svg(plot);
}

std::string moments_svg(const Maneuver& m, const SweepResult& r) {
  Plot plot;
  plot.title = "Induced moments: " + m.title;
  plot.xlabel = m.varying;
  plot.ylabel = "moment [N mm]";
  plot.width_px = 820;
  PlotSeries ta{"M_ta", {}, {}, palette(0)}, muc{"M_muc", {}, {}, palette(1)}, mr{"M_r", {}, {}, palette(2)},
      sum{"M_ta + M_muc + M_r", {}, {}, "#444444", true};
  for (const BranchPoint& p : r.points) {
    const double x = m.level_of(p.lambda);
    ta.x.push_back(x); ta.y.push_back(1e3 * p.section.M_ta_N_m);
    muc.x.push_back(x); muc.y.push_back(1e3 * p.section.M_muc_N_m);
    mr.x.push_back(x); mr.y.push_back(1e3 * p.section.M_r_N_m);
    sum.x.push_back(x); sum.y.push_back(1e3 * (p.section.M_ta_N_m + p.section.M_muc_N_m + p.section.M_r_N_m));
  }
  plot.series = {ta, muc, mr, sum};
  return render_svg(plot);
}

Maneuver sweep_maneuver(const SweepOptions& o) {
  auto act = [](const Activations& a) {
    char b[160];
    std::snprintf(b, sizeof b, "(%g, %g, %g, %g, %g)", a.lca, a.ia, a.pca, a.ct, a.ta);
    return std::string(b);
  };
  Maneuver m;
  m.id = "sweep";
  m.title = "(a_lca, a_ia, a_pca, a_ct, a_ta) from " + act(o.path.start) + " to " + act(o.path.end);
  m.varying = "lambda";
  m.path = o.path;
  m.levels = o.at.empty() ? std::vector<double>{0.0, 1.0} : o.at;
  return m;
}

}  // namespace vfbeam::cli
