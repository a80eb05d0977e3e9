#include "vfbeam/io/option_names.hpp"

#include <algorithm>
#include <map>

namespace vfbeam {

std::string option_of_field(const std::string& field) {
  // Fields named as their options are listed too: a field missing here keeps its own name.
  static const std::map<std::string, std::string> options{
      {"a_lca", "lca"}, {"a_ia", "ia"}, {"a_pca", "pca"}, {"a_ct", "ct"}, {"a_ta", "ta"},
      {"strain", "strain"}, {"theta_g", "theta_g"}, {"theta0_rad", "theta0"}, {"set", "set"},
      {"elements", "elements"}, {"fs_hz", "fs"}, {"duration_s", "duration"},
      {"trajectory_interval_s", "trajectory_interval"}, {"at", "at"}, {"engine.max_step", "max_step"},
      {"start", "start"}, {"end", "end"}, {"relative_residual_tol", "tolerance"},
      {"max_newton_iterations", "max_newton_iterations"}, {"closure_threshold", "closure_threshold"},
      {"threads", "threads"}, {"params", "params"}, {"foundation_N_per_m2", "foundation"},
      {"K_p_N_m_per_rad", "posterior_spring"}, {"theory", "beam_theory"}, {"poisson", "poisson"},
      {"shear_correction", "shear_correction"},
      // Phonation.
      {"lung_pressure_Pa", "lung_pressure"}, {"analysis_s", "analysis"}, {"distance_m", "distance"},
      {"vocal_tract", "tract"},
      // Boundary tracing.
      {"x_muscles", "x"}, {"y_muscles", "y"}, {"x_min", "x_range"}, {"x_max", "x_range"}, {"y_min", "y_range"},
      {"y_max", "y_range"}, {"resolution", "resolution"}, {"coarse", "coarse"}, {"fixed", "fixed"}};
  const auto it = options.find(field);
  return it == options.end() ? std::string() : it->second;
}

std::string flag_of_option(const std::string& option) {
  std::string flag = "--" + option;
  std::replace(flag.begin(), flag.end(), '_', '-');
  return flag;
}

}  // namespace vfbeam
