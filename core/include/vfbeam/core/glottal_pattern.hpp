#pragma once
/// \file glottal_pattern.hpp
/// Labels of a prephonatory glottal shape: the curvature of the free (non-contacting) part of
/// the fold and the closure pattern of the half-gap g(s) = x2 along s = x/L ∈ [0, 1].
#include <span>
#include <string>
#include <vector>

namespace vfbeam {

enum class Curvature { convex, concave, mixed, straight };
enum class Pattern { complete, hourglass, bowed, posterior_opening, open };

const char* to_string(Curvature c);
const char* to_string(Pattern p);

struct PatternOptions {
  double closure_threshold_m = 1e-4;      ///< δ: the glottis counts as closed where g ≤ δ [m]
  double anterior_closed_fraction = 0.2;  ///< posterior-opening needs g ≤ δ on s ∈ [0, this]
  void validate() const;                  ///< throws InvalidInput
};

/// Closure pattern from samples (s_k, g_k), s ascending from 0 to 1, g the half-gap [m].
/// Rules, tested in this order:
///  - complete: g ≤ δ everywhere;
///  - hourglass: the posterior end is open (g(1) > δ) and some sample inside the fold below the
///    threshold (g < δ) has an open sample (g > δ) anterior to it;
///  - bowed: the largest gap lies inside the fold (s < 1) and exceeds g(1) by more than δ;
///  - posterior-opening: g ≤ δ for all s ≤ anterior_closed_fraction and the gap then opens to
///    its largest value at the posterior end;
///  - open: anything else.
/// It is pattern_of(pattern_indicators(s, gap, options)) (pattern_indicators.hpp): the signs of
/// the indicators whose level sets the boundary tracing follows, so that a tie (a sample equal
/// to δ) is decided in one place. Throws InvalidInput("gap") unless s and gap have the same
/// size ≥ 2.
Pattern classify_pattern(std::span<const double> s, std::span<const double> gap,
                         const PatternOptions& options);

/// Curvature label from samples of w'' [1/m] with a flag "in contact" per sample. Only free
/// samples count; |w''| ≤ tolerance counts as zero. convex: every significant sample > 0;
/// concave: every one < 0; mixed: both signs; straight: none significant.
Curvature classify_curvature(std::span<const double> d2w, const std::vector<bool>& in_contact,
                             double tolerance_per_m);

}  // namespace vfbeam
