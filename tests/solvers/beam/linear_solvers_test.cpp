#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include "beam_fixtures.hpp"
#include "vfbeam/solvers/beam/banded_ldlt.hpp"
#include "vfbeam/solvers/beam/sparse_ldlt.hpp"

using namespace vfbeam;

TEST_CASE("CHOLMOD LDLt, the banded LDLt and a dense solve agree on the beam matrix", "[solvers]") {
  for (int n_el : {4, 50, 300}) {
    HermiteBeam beam(n_el, AnteriorCondition::full);
    const BeamParameters p;
    beam.set_problem(p, test::kTaLoad);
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

TEST_CASE("SparseLdlt solves a sparse SPD matrix with fill-in, into a given vector too", "[solvers]") {
  // The beam matrix, and a sparse SPD matrix with fill-in (an arrow plus random couplings).
  std::vector<Eigen::SparseMatrix<double>> mats;
  {
    HermiteBeam beam(40, AnteriorCondition::full);
    const BeamParameters p;
    beam.set_problem(p, test::kTaLoad);
    mats.push_back(beam.stiffness());
  }
  {
    const int n = 60;
    std::vector<Eigen::Triplet<double>> t;
    for (int i = 0; i < n; ++i) {
      t.emplace_back(i, i, 4.0 + i % 7);
      const int j = (i * 17 + 5) % n;
      if (j != i) { t.emplace_back(i, j, -0.5); t.emplace_back(j, i, -0.5); }
      if (i > 0) { t.emplace_back(i, 0, 0.3); t.emplace_back(0, i, 0.3); }
    }
    Eigen::SparseMatrix<double> A(n, n);
    A.setFromTriplets(t.begin(), t.end());
    A.coeffRef(0, 0) += 20.0;  // diagonally dominant: SPD
    A.makeCompressed();
    mats.push_back(A);
  }
  for (const auto& A : mats) {
    SparseLdlt s;
    s.analyze(A);
    REQUIRE(s.factorize(A));
    Eigen::VectorXd b(A.rows());
    for (int i = 0; i < b.size(); ++i) b[i] = std::sin(1.0 + 3.0 * i);
    const Eigen::VectorXd x = s.solve(b);
    const Eigen::VectorXd xd = Eigen::MatrixXd(A).ldlt().solve(b);
    CHECK((x - xd).norm() <= 1e-8 * xd.norm());
    Eigen::VectorXd y = Eigen::VectorXd::Zero(3);  // wrong size on entry: resized
    s.solve(b, y);
    CHECK(y == x);
    // Several right sides at once: the same as one by one.
    Eigen::MatrixXd B(b.size(), 3), X;
    B << b, 2.0 * b, Eigen::VectorXd::LinSpaced(b.size(), -1.0, 1.0);
    s.solve(B, X);
    REQUIRE(X.cols() == 3);
    for (int j = 0; j < 3; ++j) CHECK((X.col(j) - s.solve(Eigen::VectorXd(B.col(j)))).norm() <= 1e-14 * X.col(j).norm());
  }
}
