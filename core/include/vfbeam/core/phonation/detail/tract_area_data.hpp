#pragma once
/// \file tract_area_data.hpp
/// The compiled-in tract area table (generated: core/src/phonation/tract_area_data.cpp).
#include <vector>

namespace vfbeam::phonation::detail {

struct TractAreaRecord {
  const char* name;               ///< "vowel_A", …, "subglottal_story_smooth"
  double section_length_m;        ///< the data's section length [m]
  std::vector<double> area_m2;    ///< areas from the glottis outwards [m²]
};

const std::vector<TractAreaRecord>& tract_area_records();

}  // namespace vfbeam::phonation::detail
