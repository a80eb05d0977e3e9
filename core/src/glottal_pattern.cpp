#include "vfbeam/core/glottal_pattern.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "vfbeam/core/invalid_input.hpp"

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
  if (s.size() != gap.size() || s.size() < 2)
    throw std::invalid_argument("classify_pattern: need at least two (s, gap) samples");
  const double delta = o.closure_threshold_m;
  const std::size_t n = gap.size(), last = n - 1;
  const bool all_closed = std::all_of(gap.begin(), gap.end(), [&](double g) { return g <= delta; });
  if (all_closed) return Pattern::complete;

  const bool posterior_open = gap[last] > delta;
  if (posterior_open) {
    bool seen_open = false;
    for (std::size_t k = 0; k < last; ++k) {
      if (gap[k] > delta) seen_open = true;
      else if (seen_open) return Pattern::hourglass;
    }
  }
  const auto imax = static_cast<std::size_t>(std::max_element(gap.begin(), gap.end()) - gap.begin());
  if (imax < last && gap[imax] - gap[last] > delta) return Pattern::bowed;

  bool anterior_closed = true;
  for (std::size_t k = 0; k < n && s[k] <= o.anterior_closed_fraction + 1e-12; ++k)
    anterior_closed = anterior_closed && gap[k] <= delta;
  if (anterior_closed && posterior_open) return Pattern::posterior_opening;
  return Pattern::open;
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
