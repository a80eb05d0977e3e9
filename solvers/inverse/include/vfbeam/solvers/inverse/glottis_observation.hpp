#pragma once
/// \file glottis_observation.hpp
/// What is observed of a glottis for the inverse problem (glottis_fit.hpp): points of the left
/// fold's medial edge in the paper's glottal frame, and/or shape features, each with its
/// uncertainty.
#include <optional>
#include <string>
#include <vector>

#include "vfbeam/core/glottal_pattern.hpp"

namespace vfbeam {

/// An observed scalar and its standard deviation (same unit; sigma > 0).
struct MeasuredValue {
  double value = 0;
  double sigma = 0;
};

/// An observed closure pattern. The fit penalises each of the pattern's rules that the model
/// violates by (violation of the rule's indicator, pattern_indicators.hpp) / sigma_m.
struct ObservedPattern {
  Pattern pattern = Pattern::complete;
  double sigma_m = 20e-6;  ///< length scale of a rule's violation that costs one unit of r [m]
};

/// Largest observed x1 as a multiple of the fold's rest length L0: the posture model's
/// strains stay well inside ±50 %.
inline constexpr double kObservedLengthFactor = 1.5;

/// Observed values beyond these cannot be metres on a vocal fold: an x1 beyond 40 mm or a
/// half-gap |x2| beyond 10 mm is bad input whose message names the likely slip (millimetres,
/// swapped columns) [m].
inline constexpr double kMaxObservedX1_m = 40e-3;
inline constexpr double kMaxObservedHalfGap_m = 10e-3;

/// How much of the fold the observed points cover.
enum class ObservationExtent {
  partial,  ///< any part of the fold: where the fold ends is not observed
  whole,    ///< from the anterior commissure to the vocal process: the last point is the fold's end
};
const char* to_string(ObservationExtent e);

struct GlottisObservation {
  /// Points of the medial edge: x1 along the medial plane from the anterior commissure
  /// toward posterior [m], x2 the half-gap [m]; any number ≥ 2 (or none when features are
  /// given), any spacing and order, possibly covering part of the fold only.
  std::vector<double> x1_m, x2_m;
  /// With `whole` the fit also matches the fold's posterior end (its x1 in the glottal frame)
  /// to the largest observed x1, with the standard deviation noise_m: one more residual.
  ObservationExtent extent = ObservationExtent::partial;
  double noise_m = 20e-6;  ///< standard deviation of each observed x2 [m]
  std::optional<ObservedPattern> pattern;
  std::optional<MeasuredValue> posterior_gap_m;    ///< half-gap at the vocal process [m]
  std::optional<MeasuredValue> max_gap_m;          ///< largest half-gap [m]
  std::optional<MeasuredValue> gap_area_m2;        ///< glottal gap area (both folds) [m²]
  std::optional<MeasuredValue> glottic_angle_deg;  ///< 2 θ_G [deg]
  std::optional<MeasuredValue> fold_length_m;      ///< the beam's deformed length L = (1 + ε̄) L0 [m]

  int points() const { return static_cast<int>(x1_m.size()); }
  /// The number of features given (pattern and fold length included; the whole extent's end
  /// is not a feature).
  int features() const;
  /// Throws InvalidInput naming the field ("x1_m[3]", "noise_m", "max_gap_m.sigma", …) unless:
  /// x1 and x2 have the same size; there are ≥ 2 points, or none and ≥ 1 feature; every x1 in
  /// [0, kObservedLengthFactor·rest_length_m]; every x2 finite with |x2| ≤ min(rest_length_m, kMaxObservedHalfGap_m); the
  /// noise and every sigma finite and > 0; feature values finite and in their range.
  void validate(double rest_length_m) const;
};

/// A pattern by name (to_string's): complete, hourglass, bowed, posterior-opening, open.
/// Throws InvalidInput(field, …) for another name.
Pattern pattern_from_string(const std::string& field, const std::string& name);

}  // namespace vfbeam
