// The pattern indicators reproduce classify_pattern's rules, and each indicator is the sum of
// the samples it names.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "vfbeam/core/pattern_indicators.hpp"

using namespace vfbeam;

TEST_CASE("the indicators' signs give classify_pattern's pattern on random and typical profiles", "[core]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const PatternOptions o;
  const double delta = o.closure_threshold_m;
  int counts[5] = {0, 0, 0, 0, 0};
  for (int trial = 0; trial < 20000; ++trial) {
    const int n = 3 + static_cast<int>(rng() % 40);
    std::vector<double> s(n), g(n);
    // Smooth random profiles around δ (a few Fourier modes), so every pattern occurs.
    const double a0 = 3 * delta * u(rng), a1 = 4 * delta * u(rng), a2 = 4 * delta * u(rng), a3 = 3 * delta * u(rng);
    for (int k = 0; k < n; ++k) {
      s[k] = static_cast<double>(k) / (n - 1);
      g[k] = delta + a0 + a1 * s[k] + a2 * std::sin(3 * s[k]) + a3 * std::cos(7 * s[k]);
    }
    const Pattern expected = classify_pattern(s, g, o);
    const PatternIndicators ind = pattern_indicators(s, g, o);
    INFO("trial " << trial << ", n " << n);
    REQUIRE(pattern_of(ind) == expected);
    ++counts[static_cast<int>(expected)];
    // Each value is its samples' combination.
    for (const IndicatorValue& v : ind.values) {
      if (!std::isfinite(v.value_m)) continue;
      double sum = 0;
      for (int t = 0; t < 2; ++t)
        if (v.sample[t] >= 0) sum += v.coefficient[t] * g[v.sample[t]];
      const double constant = v.value_m - sum;
      CHECK((std::abs(constant - delta) < 1e-15 || std::abs(constant + delta) < 1e-15));
    }
  }
  for (int c : counts) CHECK(c > 100);  // every pattern was seen
}

TEST_CASE("pattern_with gives the patterns on the two sides of an indicator's level set", "[core]") {
  const PatternOptions o;
  // A bowed profile: closed ends of the anterior part, the largest gap inside.
  std::vector<double> s{0, 0.25, 0.5, 0.75, 1}, g{0, 2e-4, 5e-4, 3e-4, 5e-5};
  const PatternIndicators ind = pattern_indicators(s, g, o);
  CHECK(pattern_of(ind) == Pattern::bowed);
  CHECK(pattern_with(ind, PatternIndicator::closure, -1e-9) == Pattern::complete);
  CHECK(pattern_with(ind, PatternIndicator::bowing, -1e-9) == Pattern::open);
  CHECK(ind[PatternIndicator::bowing].value_m == Approx(5e-4 - 5e-5 - 1e-4));
  CHECK(ind[PatternIndicator::bowing].sample[0] == 2);
  CHECK(ind[PatternIndicator::bowing].sample[1] == 4);
}

TEST_CASE("the pattern penalties vanish exactly where the classifier gives the pattern", "[core][pattern]") {
  // Random half-gap profiles around the closure threshold: every pattern occurs.
  const PatternOptions po;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.5, 3.0);
  int agree = 0, total = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    std::vector<double> s(21), g(21);
    const double a0 = u(rng), a1 = u(rng), a2 = u(rng);
    for (int i = 0; i < 21; ++i) {
      s[i] = i / 20.0;
      g[i] = po.closure_threshold_m * (a0 * s[i] + a1 * std::sin(M_PI * s[i]) + a2 * std::sin(3 * M_PI * s[i]));
    }
    const PatternIndicators ind = pattern_indicators(s, g, po);
    const Pattern actual = classify_pattern(s, g, po);
    bool clear = true;  // no indicator within the 1 µm margin
    for (const IndicatorValue& v : ind.values) clear = clear && std::abs(v.value_m) > 1e-6;
    for (Pattern target : {Pattern::complete, Pattern::hourglass, Pattern::bowed, Pattern::posterior_opening, Pattern::open}) {
      const std::array<double, 5> pen = pattern_penalties(ind, target);
      bool zero = true;
      for (double v : pen) {
        CHECK(v >= 0.0);
        zero = zero && v == 0.0;
      }
      if (zero) CHECK(actual == target);  // zero penalties: the pattern holds
      if (clear) {
        ++total;
        agree += (zero == (actual == target)) ? 1 : 0;
      }
    }
  }
  CHECK(total > 1000);
  CHECK(agree == total);  // away from the margin, zero exactly where the pattern holds
}
