#pragma once
/// \file input_file.hpp
/// Reading a whole input file named on the command line.
#include <string>

namespace vfbeam::cli {

/// The file's bytes ("-": standard input). Throws InvalidInput(option, "cannot read file '…'")
/// when it cannot be read.
std::string read_input_file(const std::string& option, const std::string& path);

}  // namespace vfbeam::cli
