#pragma once
/// \file number_parse.hpp
/// Strict parsing of command-line numbers: the whole text must be a finite decimal number.
#include <string>

namespace vfbeam::cli {

/// Throws InvalidInput(option, "'text' is not a number") for anything but a finite number.
double parse_number(const std::string& option, const std::string& text);
/// Parse and require lo ≤ v ≤ hi.
double parse_number_in(const std::string& option, const std::string& text, double lo, double hi);
/// Parse an integer in [lo, hi].
int parse_int_in(const std::string& option, const std::string& text, int lo, int hi);

}  // namespace vfbeam::cli
