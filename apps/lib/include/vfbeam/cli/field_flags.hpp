#pragma once
/// \file field_flags.hpp
/// The command line's names for the library's fields: the library names bad input by its own
/// field names (InvalidInput::parameter(), e.g. "a_lca", "elements"); the command line says
/// which flag to change.
#include <string>

#include "vfbeam/core/invalid_input.hpp"

namespace vfbeam::cli {

/// The flag of library field `field` in command `command` ("beam", "shape", …), or `field`
/// itself when the command has no flag for it (e.g. a parameter file's key path).
std::string flag_of_field(const std::string& command, const std::string& field);

/// The error's message with its field named by the command's flag.
std::string message_with_flag(const std::string& command, const InvalidInput& e);

}  // namespace vfbeam::cli
