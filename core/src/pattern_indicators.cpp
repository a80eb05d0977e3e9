#include "vfbeam/core/pattern_indicators.hpp"

#include <string>

#include "vfbeam/core/invalid_input.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vfbeam {

const char* to_string(PatternIndicator i) {
  switch (i) {
    case PatternIndicator::closure: return "closure";
    case PatternIndicator::posterior: return "posterior";
    case PatternIndicator::dip: return "dip";
    case PatternIndicator::bowing: return "bowing";
    case PatternIndicator::anterior: return "anterior";
  }
  return "?";
}

PatternIndicators pattern_indicators(std::span<const double> s, std::span<const double> g, const PatternOptions& o) {
  if (s.size() != g.size() || s.size() < 2)
    throw InvalidInput("gap", "need as many samples as s and at least two (" + std::to_string(s.size()) + " s, " +
                                  std::to_string(g.size()) + " gap)");
  const double delta = o.closure_threshold_m;
  const int n = static_cast<int>(g.size()), last = n - 1;
  PatternIndicators r;
  auto one = [&](int k, double c, double constant) {
    IndicatorValue v;
    v.value_m = c * g[static_cast<std::size_t>(k)] + constant;
    v.sample = {k, -1};
    v.coefficient = {c, 0.0};
    return v;
  };
  auto at = [&](int k) { return g[static_cast<std::size_t>(k)]; };
  int kmax = 0, kmax_inner = 0, kmax_anterior = 0;
  for (int k = 1; k < n; ++k) {
    if (at(k) > at(kmax)) kmax = k;
    if (k < last && at(k) > at(kmax_inner)) kmax_inner = k;
    if (s[static_cast<std::size_t>(k)] <= o.anterior_closed_fraction + 1e-12 && at(k) > at(kmax_anterior)) kmax_anterior = k;
  }
  r[PatternIndicator::closure] = one(kmax, 1.0, -delta);
  r[PatternIndicator::posterior] = one(last, 1.0, -delta);
  // Bowing: g_kmax_inner − g_last − δ.
  IndicatorValue b;
  b.value_m = at(kmax_inner) - at(last) - delta;
  b.sample = {kmax_inner, last};
  b.coefficient = {1.0, -1.0};
  r[PatternIndicator::bowing] = b;
  r[PatternIndicator::anterior] = one(kmax_anterior, -1.0, delta);
  // Dip: max over inner j of min(M_j − δ, δ − g_j), M_j = max_{i<j} g_i (a running maximum);
  // −∞ without an inner sample.
  IndicatorValue d;
  d.value_m = -INFINITY;
  int iM = 0;
  for (int j = 1; j < last; ++j) {
    if (j >= 2 && at(j - 1) > at(iM)) iM = j - 1;
    const double open = at(iM) - delta, closed = delta - at(j);
    const double v = std::min(open, closed);
    if (v > d.value_m) d = open <= closed ? one(iM, 1.0, -delta) : one(j, -1.0, delta);
  }
  r[PatternIndicator::dip] = d;
  return r;
}

Pattern pattern_of(const PatternIndicators& r) {
  if (r[PatternIndicator::closure].value_m <= 0.0) return Pattern::complete;
  const bool posterior_open = r[PatternIndicator::posterior].value_m > 0.0;
  if (posterior_open && r[PatternIndicator::dip].value_m > 0.0) return Pattern::hourglass;
  if (r[PatternIndicator::bowing].value_m > 0.0) return Pattern::bowed;
  if (posterior_open && r[PatternIndicator::anterior].value_m >= 0.0) return Pattern::posterior_opening;
  return Pattern::open;
}

Pattern pattern_with(PatternIndicators r, PatternIndicator i, double value) {
  r[i].value_m = value;
  return pattern_of(r);
}

std::array<double, 5> pattern_penalties(const PatternIndicators& ind, Pattern target) {
  constexpr double mu = 1e-6;  // [m]
  const double c = ind[PatternIndicator::closure].value_m, p = ind[PatternIndicator::posterior].value_m,
               d = ind[PatternIndicator::dip].value_m, b = ind[PatternIndicator::bowing].value_m,
               a = ind[PatternIndicator::anterior].value_m;
  auto at_least = [](double v) { return std::max(0.0, mu - v); };  // v ≥ μ
  auto at_most = [](double v) { return std::max(0.0, v + mu); };   // v ≤ −μ
  switch (target) {
    case Pattern::complete: return {at_most(c), 0, 0, 0, 0};
    case Pattern::hourglass: return {at_least(c), at_least(p), at_least(d), 0, 0};
    case Pattern::bowed: return {at_least(c), std::min(at_most(p), at_most(d)), at_least(b), 0, 0};
    case Pattern::posterior_opening: return {at_least(c), at_least(p), at_most(d), at_most(b), at_least(a)};
    case Pattern::open:
      return {at_least(c), std::min(at_most(p), at_most(d)), at_most(b), std::min(at_most(a), at_most(p)), 0};
  }
  return {0, 0, 0, 0, 0};
}

}  // namespace vfbeam
