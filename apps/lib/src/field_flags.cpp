#include "vfbeam/cli/field_flags.hpp"

#include "vfbeam/io/option_names.hpp"

namespace vfbeam::cli {

std::string flag_of_field(const std::string& command, const std::string& field) {
  if (command == "fit") {
    // The observation's and the fit's fields, by the option that gave them.
    auto point = [&](const char* column) {
      const std::string index = field.substr(5, field.size() - 6);
      return "--observed point " + std::to_string(std::stoul(index) + 1) + " " + column;
    };
    if (field.rfind("x1_m[", 0) == 0) return point("x1");
    if (field.rfind("x2_m[", 0) == 0) return point("x2");
    if (field == "x1_m" || field == "x2_m" || field == "observation") return "--observed";
    if (field == "noise_m") return "--noise";
    if (field == "free" || field == "starts" || field == "threads" || field == "extent") return "--" + field;
    if (field == "max_iterations") return "--max-iterations";
    // The features file's own keys: posterior_gap_m.sigma → posterior_gap.sigma, pattern.sigma_m → pattern.sigma.
    for (const char* lib : {"posterior_gap_m", "max_gap_m", "gap_area_m2", "glottic_angle_deg", "fold_length_m", "pattern"}) {
      const std::string l = lib;
      if (field.rfind(l, 0) != 0) continue;
      std::string key = l == "glottic_angle_deg" || l == "pattern" ? l : l.substr(0, l.rfind('_'));
      std::string rest = field.substr(l.size());
      if (rest == ".sigma_m") rest = ".sigma";
      return "--features " + key + rest;
    }
    if (field.rfind("fixed.a_", 0) == 0) return "--fixed " + field.substr(8);
    if (field.rfind("bounds.", 0) == 0) return "--bounds " + field.substr(7);
    if (field.rfind("priors.", 0) == 0) return "--prior " + field.substr(7);
  }
  // `beam` takes the TA activation as --a-ta; every other command as --ta.
  if (command == "beam" && field == "a_ta") return "--a-ta";
  const std::string option = option_of_field(field);
  return option.empty() ? field : flag_of_option(option);
}

std::string message_with_flag(const std::string& command, const InvalidInput& e) {
  const std::string& field = e.parameter();
  const std::string flag = flag_of_field(command, field);
  const std::string what = e.what();
  if (flag == field || what.compare(0, field.size(), field) != 0) return what;
  return flag + what.substr(field.size());
}

}  // namespace vfbeam::cli
