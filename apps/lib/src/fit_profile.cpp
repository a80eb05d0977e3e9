#include "vfbeam/cli/fit_profile.hpp"

#include <cmath>

#include "vfbeam/io/result_table.hpp"

namespace vfbeam::cli {

std::string fit_profile_csv(const FitResult& r) {
  std::string csv = "solution,x1_m,x2_m,band_lo_m,band_hi_m\n";
  for (std::size_t s = 0; s < r.solutions.size(); ++s) {
    const FitSolution& f = r.solutions[s];
    for (std::size_t i = 0; i < f.band_x1_m.size() && i < f.band_gap_m.size(); ++i) {
      const double g = f.band_gap_m[i], sigma = i < f.band_sigma_m.size() ? f.band_sigma_m[i] : NAN;
      csv += std::to_string(s + 1) + "," + format_double(f.band_x1_m[i]) + "," + format_double(g) + ",";
      if (std::isfinite(sigma)) csv += format_double(g - sigma) + "," + format_double(g + sigma);
      else csv += ",";
      csv += "\n";
    }
  }
  return csv;
}

}  // namespace vfbeam::cli
