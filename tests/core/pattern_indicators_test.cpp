// The pattern indicators' signs reproduce the closure rules as glottal_pattern.hpp states them
// (checked against a sample-by-sample statement of those rules written here), and each
// indicator is the sum of the samples it names.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "vfbeam/core/invalid_input.hpp"
#include "vfbeam/core/pattern_indicators.hpp"

using namespace vfbeam;

namespace {

/// The rules of glottal_pattern.hpp, sample by sample, in the order they are stated.
Pattern rules_as_written(const std::vector<double>& s, const std::vector<double>& gap, const PatternOptions& o) {
  const double delta = o.closure_threshold_m;
  const std::size_t n = gap.size(), last = n - 1;
  bool all_closed = true;
  for (double g : gap) all_closed = all_closed && g <= delta;
  if (all_closed) return Pattern::complete;
  const bool posterior_open = gap[last] > delta;
  if (posterior_open) {
    bool seen_open = false;
    for (std::size_t k = 0; k < last; ++k) {
      if (gap[k] > delta) seen_open = true;
      else if (seen_open && gap[k] < delta) return Pattern::hourglass;
    }
  }
  std::size_t imax = 0;
  for (std::size_t k = 1; k < n; ++k)
    if (gap[k] > gap[imax]) imax = k;
  if (imax < last && gap[imax] - gap[last] > delta) return Pattern::bowed;
  bool anterior_closed = true;
  for (std::size_t k = 0; k < n && s[k] <= o.anterior_closed_fraction + 1e-12; ++k)
    anterior_closed = anterior_closed && gap[k] <= delta;
  if (anterior_closed && posterior_open) return Pattern::posterior_opening;
  return Pattern::open;
}

}  // namespace

TEST_CASE("the indicators' signs give the stated rules' pattern on random and typical profiles", "[core]") {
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
    const Pattern expected = rules_as_written(s, g, o);
    const PatternIndicators ind = pattern_indicators(s, g, o);
    INFO("trial " << trial << ", n " << n);
    REQUIRE(pattern_of(ind) == expected);
    REQUIRE(classify_pattern(s, g, o) == expected);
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

TEST_CASE("a sample exactly at the threshold is decided by the stated rules", "[core]") {
  const PatternOptions o;
  const double d = o.closure_threshold_m;
  const std::vector<double> s{0, 0.25, 0.5, 0.75, 1};
  // Open, then a sample equal to δ (not below it), then open: no closed stretch, so not an hourglass.
  const std::vector<double> at{2 * d, 3 * d, d, 2 * d, 3 * d};
  CHECK(classify_pattern(s, at, o) == rules_as_written(s, at, o));
  CHECK(classify_pattern(s, at, o) != Pattern::hourglass);
  // Below δ by a hair: an hourglass.
  const std::vector<double> below{2 * d, 3 * d, d * (1 - 1e-12), 2 * d, 3 * d};
  CHECK(classify_pattern(s, below, o) == Pattern::hourglass);
  // Every sample at δ: complete (closed means g ≤ δ).
  CHECK(classify_pattern(s, std::vector<double>(5, d), o) == Pattern::complete);
  CHECK_THROWS_AS(classify_pattern(std::vector<double>{0}, std::vector<double>{0}, o), InvalidInput);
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
