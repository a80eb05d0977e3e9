#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <vector>

#include "vfbeam/core/glottal_pattern.hpp"

using namespace vfbeam;

namespace {
Pattern classify(const std::function<double(double)>& g) {
  std::vector<double> s, gap;
  for (int k = 0; k <= 200; ++k) {
    s.push_back(k / 200.0);
    gap.push_back(g(k / 200.0));
  }
  return classify_pattern(s, gap, PatternOptions{});
}
}  // namespace

TEST_CASE("closure patterns from synthetic half-gap profiles", "[core]") {
  const double mm = 1e-3;
  CHECK(classify([](double) { return 0.0; }) == Pattern::complete);
  CHECK(classify([&](double s) { return 0.05 * mm * s; }) == Pattern::complete);
  // Bowed: mid-membranous gap, posterior end closed.
  CHECK(classify([&](double s) { return 1.0 * mm * std::sin(M_PI * s); }) == Pattern::bowed);
  // Bowed with an open posterior end that is smaller than the middle gap.
  CHECK(classify([&](double s) { return mm * (std::sin(M_PI * s) + 0.3 * s); }) == Pattern::bowed);
  // Posterior opening: closed anteriorly over half the fold, then opening to the end.
  CHECK(classify([&](double s) { return s < 0.5 ? -5e-6 : 2 * mm * (s - 0.5) * (s - 0.5) * 4; }) ==
        Pattern::posterior_opening);
  // Hourglass: open anterior bump, closed stretch around s = 0.6-0.7, open posterior end.
  CHECK(classify([&](double s) {
          if (s < 0.6) return 0.5 * mm * std::pow(std::sin(M_PI * s / 0.6), 2);
          if (s < 0.7) return -2e-6;
          return 0.5 * mm * (s - 0.7) / 0.3;
        }) == Pattern::hourglass);
  // Open: a straight wedge that opens at once (no anterior closed stretch).
  CHECK(classify([&](double s) { return 2 * mm * s; }) == Pattern::open);
}

TEST_CASE("closure threshold is respected", "[core]") {
  std::vector<double> s{0, 0.5, 1}, g{0, 0.09e-3, 0.08e-3};
  PatternOptions o;
  CHECK(classify_pattern(s, g, o) == Pattern::complete);
  o.closure_threshold_m = 0.05e-3;
  CHECK(classify_pattern(s, g, o) != Pattern::complete);
}

TEST_CASE("curvature labels ignore contact samples and small values", "[core]") {
  CHECK(classify_curvature(std::vector<double>{1, 2, 3}, {false, false, false}, 0.1) == Curvature::convex);
  CHECK(classify_curvature(std::vector<double>{-1, -2, 3}, {false, false, true}, 0.1) == Curvature::concave);
  CHECK(classify_curvature(std::vector<double>{-1, 2}, {false, false}, 0.1) == Curvature::mixed);
  CHECK(classify_curvature(std::vector<double>{0.01, -0.01}, {false, false}, 0.1) == Curvature::straight);
}
