// EnergyRay, the energy on a line-search ray, against HermiteBeam's energy and residual: φ(α)
// and φ'(α) = R(u + α du)·du along the first Newton direction (a step that overshoots into
// contact) for both theories, with and without the foundation and the posterior spring.
#include <catch2/catch.hpp>
#include <cmath>

#include <Eigen/Dense>

#include "beam_fixtures.hpp"
#include "vfbeam/solvers/beam/energy_ray.hpp"
#include "vfbeam/solvers/beam/sparse_ldlt.hpp"

using namespace vfbeam;

TEST_CASE("EnergyRay matches the energy and residual along a Newton direction", "[solvers]") {
  for (BeamTheory theory : {BeamTheory::euler_bernoulli, BeamTheory::timoshenko})
    for (double k_f : {0.0, 2e4}) {
      BeamParameters p;
      p.theory = theory;
      p.foundation_N_per_m2 = k_f;
      p.K_p_N_m_per_rad = k_f == 0.0 ? 0.0 : 1e-4;
      HermiteBeam beam(64, AnteriorCondition::full);
      beam.set_problem(p, test::kTaLoad);
      const int n = beam.unknowns();
      // From rest, the contact-free Newton step overshoots far into contact; from part of the
      // way along it, the next direction starts in contact.
      Eigen::VectorXd u = Eigen::VectorXd::Zero(n);
      for (int start = 0; start < 2; ++start) {
        Eigen::VectorXd r(n), rt(n);
        const double pi = beam.energy_and_residual(u, r);
        Eigen::SparseMatrix<double> J = beam.stiffness();
        const int in_contact = beam.jacobian(u, J);
        CHECK((in_contact > 0) == (start == 1));
        SparseLdlt ldlt;
        REQUIRE(ldlt.factorize(J));
        const Eigen::VectorXd du = ldlt.solve(-r);
        const double slope = r.dot(du);
        REQUIRE(slope < 0.0);

        EnergyRay ray;
        ray.set(beam, u, du, pi, slope);
        double scale = 0.0;  // the size of φ's terms
        beam.energy(Eigen::VectorXd(u + du), &scale);
        for (double alpha : {0.0, 0.1, 0.3, 0.5, 0.7, 1.0}) {
          INFO(to_string(theory) << ", k_f = " << k_f << ", start " << start << ", alpha = " << alpha);
          const Eigen::VectorXd x = u + alpha * du;
          const double phi = beam.energy_and_residual(x, rt);
          const EnergyRay::Point q = ray(alpha);
          CHECK(std::abs(q.phi - phi) <= 1e-12 * scale);
          CHECK(std::abs(q.dphi - rt.dot(du)) <= 1e-10 * std::abs(slope) + 1e-12 * std::abs(rt.dot(du)));
        }
        if (start == 0) CHECK(ray(1.0).dphi > 0.0);  // the full step overshoots into contact
        u += 0.6 * du;
      }
    }
}
