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
    if (continuation::same_parameter(p.lambda, lambda)) return &p;
  return nullptr;
}

std::string activations_label(const ActivationPath& path, double lambda, Pattern pattern) {
  const Activations a = path.at(lambda);
  // Muscles with the same value all along the path are the maneuver's setting, not its label;
  // muscles that vary alike are named together (a_lca = a_ia = 0.75).
  std::string label;
  std::vector<bool> done(5, false);
  for (int k = 0; k < 5; ++k) {
    if (done[static_cast<std::size_t>(k)] || path.start.muscle(k) == path.end.muscle(k)) continue;
    std::string names = std::string("a_") + kMuscleNames[k];
    for (int j = k + 1; j < 5; ++j)
      if (!done[static_cast<std::size_t>(j)] && path.start.muscle(j) == path.start.muscle(k) &&
          path.end.muscle(j) == path.end.muscle(k)) {
        names += std::string(" = a_") + kMuscleNames[j];
        done[static_cast<std::size_t>(j)] = true;
      }
    char value[32];
    std::snprintf(value, sizeof value, "%.4g", a.muscle(k));
    label += (label.empty() ? "" : ", ") + names + " = " + value;
  }
  return label + " (" + to_string(pattern) + ")";
}

void add_half_gap(Plot& plot, const BeamSolution& shape, const std::string& name, const std::string& color, bool dashed) {
  PlotSeries s;
  s.name = name;
  s.color = color;
  s.dashed = dashed;
  const NodalFields& n = shape.nodes;
  for (Eigen::Index i = 0; i < n.size(); ++i) {
    s.x.push_back(1e3 * n.x1_m[i]);
    s.y.push_back(1e6 * n.x2_m[i]);
  }
  plot.series.push_back(std::move(s));
}

ShapePanels::ShapePanels(const std::string& title) {
  folds.title = title;
  folds.xlabel = "x1 along the medial plane, anterior to posterior [mm]";
  folds.ylabel = "x2 [mm] (both folds)";
  folds.equal_aspect = true;
  folds.height_px = 420;
  folds.width_px = 900;
  gap.title = "Half-gap of the left fold, on its own scale (below 0: overlap the contact penalty allows)";
  gap.xlabel = folds.xlabel;
  gap.ylabel = "half-gap x2 [\u00b5m]";
  gap.height_px = 360;
  gap.width_px = 900;
}

void ShapePanels::add(const BeamSolution& shape, const std::string& name, const std::string& color, bool dashed) {
  add_folds(folds, shape, name, color, dashed);
  add_half_gap(gap, shape, name, color, dashed);
}

std::string ShapePanels::svg() const {
  Figure f{{folds, gap}};
  if (!gap.series.empty()) {  // the midline
    const PlotSeries& any = gap.series.front();
    f.panels[1].series.push_back(PlotSeries{"", {any.x.front(), any.x.back()}, {0.0, 0.0}, "#999999", true});
  }
  return render_svg(f);
}

std::string shapes_svg(const Maneuver& m, const SweepResult& r) {
  ShapePanels panels(m.title);
  int k = 0;
  for (double level : m.levels) {
    const BranchPoint* p = branch_point_at(r, m.lambda_of(level));
    if (!p) continue;
    panels.add(p->shape, activations_label(m.path, p->lambda, p->shape.pattern), palette(k++));
  }
  return panels.svg();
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
