#include "vfbeam/cli/field_flags.hpp"

#include <map>

namespace vfbeam::cli {

std::string flag_of_field(const std::string& command, const std::string& field) {
  // `beam` takes the TA activation as --a-ta; every other command as --ta.
  if (command == "beam" && field == "a_ta") return "--a-ta";
  static const std::map<std::string, std::string> flags{
      {"a_lca", "--lca"}, {"a_ia", "--ia"}, {"a_pca", "--pca"}, {"a_ct", "--ct"}, {"a_ta", "--ta"},
      {"strain", "--strain"}, {"theta_g", "--theta-g"}, {"theta0_rad", "--theta0"},
      {"set", "--set"}, {"elements", "--elements"}, {"fs_hz", "--fs"}, {"duration_s", "--duration"},
      {"trajectory_interval_s", "--trajectory-interval"}, {"at", "--at"}, {"max_step", "--max-step"},
      {"start", "--start"}, {"end", "--end"}, {"relative_residual_tol", "--tolerance"},
      {"max_newton_iterations", "--max-newton-iterations"}, {"closure_threshold", "--closure-threshold"},
      {"threads", "--threads"}, {"params", "--params"},
      {"foundation_N_per_m2", "--foundation"}, {"K_p_N_m_per_rad", "--posterior-spring"},
      {"theory", "--beam-theory"}, {"poisson", "--poisson"}, {"shear_correction", "--shear-correction"}};
  const auto it = flags.find(field);
  return it == flags.end() ? field : it->second;
}

std::string message_with_flag(const std::string& command, const InvalidInput& e) {
  const std::string& field = e.parameter();
  const std::string flag = flag_of_field(command, field);
  const std::string what = e.what();
  if (flag == field || what.compare(0, field.size(), field) != 0) return what;
  return flag + what.substr(field.size());
}

}  // namespace vfbeam::cli
