#pragma once
// Shared set-up for the beam tests: a configured HermiteBeam for given load and mesh.
#include <algorithm>
#include <cmath>
#include <memory>

#include <Eigen/Dense>

#include "vfbeam/core/beam_parameters.hpp"
#include "vfbeam/core/section.hpp"
#include "vfbeam/solvers/beam/beam_solution.hpp"
#include "vfbeam/solvers/beam/beam_solver.hpp"
#include "vfbeam/solvers/beam/hermite_beam.hpp"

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

/// Central differences at u: the largest relative error of the Jacobian's columns against the
/// residual's differences, and of the residual against the energy's differences.
struct FiniteDifferenceErrors {
  double jacobian = 0, gradient = 0;
};
inline FiniteDifferenceErrors finite_difference_errors(const HermiteBeam& beam, const Eigen::VectorXd& u) {
  const int n = beam.unknowns();
  Eigen::VectorXd r(n), rp(n), rm(n);
  beam.residual(u, r);
  Eigen::SparseMatrix<double> J = beam.stiffness();
  beam.jacobian(u, J);
  const Eigen::MatrixXd Jd(J);
  FiniteDifferenceErrors e;
  for (int j = 0; j < n; ++j) {
    const double h = 1e-6 * std::max(1e-5, std::abs(u[j]));
    Eigen::VectorXd up = u, um = u;
    up[j] += h;
    um[j] -= h;
    beam.residual(up, rp);
    beam.residual(um, rm);
    const Eigen::VectorXd col = (rp - rm) / (2 * h);
    e.jacobian = std::max(e.jacobian, (col - Jd.col(j)).cwiseAbs().maxCoeff() / Jd.col(j).cwiseAbs().maxCoeff());
    const double gfd = (beam.energy(up) - beam.energy(um)) / (2 * h);
    e.gradient = std::max(e.gradient, std::abs(gfd - r[j]) / (std::abs(r[j]) + 1e-3 * r.cwiseAbs().maxCoeff()));
  }
  return e;
}

/// A state 1 % away from u (each unknown scaled by 1 + 0.01 sin 5i): off the equilibrium, for
/// derivative checks that exercise every term of the residual.
inline Eigen::VectorXd perturbed(const Eigen::VectorXd& u) {
  Eigen::VectorXd v = u;
  for (int i = 0; i < v.size(); ++i) v[i] *= 1.0 + 0.01 * std::sin(5.0 * i);
  return v;
}

// Loads of the reference file (bowed without contact, TA = 1 with contact, hourglass).
inline constexpr BeamLoad kBowedLoad{-0.07556, 0.03964, 0.0};
inline constexpr BeamLoad kTaLoad{-0.36849, 0.18333, 1.0};
inline constexpr BeamLoad kHourglassLoad{-0.23563, 0.00929, 0.2};

}  // namespace vfbeam::test
