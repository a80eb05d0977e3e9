// The discretisation error's estimate (discretisation_error.hpp) against the error measured
// from a solution on a mesh 32 times finer: the Euler–Bernoulli element's nodal order 4 and the
// Timoshenko element's order 2, with contact; the mesh chosen for an accuracy meets it.
#include <catch2/catch.hpp>
#include <cmath>

#include "vfbeam/solvers/beam/beam_run.hpp"

using namespace vfbeam;

namespace {

BeamOptions case_input(BeamTheory theory, const BeamLoad& load, int elements) {
  BeamOptions in;
  in.params.theory = theory;
  in.load = load;
  in.elements = elements;
  return in;
}

/// The largest |x2 − x2_ref| at the nodes of `out`, x2_ref from the reference solution.
double true_error(const BeamOptions& ref_in, const BeamResult& ref, const BeamResult& out) {
  HermiteBeam fine(ref.elements, ref_in.anterior);
  fine.set_problem(ref_in.params, ref_in.load);
  double e = 0;
  for (Eigen::Index k = 0; k < out.solution.nodes.x_m.size(); ++k) {
    const double x = out.solution.nodes.x_m[k];
    e = std::max(e, std::abs(out.solution.nodes.x2_m[k] - evaluate_at(fine, ref.section, ref.result.u, x).x2_m));
  }
  return e;
}

}  // namespace

TEST_CASE("the discretisation error's estimate follows the measured error with the elements' order", "[solvers]") {
  struct Case {
    const char* name;
    BeamTheory theory;
    BeamLoad load;
  };
  // Both with the fold in contact along part of its length.
  const Case cases[] = {{"Euler-Bernoulli, bowed in contact", BeamTheory::euler_bernoulli, {-0.2, 0.0, 0.5}},
                        {"Timoshenko, long contact", BeamTheory::timoshenko, {-0.2, 0.02, 0.3}}};
  for (const Case& c : cases) {
    INFO(c.name);
    const BeamOptions ref_in = case_input(c.theory, c.load, 3200);
    const BeamResult ref = run_beam(ref_in);
    REQUIRE(succeeded(ref.result.status));
    CHECK(ref.solution.contact.contact_length_m > 0);
    double previous = 0;
    for (int n : {50, 100, 200}) {
      INFO(n << " elements");
      const BeamResult out = run_beam(case_input(c.theory, c.load, n));
      REQUIRE(succeeded(out.result.status));
      const double estimate = out.solution.discretisation_error_m, measured = true_error(ref_in, ref, out);
      CHECK(out.discretisation.order == discretisation_order(c.theory));
      CHECK(out.discretisation.coarse_elements == n / 2);
      // Richardson's estimate with the right order is the error itself, up to higher orders.
      CHECK(estimate >= 0.5 * measured);
      CHECK(estimate <= 2.0 * measured);
      // The order observed from one mesh to the next.
      if (previous > 0) CHECK(std::log2(previous / measured) == Approx(out.discretisation.order).margin(0.3));
      previous = measured;
    }
  }
}

TEST_CASE("an accuracy chooses the mesh whose estimate meets it, and the error does", "[solvers]") {
  const BeamLoad load{-0.2, 0.02, 0.3};
  BeamOptions in = case_input(BeamTheory::timoshenko, load, 100);
  in.accuracy_m = 1e-8;
  const BeamResult out = run_beam(in);
  REQUIRE(succeeded(out.result.status));
  CHECK(out.elements > 100);
  CHECK(out.solution.discretisation_error_m <= 1e-8);
  const BeamOptions ref_in = case_input(BeamTheory::timoshenko, load, 3200);
  const BeamResult ref = run_beam(ref_in);
  CHECK(true_error(ref_in, ref, out) <= 2e-8);
  // Met already: the mesh stays.
  BeamOptions easy = case_input(BeamTheory::euler_bernoulli, load, 100);
  easy.accuracy_m = 1e-4;
  CHECK(run_beam(easy).elements == 100);
  // Out of range.
  easy.accuracy_m = 1e-2;
  CHECK_THROWS_WITH(run_beam(easy), Catch::Contains("accuracy_m"));
}
