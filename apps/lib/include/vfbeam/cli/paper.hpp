#pragma once
/// \file paper.hpp
/// The main job: the five maneuvers of the paper's Section 4 (docs/coupling.md §2), each traced
/// by continuation, with figures of glottal shapes and induced moments, CSV data, and a
/// summary.md table of patterns per level with the paper's claims checked.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "vfbeam/cli/branch_figures.hpp"
#include "vfbeam/solvers/coupled/coupled_branch.hpp"

namespace vfbeam::cli {

/// The five maneuvers with their activation levels.
std::vector<Maneuver> paper_maneuvers();
/// The sweep that traces maneuver m: its path, a point at every level, steps of at most 0.05.
SweepOptions paper_sweep_options(const Maneuver& m);

struct ClaimCheck {
  std::string claim;
  bool holds = false;
  std::string observed;
};

struct PaperResult {
  std::map<std::string, std::string> files;  ///< relative path → content
  std::vector<ClaimCheck> claims;
  std::vector<SweepResult> sweeps;            ///< one per maneuver, in order
  bool all_converged = true;
};

/// The paper's five Section 4 claims checked on the traced branches of `maneuvers` (the first
/// five of paper_maneuvers(), in order) with closure threshold delta [m]; a branch without the
/// point a claim needs makes the claim fail ("no point").
std::vector<ClaimCheck> paper_claims(const std::vector<Maneuver>& maneuvers, const std::vector<SweepResult>& sweeps,
                                     double delta);

/// Run everything in memory (nothing is written). `progress` receives one line per stage.
PaperResult run_paper(const CoupledSettings& settings, const std::function<void(const std::string&)>& progress = {});

}  // namespace vfbeam::cli
