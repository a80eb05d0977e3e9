#include "vfbeam/cli/compare.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "vfbeam/cli/svg_plot.hpp"
#include "vfbeam/cli/sweep_output.hpp"
#include "vfbeam/io/result_table.hpp"

namespace vfbeam::cli {
namespace {

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::string level_text(double v) { return fmt("%g", v); }

}  // namespace

std::vector<ModelVariant> compare_models(const CoupledSettings& base, double k_f, double K_p) {
  auto make = [&](const std::string& id, const std::string& title, BeamTheory theory, double foundation, double spring,
                  Coupling coupling) {
    ModelVariant m{id, title, base};
    m.settings.beam.theory = theory;
    m.settings.beam.foundation_N_per_m2 = foundation;
    m.settings.beam.K_p_N_m_per_rad = spring;
    m.settings.coupling = coupling;
    return m;
  };
  const BeamTheory eb = BeamTheory::euler_bernoulli, ti = BeamTheory::timoshenko;
  return {make("paper", "the paper's model (Euler-Bernoulli, one-way)", eb, 0.0, 0.0, Coupling::one_way),
          make("timoshenko", "Timoshenko shear", ti, 0.0, 0.0, Coupling::one_way),
          make("foundation", "connective-tissue foundation k_f = " + fmt("%g", k_f) + " N/m^2", eb, k_f, 0.0,
               Coupling::one_way),
          make("posterior-spring", "posterior spring K_p = " + fmt("%g", K_p) + " N m/rad", eb, 0.0, K_p, Coupling::one_way),
          make("two-way", "two-way coupling", eb, 0.0, 0.0, Coupling::two_way),
          make("combined", "all four: Timoshenko + foundation + posterior spring + two-way", ti, k_f, K_p,
               Coupling::two_way)};
}

std::vector<Maneuver> compare_maneuvers() {
  std::vector<Maneuver> m = paper_maneuvers();
  m.push_back({"6_ct", "CT rising alone, other muscles inactive (the paper's known failure)", "a_ct",
               {{0, 0, 0, 0, 0}, {0, 0, 0, 1, 0}}, 0.0, 1.0, {0.0, 0.25, 0.5, 0.75, 1.0}});
  return m;
}

CompareResult run_compare(const CoupledSettings& base, double k_f, double K_p,
                          const std::function<void(const std::string&)>& progress, const std::function<bool()>& stop) {
  const auto t0 = std::chrono::steady_clock::now();
  CompareResult out;
  out.models = compare_models(base, k_f, K_p);
  const std::vector<Maneuver> maneuvers = compare_maneuvers();
  const double delta = base.pattern.closure_threshold_m;
  // sweeps[model][maneuver]
  std::vector<std::vector<SweepResult>> sweeps(out.models.size());
  for (std::size_t i = 0; i < out.models.size(); ++i) {
    const ModelVariant& model = out.models[i];
    for (const Maneuver& m : maneuvers) {
      const SweepOptions o = paper_sweep_options(m);
      SweepResult r;
      if (stop && stop()) {
        out.interrupted = true;
        r.status = continuation::Status::stopped_by_callback;
        r.message = "interrupted before it started";
      } else {
        if (progress) progress(model.id + ": maneuver " + m.id);
        r = run_sweep(model.settings, o, [&](const Progress&) { return !(stop && stop()); });
        if (r.status == continuation::Status::stopped_by_callback) out.interrupted = true;
      }
      if (r.status != continuation::Status::finished)
        out.unfinished.push_back(model.id + "/" + m.id + ": " + continuation::to_string(r.status) + " (" + r.message + ")");
      for (const auto& [name, content] : sweep_files(o, r)) out.files[model.id + "/" + m.id + "/" + name] = content;
      sweeps[i].push_back(std::move(r));
    }
    out.claims.push_back(paper_claims(maneuvers, sweeps[i], delta));
    // CT alone.
    CtAlone ct;
    const Maneuver& mct = maneuvers.back();
    const BranchPoint* p0 = branch_point_at(sweeps[i].back(), mct.lambda_of(0.0));
    const BranchPoint* p1 = branch_point_at(sweeps[i].back(), mct.lambda_of(1.0));
    if (p0 && p1) {
      ct.traced = true;
      ct.theta_g0_rad = p0->posture.theta_g;
      ct.theta_g1_rad = p1->posture.theta_g;
      ct.xi02_0_m = p0->posture.xi02;
      ct.xi02_1_m = p1->posture.xi02;
      ct.pattern1 = p1->shape.pattern;
      ct.curvature1 = p1->shape.curvature;
      ct.direction = ct.xi02_1_m < ct.xi02_0_m ? "adducted" : "abducted";
    }
    out.ct.push_back(ct);
  }

  // Overlay figures: every maneuver at its last level (and the hourglass level of maneuver 3,
  // the paper's figure), one curve per model.
  for (std::size_t k = 0; k < maneuvers.size(); ++k) {
    const Maneuver& m = maneuvers[k];
    const double level = m.id == "3_ta_hourglass" ? 0.1 : m.levels.back();
    ShapePanels panels(m.title + ": " + m.varying + " = " + level_text(level) + ", one curve per model");
    for (std::size_t i = 0; i < out.models.size(); ++i) {
      const BranchPoint* p = branch_point_at(sweeps[i][k], m.lambda_of(level));
      if (!p) continue;
      panels.add(p->shape, out.models[i].id + " (" + to_string(p->shape.pattern) + ")", palette(static_cast<int>(i)), i == 0);
    }
    out.files[m.id + "_overlay.svg"] = panels.svg();
  }

  // claims.csv, ct_alone.csv, ends.csv.
  std::string claims_csv = "claim,model,holds,observed\n";
  for (std::size_t i = 0; i < out.models.size(); ++i)
    for (const ClaimCheck& c : out.claims[i])
      claims_csv += "\"" + c.claim + "\"," + out.models[i].id + "," + (c.holds ? "yes" : "no") + ",\"" + c.observed + "\"\n";
  out.files["claims.csv"] = claims_csv;
  std::string ct_csv = "model,theta_g_ct0,theta_g_ct1,xi02_ct0,xi02_ct1,pattern_ct1,curvature_ct1,direction\n";
  for (std::size_t i = 0; i < out.models.size(); ++i) {
    const CtAlone& c = out.ct[i];
    if (!c.traced) { ct_csv += out.models[i].id + ",,,,,,,not traced\n"; continue; }
    ct_csv += out.models[i].id + "," + format_double(c.theta_g0_rad) + "," + format_double(c.theta_g1_rad) + "," +
              format_double(c.xi02_0_m) + "," + format_double(c.xi02_1_m) + "," + to_string(c.pattern1) + "," +
              to_string(c.curvature1) + "," + c.direction + "\n";
  }
  out.files["ct_alone.csv"] = ct_csv;
  std::string ends_csv = "maneuver,level,model,pattern,curvature,strain,theta_g,xi02,posterior_gap,max_gap,gap_area,"
                         "contact_length,posterior_reaction\n";
  for (std::size_t k = 0; k < maneuvers.size(); ++k)
    for (double level : maneuvers[k].levels)
      for (std::size_t i = 0; i < out.models.size(); ++i) {
        const BranchPoint* p = branch_point_at(sweeps[i][k], maneuvers[k].lambda_of(level));
        if (!p) continue;
        ends_csv += maneuvers[k].id + "," + format_double(level) + "," + out.models[i].id + "," + to_string(p->shape.pattern) +
                    "," + to_string(p->shape.curvature) + "," + format_double(p->posture.strain) + "," +
                    format_double(p->posture.theta_g) + "," + format_double(p->posture.xi02) + "," +
                    format_double(p->shape.posterior_gap_m) + "," + format_double(p->shape.max_gap_m) + "," +
                    format_double(p->shape.gap_area_m2) + "," + format_double(p->shape.contact.contact_length_m) + "," +
                    format_double(p->shape.posterior_reaction_N) + "\n";
      }
  out.files["levels.csv"] = ends_csv;

  // summary.md
  std::string md = "# vfbeam compare: the paper's claims under the refined models\n\n";
  md += "Posture set " + base.set + ", " + std::to_string(base.elements) + " elements, closure threshold " +
        fmt("%.3g", 1e3 * delta) + " mm. Each maneuver is traced by continuation under each model. Nothing is tuned: "
        "k_f = " + fmt("%g", k_f) + " N/m^2 " +
        (k_f == kCompareFoundation_N_per_m2 ? "(the middle of the 1e3-1e5 range of docs/variants.md §1.2, an assumption)"
                                            : "(given)") +
        " and K_p = " + fmt("%g", K_p) + " N m/rad " +
        (K_p == kComparePosteriorSpring_N_m_per_rad ? "(equal to the paper's anterior K_r, an assumption)" : "(given)") +
        "; the theory and coupling of each model replace the parameter file's; Timoshenko with nu = " +
        fmt("%g", base.beam.poisson) + ", kappa = " + fmt("%.4g", base.beam.shear_correction) + ".\n\n";
  md += "| model | theory | k_f [N/m^2] | K_p [N m/rad] | coupling |\n|---|---|---|---|---|\n";
  for (const ModelVariant& m : out.models)
    md += "| " + m.id + " | " + to_string(m.settings.beam.theory) + " | " + fmt("%g", m.settings.beam.foundation_N_per_m2) +
          " | " + fmt("%g", m.settings.beam.K_p_N_m_per_rad) + " | " + to_string(m.settings.coupling) + " |\n";
  md += "\n## Which of the paper's claims hold\n\n| claim |";
  for (const ModelVariant& m : out.models) md += " " + m.id + " |";
  md += "\n|---|";
  for (std::size_t i = 0; i < out.models.size(); ++i) md += "---|";
  md += "\n";
  for (std::size_t c = 0; c < out.claims[0].size(); ++c) {
    md += "| " + out.claims[0][c].claim + " |";
    for (std::size_t i = 0; i < out.models.size(); ++i) md += out.claims[i][c].holds ? " yes |" : " **no** |";
    md += "\n";
  }
  md += "\nWhat each model gives where a claim is checked (claims.csv has the same):\n\n";
  for (std::size_t c = 0; c < out.claims[0].size(); ++c) {
    md += "- " + out.claims[0][c].claim + "\n";
    for (std::size_t i = 0; i < out.models.size(); ++i)
      md += "  - " + out.models[i].id + ": " + out.claims[i][c].observed + "\n";
  }
  md += "\n## CT alone (a_ct from 0 to 1)\n\nThe paper notes that its model gives adducted, concave folds here, against "
        "clinical observations of abducted, convex folds.\n\n";
  md += "| model | theta_G at CT 0 -> 1 [rad] | xi02 at CT 0 -> 1 [mm] | vocal process | pattern at CT 1 | curvature at CT 1 |\n";
  md += "|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < out.models.size(); ++i) {
    const CtAlone& c = out.ct[i];
    if (!c.traced) { md += "| " + out.models[i].id + " | (not traced) | | | | |\n"; continue; }
    md += "| " + out.models[i].id + " | " + fmt("%.4f", c.theta_g0_rad) + " -> " + fmt("%.4f", c.theta_g1_rad) + " | " +
          fmt("%.3f", 1e3 * c.xi02_0_m) + " -> " + fmt("%.3f", 1e3 * c.xi02_1_m) + " | " + c.direction + " | " +
          to_string(c.pattern1) + " | " + to_string(c.curvature1) + " |\n";
  }
  md += "\n## Figures and data\n\n";
  for (const Maneuver& m : maneuvers) md += "- `" + m.id + "_overlay.svg`: " + m.title + "\n";
  md += "- `claims.csv`, `ct_alone.csv`, `levels.csv` (every model at every level of every maneuver), and "
        "`MODEL/MANEUVER/branch.csv` and `events.csv` for every traced branch.\n";
  if (!out.unfinished.empty()) {
    md += "\n## Branches that did not reach their end\n\n";
    for (const std::string& u : out.unfinished) md += "- " + u + "\n";
  }
  out.files["summary.md"] = md;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace vfbeam::cli
