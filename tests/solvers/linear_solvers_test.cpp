#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include "beam_fixtures.hpp"
#include "vfbeam/solvers/banded_ldlt.hpp"
#include "vfbeam/solvers/sparse_ldlt.hpp"

using namespace vfbeam;

TEST_CASE("CHOLMOD LDLt, the banded LDLt and a dense solve agree on the beam matrix", "[solvers]") {
  for (int n_el : {4, 50, 300}) {
    HermiteBeam beam(n_el, AnteriorCondition::full);
    const BeamParameters p;
    beam.set_problem(p, compute_section(p, test::kTaLoad), test::kTaLoad);
    const Eigen::SparseMatrix<double>& K = beam.stiffness();
    const Eigen::VectorXd b = beam.load();
    SparseLdlt sparse;
    sparse.analyze(K);
    REQUIRE(sparse.factorize(K));
    const Eigen::VectorXd xs = sparse.solve(b);
    BandedLdlt banded;
    banded.assign(K);
    CHECK(banded.bandwidth() == 3);
    REQUIRE(banded.factorize());
    Eigen::VectorXd xb = b;
    banded.solve_in_place(xb);
    const Eigen::VectorXd xd = Eigen::MatrixXd(K).ldlt().solve(b);
    CHECK((xs - xd).norm() <= 1e-8 * xd.norm());
    CHECK((xb - xd).norm() <= 1e-8 * xd.norm());
    // Refactorising with the same pattern but other values works without a new analysis.
    Eigen::SparseMatrix<double> K2 = K;
    for (int i = 0; i < K2.nonZeros(); ++i) K2.valuePtr()[i] *= 2.0;
    REQUIRE(sparse.factorize(K2));
    CHECK((sparse.solve(b) - 0.5 * xd).norm() <= 1e-8 * xd.norm());
  }
}
