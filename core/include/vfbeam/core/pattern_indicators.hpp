#pragma once
/// \file pattern_indicators.hpp
/// The closure pattern's rules (classify_pattern) as signs of continuous indicators of the gap
/// samples, so that a boundary between two patterns in an activation plane is a level set of
/// one indicator. With δ the closure threshold and g_k the half-gap samples (k = last at s = 1):
///  - closure   c = max_k g_k − δ                          (complete ⇔ c ≤ 0),
///  - posterior p = g_last − δ                              (the posterior end is open ⇔ p > 0),
///  - dip       d = max_{j<last} min(max_{i<j} g_i − δ, δ − g_j)
///                                                          (an open sample, then a closed one
///                                                           inside the fold ⇔ d > 0),
///  - bowing    b = max_{k<last} g_k − g_last − δ           (bowed rule ⇔ b > 0),
///  - anterior  a = δ − max_{s_k ≤ f} g_k                   (anterior closed ⇔ a ≥ 0).
/// Then: complete if c ≤ 0; else hourglass if p > 0 and d > 0; else bowed if b > 0; else
/// posterior-opening if a ≥ 0 and p > 0; else open — classify_pattern's rules, which are these
/// signs (pattern_of). Each indicator is a max/min of the samples: continuous, and
/// on each side of a change of its attaining samples a sum of at most two samples, g_i − g_j
/// or ±g_k, plus a constant (Term lists them; a kink where the attaining sample changes).
#include <array>
#include <span>

#include "vfbeam/core/glottal_pattern.hpp"

namespace vfbeam {

enum class PatternIndicator { closure, posterior, dip, bowing, anterior };
inline constexpr std::array<PatternIndicator, 5> kPatternIndicators{
    PatternIndicator::closure, PatternIndicator::posterior, PatternIndicator::dip, PatternIndicator::bowing,
    PatternIndicator::anterior};
const char* to_string(PatternIndicator i);

/// An indicator's value [m] and the samples it is made of: value = Σ coefficient·g_sample + δ
/// terms, with at most two samples (sample −1: unused).
struct IndicatorValue {
  double value_m = 0;
  std::array<int, 2> sample{-1, -1};
  std::array<double, 2> coefficient{0, 0};
};

struct PatternIndicators {
  std::array<IndicatorValue, 5> values;  ///< in the order of kPatternIndicators
  const IndicatorValue& operator[](PatternIndicator i) const { return values[static_cast<int>(i)]; }
  IndicatorValue& operator[](PatternIndicator i) { return values[static_cast<int>(i)]; }
};

/// The indicators of samples (s_k, g_k) as classify_pattern takes them.
PatternIndicators pattern_indicators(std::span<const double> s, std::span<const double> gap,
                                     const PatternOptions& options);
/// The pattern the indicators' signs give (the rules above).
Pattern pattern_of(const PatternIndicators& indicators);
/// The pattern with indicator i's value replaced by `value` (the others kept): the patterns on
/// the two sides of i's level set are pattern_with(ind, i, −ε) and pattern_with(ind, i, +ε).
Pattern pattern_with(PatternIndicators indicators, PatternIndicator i, double value);

/// The pattern rules' penalties for `target` (five rows, zero where a rule holds or is
/// unused): with the indicators c, p, d, b, a (pattern_indicators.hpp) and a margin
/// μ = 1 µm that puts the solution strictly inside the pattern,
///   complete:           c ≤ −μ
///   hourglass:          c ≥ μ, p ≥ μ, d ≥ μ
///   bowed:              c ≥ μ, (p ≤ −μ or d ≤ −μ), b ≥ μ
///   posterior-opening:  c ≥ μ, p ≥ μ, d ≤ −μ, b ≤ −μ, a ≥ μ
///   open:               c ≥ μ, (p ≤ −μ or d ≤ −μ), b ≤ −μ, (a ≤ −μ or p ≤ −μ);
/// each row the violation [m] (for "or", the smaller).
std::array<double, 5> pattern_penalties(const PatternIndicators& indicators, Pattern target);

}  // namespace vfbeam
