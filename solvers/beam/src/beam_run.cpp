#include "vfbeam/solvers/beam/beam_run.hpp"

#include <cmath>

#include "vfbeam/core/invalid_input.hpp"
#include "vfbeam/core/warnings.hpp"

namespace vfbeam {

BeamResult run_beam(const BeamOptions& in) {
  in.params.validate();
  in.load.validate();
  in.pattern.validate();
  in.solver.validate();
  require_in_closed("elements", in.elements, 1, kMaxBeamElements);
  if (in.accuracy_m != 0) require_in_closed("accuracy_m", in.accuracy_m, kMinAccuracy_m, kMaxAccuracy_m);
  BeamResult out;
  int elements = in.elements;
  for (;;) {
    HermiteBeam beam(elements, in.anterior);
    beam.set_problem(in.params, in.load);
    out.section = beam.section();
    BeamSolver solver(in.solver);
    out.result = solver.solve(beam);
    out.solution = postprocess(beam, out.section, out.result.u, in.pattern);
    out.elements = elements;
    if (!succeeded(out.result.status)) break;
    out.discretisation = estimate_discretisation_error(in.params, in.load, in.anterior, elements, out.result.u, in.solver);
    out.solution.discretisation_error_m = out.discretisation.error_m;
    if (in.accuracy_m == 0) break;
    const int next = elements_for_accuracy(in.accuracy_m, elements, out.discretisation);
    if (next == elements) break;  // met, not estimable, or at the finest mesh
    elements = next;
  }
  if (in.accuracy_m != 0 && !(out.discretisation.error_m <= in.accuracy_m))
    out.solution.warnings.push_back("the discretisation error's estimate " + format_value(out.discretisation.error_m) +
                                    " m is above the accuracy asked for, " + format_value(in.accuracy_m) + " m, on " +
                                    std::to_string(elements) + " elements");
  return out;
}

}  // namespace vfbeam
