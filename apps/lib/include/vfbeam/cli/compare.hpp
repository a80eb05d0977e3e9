#pragma once
/// \file compare.hpp
/// `vfbeam compare`: the paper's five maneuvers and CT alone under the paper's model and
/// under each refinement of docs/variants.md (Timoshenko shear, connective-tissue
/// foundation, posterior spring, two-way coupling) and their combination: which of the
/// paper's claims hold under which model, what CT alone gives, overlay figures of the shapes
/// (one curve per model) and summary.md.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "vfbeam/cli/paper.hpp"

namespace vfbeam::cli {

/// The foundation k_f of the comparison unless given [N/m²]: the geometric middle of the
/// range 1e3–1e5 N/m² that docs/variants.md §1.2 calls sensible (an assumption: no
/// measurement of the lateral connective tissue's stiffness is known to us).
inline constexpr double kCompareFoundation_N_per_m2 = 1e4;
/// The posterior spring K_p of the comparison unless given [N·m/rad]: the paper's anterior
/// K_r = 0.05 N·m/rad (an assumption: the vocal process holds the fold's end as stiffly as
/// the anterior commissure holds its own).
inline constexpr double kComparePosteriorSpring_N_m_per_rad = 0.05;

struct ModelVariant {
  std::string id;     ///< column and file name, e.g. "timoshenko"
  std::string title;  ///< in words
  CoupledSettings settings;
};

/// The six models: paper, timoshenko, foundation, posterior-spring, two-way, combined; `base`
/// gives everything else (posture set, mesh, ν, κ, …) and its theory, refinements and coupling
/// are replaced.
std::vector<ModelVariant> compare_models(const CoupledSettings& base, double foundation_N_per_m2,
                                         double posterior_spring_N_m_per_rad);
/// The paper's five maneuvers and CT rising alone from 0 to 1.
std::vector<Maneuver> compare_maneuvers();

/// What CT alone (a_ct 0 → 1, the others 0) gives under one model.
struct CtAlone {
  bool traced = false;       ///< both ends have a branch point
  double theta_g0_rad = 0, theta_g1_rad = 0;  ///< θ_G at a_ct = 0 and 1 [rad]
  double xi02_0_m = 0, xi02_1_m = 0;          ///< vocal-process position ξ02 [m]
  Pattern pattern1 = Pattern::open;
  Curvature curvature1 = Curvature::straight;
  /// "adducted" when ξ02 falls (the vocal process moves toward the midline), else "abducted".
  std::string direction;
};

struct CompareResult {
  std::map<std::string, std::string> files;  ///< relative path → content
  std::vector<ModelVariant> models;
  std::vector<std::vector<ClaimCheck>> claims;  ///< [model][claim]
  std::vector<CtAlone> ct;                      ///< per model
  /// Sweeps that did not finish, as "model/maneuver: status".
  std::vector<std::string> unfinished;
  bool interrupted = false;  ///< `stop` ended the run early
  double seconds = 0;
};

/// Run everything in memory (nothing is written); `progress` receives one line per sweep.
/// `stop`, when given and true, stops the sweep being traced at its next point and skips the
/// rest: those are listed in `unfinished` as interrupted, and the files hold what was traced.
CompareResult run_compare(const CoupledSettings& base, double foundation_N_per_m2, double posterior_spring_N_m_per_rad,
                          const std::function<void(const std::string&)>& progress = {},
                          const std::function<bool()>& stop = {});

}  // namespace vfbeam::cli
