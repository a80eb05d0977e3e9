#pragma once
// Shared set-up for the beam tests: a configured HermiteBeam for given load and mesh.
#include <memory>

#include "vfbeam/core/beam_parameters.hpp"
#include "vfbeam/core/section.hpp"
#include "vfbeam/solvers/beam_solution.hpp"
#include "vfbeam/solvers/beam_solver.hpp"
#include "vfbeam/solvers/hermite_beam.hpp"

namespace vfbeam::test {

struct SolvedBeam {
  BeamParameters params;
  BeamLoad load;
  SectionProperties section;
  std::unique_ptr<HermiteBeam> beam;
  BeamSolverResult result;
};

inline SolvedBeam solve_beam(const BeamLoad& load, int elements,
                             AnteriorCondition anterior = AnteriorCondition::full,
                             BeamParameters params = {}, BeamSolverOptions options = {}) {
  SolvedBeam s;
  s.params = params;
  s.load = load;
  s.section = compute_section(params, load);
  s.beam = std::make_unique<HermiteBeam>(elements, anterior);
  s.beam->set_problem_with_section(params, s.section, load);
  BeamSolver solver(options);
  s.result = solver.solve(*s.beam);
  return s;
}

// Loads of the reference file (bowed without contact, TA = 1 with contact, hourglass).
inline constexpr BeamLoad kBowedLoad{-0.07556, 0.03964, 0.0};
inline constexpr BeamLoad kTaLoad{-0.36849, 0.18333, 1.0};
inline constexpr BeamLoad kHourglassLoad{-0.23563, 0.00929, 0.2};

}  // namespace vfbeam::test
