#pragma once
/// \file option_names.hpp
/// The front ends' names of the library's fields, shared by the command line and the Python
/// package so that an error names the same option in both: the library's InvalidInput names
/// its own field (a_lca, theta0_rad, engine.max_step, …); a front end names the option that
/// gave it — Python the keyword argument (lca, theta0, max_step), the command line the flag
/// made of it ("--" and the name with '-' for '_': --lca, --theta0, --max-step).
#include <string>

namespace vfbeam {

/// The option (snake_case) of a library field, or "" when no option of that name sets it (a
/// parameter file's key path such as beam.L0_m, a library-only option such as
/// engine.min_step): the front end then shows the field itself. Fields that only one
/// command's options set (the fit's observation and features, `beam`'s a_ta) are that front
/// end's own business.
std::string option_of_field(const std::string& field);

/// The command-line flag of an option: "--" + the option with '-' for '_' ("max_step" →
/// "--max-step").
std::string flag_of_option(const std::string& option);

}  // namespace vfbeam
