#pragma once
/// \file tract_area_function.hpp
/// Area functions of the acoustic tracts (docs/phonation.md §8): the eleven Story (2008) male
/// vowels, a uniform tube, Story's smoothed subglottal tract, or a user's own.
#include <string>
#include <vector>

namespace vfbeam::phonation {

/// An area function, section 1 at the glottis. The wave-reflection tract delays each section
/// by half a sample whatever its length; `section_length_m` enters the wall losses only
/// (docs/phonation.md §8.1, §17 item 6).
struct TractAreaFunction {
  std::string name;
  std::vector<double> area_m2;   ///< cross-sectional areas from the glottis outwards [m²]
  double section_length_m = 0;   ///< section length used by the losses [m]
  /// Throws InvalidInput(parameter, …) for fewer than 2 sections, a non-finite or
  /// non-positive area or section length.
  void validate(const std::string& parameter) const;
};

/// The vowel names of Story (2008), in the data's order: i, I, e, E, AE, V, A, O, o, U, u;
/// then "uniform".
const std::vector<std::string>& vowel_names();

/// The supraglottal tract of a vowel: one of vowel_names(). "uniform" is 44 sections of 3 cm²
/// with the half-sample section length c/(2 fs) = 350/88200 m. Throws InvalidInput("vowel", …)
/// for an unknown name.
TractAreaFunction vowel_tract(const std::string& name);

/// Story's smoothed subglottal tract ('Story_smooth', 38 sections of 3.977 mm, 0.31 cm² below
/// the glottis to 8 cm² at the bronchi; docs/phonation.md §8.2).
TractAreaFunction subglottal_tract();

/// Reads a user's area function: a CSV file with a header row holding a column `area_m2`
/// (one row per section from the glottis) and optionally `section_length_m` (else the
/// half-sample length c/(2 fs) at 44.1 kHz). Throws InvalidInput(parameter, …) naming the file
/// for a missing file or column, a malformed number or a non-positive area.
TractAreaFunction read_tract_csv(const std::string& path, const std::string& parameter = "tract");

}  // namespace vfbeam::phonation
