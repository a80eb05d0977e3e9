#include "vfbeam/core/glottal_pattern.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "vfbeam/core/invalid_input.hpp"
#include "vfbeam/core/pattern_indicators.hpp"

namespace vfbeam {

const char* to_string(Curvature c) {
  switch (c) {
    case Curvature::convex: return "convex";
    case Curvature::concave: return "concave";
    case Curvature::mixed: return "mixed";
    case Curvature::straight: return "straight";
  }
  return "?";
}

const char* to_string(Pattern p) {
  switch (p) {
    case Pattern::complete: return "complete";
    case Pattern::hourglass: return "hourglass";
    case Pattern::bowed: return "bowed";
    case Pattern::posterior_opening: return "posterior-opening";
    case Pattern::open: return "open";
  }
  return "?";
}

void PatternOptions::validate() const {
  require_in_closed("closure_threshold", closure_threshold_m, 0.0, 1.0);
  require_in_closed("anterior_closed_fraction", anterior_closed_fraction, 0.0, 1.0);
}

Pattern classify_pattern(std::span<const double> s, std::span<const double> gap,
                         const PatternOptions& o) {
  return pattern_of(pattern_indicators(s, gap, o));
}

Curvature classify_curvature(std::span<const double> d2w, const std::vector<bool>& in_contact,
                             double tol) {
  bool pos = false, neg = false;
  for (std::size_t k = 0; k < d2w.size(); ++k) {
    if (k < in_contact.size() && in_contact[k]) continue;
    if (d2w[k] > tol) pos = true;
    if (d2w[k] < -tol) neg = true;
  }
  if (pos && neg) return Curvature::mixed;
  if (pos) return Curvature::convex;
  if (neg) return Curvature::concave;
  return Curvature::straight;
}

}  // namespace vfbeam
