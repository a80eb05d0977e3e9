#include "vfbeam/cli/paper.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "vfbeam/solvers/beam/beam_run.hpp"
#include "vfbeam/cli/sweep_output.hpp"

namespace vfbeam::cli {

std::vector<Maneuver> paper_maneuvers() {
  std::vector<Maneuver> m;
  m.push_back({"1_lca_ia", "LCA and IA rising together, other muscles inactive (the paper's Fig. 4)", "a_lca = a_ia",
               {{0, 0, 0, 0, 0}, {1, 1, 0, 0, 0}}, 0.0, 1.0, {0.0, 0.2, 0.4, 0.6, 0.8, 1.0}});
  m.push_back({"2_ta", "TA rising, other muscles inactive (the paper's Fig. 5)", "a_ta",
               {{0, 0, 0, 0, 0}, {0, 0, 0, 0, 1}}, 0.0, 1.0, {0.0, 0.2, 0.4, 0.6, 0.8, 1.0}});
  m.push_back({"3_ta_hourglass", "TA rising slightly at a_lca = a_ia = 0.6 (the paper's Fig. 6)", "a_ta",
               {{0.6, 0.6, 0, 0, 0}, {0.6, 0.6, 0, 0, 0.3}}, 0.0, 0.3, {0.0, 0.05, 0.1, 0.15, 0.2}});
  m.push_back({"4_adductors", "All adductors rising to (a_lca, a_ia, a_ta) = (0.45, 0.45, 0.7) (the paper's Fig. 7)",
               "s (adductors = s * (0.45, 0.45, 0.7))", {{0, 0, 0, 0, 0}, {0.45, 0.45, 0, 0, 0.7}}, 0.0, 1.0,
               {0.0, 0.25, 0.5, 0.75, 1.0}});
  m.push_back({"5_pca", "PCA rising at (a_lca, a_ia, a_ta) = (0.45, 0.45, 0.7) (the paper's Fig. 8)", "a_pca",
               {{0.45, 0.45, 0, 0, 0.7}, {0.45, 0.45, 0.6, 0, 0.7}}, 0.0, 0.6, {0.0, 0.1, 0.2, 0.3, 0.4, 0.6}});
  return m;
}

SweepOptions paper_sweep_options(const Maneuver& m) {
  SweepOptions o;
  o.path = m.path;
  for (double level : m.levels) o.at.push_back(m.lambda_of(level));
  o.engine.max_step = 0.05;
  return o;
}

namespace {

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

}  // namespace

std::vector<ClaimCheck> paper_claims(const std::vector<Maneuver>& maneuvers, const std::vector<SweepResult>& sweeps,
                                     double delta) {
  struct Out {
    std::vector<ClaimCheck> claims;
    const std::vector<SweepResult>& sweeps;
  } out{{}, sweeps};
  auto check = [&](const std::string& claim, bool holds, const std::string& observed) {
    out.claims.push_back({claim, holds, observed});
  };
  auto describe = [&](const BranchPoint* p) {
    if (!p) return std::string("no point");
    return std::string(to_string(p->shape.pattern)) + ", " + to_string(p->shape.curvature) + ", posterior gap " +
           fmt("%.4f", 1e3 * p->shape.posterior_gap_m) + " mm";
  };
  {
    const BranchPoint* p = branch_point_at(out.sweeps[0], maneuvers[0].lambda_of(1.0));
    check("LCA = IA = 1: bowed with the posterior end closed",
          p && p->shape.pattern == Pattern::bowed && p->shape.posterior_gap_m <= delta, describe(p));
  }
  {
    const BranchPoint* p = branch_point_at(out.sweeps[1], maneuvers[1].lambda_of(1.0));
    check("TA = 1: posterior-opening, concave",
          p && p->shape.pattern == Pattern::posterior_opening && p->shape.curvature == Curvature::concave, describe(p));
  }
  {
    const BranchPoint* p = branch_point_at(out.sweeps[2], maneuvers[2].lambda_of(0.1));
    check("LCA = IA = 0.6, TA = 0.1: hourglass", p && p->shape.pattern == Pattern::hourglass, describe(p));
  }
  {
    const BranchPoint* p = branch_point_at(out.sweeps[3], maneuvers[3].lambda_of(1.0));
    check("(0.45, 0.45, 0, 0, 0.7): complete closure", p && p->shape.pattern == Pattern::complete, describe(p));
  }
  {
    const BranchPoint* p1 = branch_point_at(out.sweeps[4], maneuvers[4].lambda_of(0.1));
    const BranchPoint* p2 = branch_point_at(out.sweeps[4], maneuvers[4].lambda_of(0.2));
    auto po_concave = [](const BranchPoint* p) {
      return p && p->shape.pattern == Pattern::posterior_opening && p->shape.curvature == Curvature::concave;
    };
    check("PCA = 0.1 and 0.2 on (0.45, 0.45, 0.7): posterior-opening, concave", po_concave(p1) && po_concave(p2),
          "PCA 0.1: " + describe(p1) + "; PCA 0.2: " + describe(p2));
    bool monotone = true;
    double prev = -1e9, lo = 0, hi = 0;
    for (const BranchPoint& p : out.sweeps[4].points) {
      if (p.activations.pca < 0.1 - 1e-12) continue;
      if (p.shape.posterior_gap_m < prev - 1e-12) monotone = false;
      if (prev == -1e9) lo = p.shape.posterior_gap_m;
      prev = p.shape.posterior_gap_m;
      hi = prev;
    }
    // Judged on the whole branch only: both ends must have been traced.
    const bool ends = branch_point_at(out.sweeps[4], maneuvers[4].lambda_of(0.1)) &&
                      branch_point_at(out.sweeps[4], maneuvers[4].lambda_of(0.6));
    check("PCA rising further from 0.1: the posterior gap grows monotonically", monotone && ends,
          !ends ? std::string("no point at PCA 0.1 or 0.6 (the branch was not traced to its end)") :
          "posterior gap " + fmt("%.4f", 1e3 * lo) + " mm at PCA 0.1 to " + fmt("%.4f", 1e3 * hi) + " mm at PCA 0.6");
  }
  return out.claims;
}

PaperResult run_paper(const CoupledSettings& settings, const std::function<void(const std::string&)>& progress) {
  PaperResult out;
  const double delta = settings.pattern.closure_threshold_m;
  std::string md = "# vfbeam: the paper's Section 4 reproduced\n\n";
  md += "Posture set " + settings.set + ", collision " + (settings.posture.collision ? "on" : "off") + ", beam theta0 = " +
        fmt("%.5f", settings.beam.theta0_rad) + " rad, " + std::to_string(settings.elements) +
        " elements, closure threshold " + fmt("%.3g", 1e3 * delta) + " mm; beam " + to_string(settings.beam.theory) +
        ", foundation " + fmt("%g", settings.beam.foundation_N_per_m2) + " N/m^2, posterior spring " +
        fmt("%g", settings.beam.K_p_N_m_per_rad) + " N m/rad, " + to_string(settings.coupling) + " coupling.\n\n";
  const auto maneuvers = paper_maneuvers();
  for (const Maneuver& m : maneuvers) {
    if (progress) progress("maneuver " + m.id + ": " + m.title);
    const SweepOptions o = paper_sweep_options(m);
    const SweepResult r = run_sweep(settings, o);
    if (r.status != continuation::Status::finished) out.all_converged = false;
    for (const auto& [name, content] : sweep_files(o, r)) out.files[m.id + "/" + name] = content;
    out.files[m.id + "_shapes.svg"] = shapes_svg(m, r);
    out.files[m.id + "_moments.svg"] = moments_svg(m, r);
    md += "## " + m.id + ": " + m.title + "\n\n";
    md += "Continuation: " + std::string(continuation::to_string(r.status)) + ", " + std::to_string(r.points.size()) +
          " points. Figures: `" + m.id + "_shapes.svg`, `" + m.id + "_moments.svg`; data in `" + m.id + "/`.\n\n";
    md += "| " + m.varying + " | strain | theta_G [rad] | pattern | curvature | gap area [mm^2] | max gap [mm] | posterior gap [mm] | M_ta [N mm] | M_muc [N mm] | M_r [N mm] |\n";
    md += "|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (double level : m.levels) {
      const BranchPoint* p = branch_point_at(r, m.lambda_of(level));
      if (!p) { md += "| " + fmt("%g", level) + " | (no point) |||||||||\n"; continue; }
      md += "| " + fmt("%g", level) + " | " + fmt("%.5f", p->posture.strain) + " | " + fmt("%.5f", p->posture.theta_g) + " | " +
            to_string(p->shape.pattern) + " | " + to_string(p->shape.curvature) + " | " + fmt("%.4f", 1e6 * p->shape.gap_area_m2) +
            " | " + fmt("%.4f", 1e3 * p->shape.max_gap_m) + " | " + fmt("%.4f", 1e3 * p->shape.posterior_gap_m) + " | " +
            fmt("%.3f", 1e3 * p->section.M_ta_N_m) + " | " + fmt("%.3f", 1e3 * p->section.M_muc_N_m) + " | " +
            fmt("%.3f", 1e3 * p->section.M_r_N_m) + " |\n";
    }
    md += "\nEvents along the branch:\n\n";
    if (r.events.empty()) md += "- none\n";
    for (const BranchEvent& e : r.events)
      md += "- " + std::string(to_string(e.kind)) + " at " + m.varying + " = " + fmt("%.5f", m.level_of(e.lambda)) +
            (e.detail.empty() ? "" : " (" + e.detail + ")") + "\n";
    md += "\n";
    out.sweeps.push_back(r);
  }

  out.claims = paper_claims(maneuvers, out.sweeps, delta);
  md += "## The paper's claims\n\n| claim | holds | observed |\n|---|---|---|\n";
  for (const ClaimCheck& c : out.claims) md += "| " + c.claim + " | " + (c.holds ? "yes" : "**no**") + " | " + c.observed + " |\n";
  md += "\nPattern rules and thresholds: see the README (\"Shape labels\").\n";
  out.files["summary.md"] = md;
  return out;
}

}  // namespace vfbeam::cli
