#include "vfbeam/solvers/beam/discretisation_error.hpp"

#include <algorithm>
#include <cmath>

#include "vfbeam/solvers/beam/beam_solution.hpp"

namespace vfbeam {

int discretisation_order(BeamTheory theory) { return theory == BeamTheory::timoshenko ? 2 : 4; }

DiscretisationEstimate estimate_discretisation_error(const BeamParameters& params, const BeamLoad& load,
                                                     AnteriorCondition anterior, int elements, const Eigen::VectorXd& u,
                                                     const BeamSolverOptions& solver) {
  DiscretisationEstimate e;
  e.elements = elements;
  e.coarse_elements = elements / 2;
  e.order = discretisation_order(params.theory);
  if (e.coarse_elements < 1) return e;
  HermiteBeam fine(elements, anterior), coarse(e.coarse_elements, anterior);
  fine.set_problem(params, load);
  coarse.set_problem(params, load);
  const SectionProperties& s = fine.section();
  const double L = fine.length_m();
  const int nc = e.coarse_elements;
  auto node_x = [&](int k) { return k == nc ? L : L * k / nc; };
  BeamSolver solver_c(solver);
  // From the solver's own start, not from the solution's nodal values: those can already meet
  // the coarse mesh's residual tolerance, which would report the solve's tolerance, not the
  // mesh's error.
  const BeamSolverResult r = solver_c.solve(coarse);
  e.coarse_status = r.status;
  if (!succeeded(r.status)) return e;
  double diff = 0;
  for (int k = 0; k <= nc; ++k) {
    const double x = node_x(k);
    diff = std::max(diff, std::abs(evaluate_at(fine, s, u, x).x2_m - evaluate_at(coarse, coarse.section(), r.u, x).x2_m));
  }
  e.error_m = diff / (std::pow(static_cast<double>(elements) / nc, e.order) - 1.0);
  return e;
}

int elements_for_accuracy(double accuracy_m, int elements, const DiscretisationEstimate& estimate) {
  if (!std::isfinite(estimate.error_m) || estimate.error_m <= accuracy_m) return elements;
  const double factor = std::pow(estimate.error_m / accuracy_m, 1.0 / estimate.order) * 1.2;
  const double n = std::ceil(elements * std::max(factor, 1.25));
  return static_cast<int>(std::min<double>(n, kMaxBeamElements));
}

int elements_for_accuracy(double accuracy_m, int elements, double error_m, BeamTheory theory) {
  DiscretisationEstimate e;
  e.error_m = error_m;
  e.order = discretisation_order(theory);
  e.elements = elements;
  return elements_for_accuracy(accuracy_m, elements, e);
}

}  // namespace vfbeam
