#include <catch2/catch.hpp>

#include "vfbeam/solvers/beam/cubic.hpp"

using vfbeam::Cubic;
using vfbeam::sign_pieces;

namespace {
Cubic from_roots(double a, double b, double c, double k) {
  // k (x − a)(x − b)(x − c)
  return {-k * a * b * c, k * (a * b + b * c + a * c), -k * (a + b + c), k};
}
}  // namespace

TEST_CASE("sign pieces find every zero in (0, 1) to machine precision", "[solvers]") {
  const auto p = sign_pieces(from_roots(0.2, 0.5, 0.9, 3.0));
  REQUIRE(p.count == 5);
  CHECK(p.t[1] == Approx(0.2).margin(1e-15));
  CHECK(p.t[2] == Approx(0.5).margin(1e-15));
  CHECK(p.t[3] == Approx(0.9).margin(1e-15));
  const auto q = sign_pieces(from_roots(-0.5, 0.3, 1.7, -1e-7));
  REQUIRE(q.count == 3);
  CHECK(q.t[1] == Approx(0.3).margin(1e-15));
  // Two close roots inside one element.
  const auto r = sign_pieces(from_roots(0.41, 0.4101, 2.0, 1.0));
  REQUIRE(r.count == 4);
  CHECK(r.t[1] == Approx(0.41).margin(1e-13));
  CHECK(r.t[2] == Approx(0.4101).margin(1e-13));
  // No roots; a linear function; a constant.
  CHECK(sign_pieces(from_roots(1.2, 1.5, 2.0, 1.0)).count == 2);
  CHECK(sign_pieces(Cubic{-0.25, 1.0, 0, 0}).t[1] == Approx(0.25).margin(1e-16));
  CHECK(sign_pieces(Cubic{1.0, 0, 0, 0}).count == 2);
}

TEST_CASE("max on the unit interval includes interior critical points", "[solvers]") {
  const Cubic c{0, 1, -1, 0};  // x − x², max 0.25 at 0.5
  CHECK(vfbeam::max_on_unit_interval(c) == Approx(0.25).epsilon(1e-15));
}
