#include "vfbeam/solvers/inverse/glottis_observation.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "vfbeam/core/invalid_input.hpp"

namespace vfbeam {

const char* to_string(ObservationExtent e) { return e == ObservationExtent::whole ? "whole" : "partial"; }

int GlottisObservation::features() const {
  return (pattern ? 1 : 0) + (posterior_gap_m ? 1 : 0) + (max_gap_m ? 1 : 0) + (gap_area_m2 ? 1 : 0) +
         (glottic_angle_deg ? 1 : 0) + (fold_length_m ? 1 : 0);
}

namespace {
void check_feature(const char* name, const std::optional<MeasuredValue>& f, double lo, double hi,
                   double sigma_hi) {
  if (!f) return;
  require_in_closed(std::string(name) + ".value", f->value, lo, hi);
  if (!std::isfinite(f->sigma) || !(f->sigma > 0.0) || f->sigma > sigma_hi)
    throw InvalidInput(std::string(name) + ".sigma", format_value(f->sigma),
                       "(0, " + format_value(sigma_hi) + "]");
}
}  // namespace

void GlottisObservation::validate(double L0) const {
  if (x1_m.size() != x2_m.size())
    throw InvalidInput("x2_m", std::to_string(x2_m.size()) + " values for " + std::to_string(x1_m.size()) +
                                   " positions x1_m; the two must have the same length");
  if (x1_m.empty() && features() == 0)
    throw InvalidInput("observation", "no observed points and no features: nothing to fit");
  if (x1_m.size() == 1)
    throw InvalidInput("x1_m", "1 observed point; a fit needs at least 2");
  const double x1_max = kObservedLengthFactor * L0;
  for (std::size_t i = 0; i < x1_m.size(); ++i) {
    std::string k = "[";
    k += std::to_string(i);
    k += ']';
    if (!std::isfinite(x1_m[i]) || x1_m[i] < 0.0 || x1_m[i] > x1_max)
      throw InvalidInput("x1_m" + k, format_value(x1_m[i]),
                         "[0, " + format_value(x1_max) + "] m (0 to 1.5 times the fold's rest length L0)" +
                             (x1_m[i] > kMaxObservedX1_m
                                  ? std::string("; no vocal fold is longer than 40 mm: the value looks like millimetres "
                                                "(x1 and x2 are in metres)")
                                  : ""));
    const double gap_max = std::min(L0, kMaxObservedHalfGap_m);
    if (!std::isfinite(x2_m[i]) || std::abs(x2_m[i]) > gap_max)
      throw InvalidInput("x2_m" + k, format_value(x2_m[i]),
                         "[" + format_value(-gap_max) + ", " + format_value(gap_max) +
                             "] m; no glottal half-gap is wider than 10 mm: the value looks like millimetres (x1 and x2 "
                             "are in metres), or the columns are swapped (x1 is the position along the fold, x2 the "
                             "half-gap)");
  }
  if (!std::isfinite(noise_m) || !(noise_m > 0.0) || noise_m > L0)
    throw InvalidInput("noise_m", format_value(noise_m), "(0, " + format_value(L0) + "] m");
  if (pattern && (!std::isfinite(pattern->sigma_m) || !(pattern->sigma_m > 0.0) || pattern->sigma_m > L0))
    throw InvalidInput("pattern.sigma_m", format_value(pattern->sigma_m), "(0, " + format_value(L0) + "] m");
  check_feature("posterior_gap_m", posterior_gap_m, -L0, L0, L0);
  check_feature("max_gap_m", max_gap_m, -L0, L0, L0);
  check_feature("gap_area_m2", gap_area_m2, 0.0, L0 * L0, L0 * L0);
  check_feature("glottic_angle_deg", glottic_angle_deg, -180.0, 180.0, 360.0);
  check_feature("fold_length_m", fold_length_m, 0.0, kObservedLengthFactor * L0, L0);
  if (extent == ObservationExtent::whole && x1_m.size() < 2)
    throw InvalidInput("extent", "whole", "partial without observed points (the whole fold's end is their last x1)");
}

Pattern pattern_from_string(const std::string& field, const std::string& name) {
  for (Pattern p : {Pattern::complete, Pattern::hourglass, Pattern::bowed, Pattern::posterior_opening, Pattern::open})
    if (name == to_string(p)) return p;
  throw InvalidInput(field, "'" + name + "'", "{complete, hourglass, bowed, posterior-opening, open}");
}

}  // namespace vfbeam
