#pragma once
/// \file number_parse.hpp
/// Strict parsing of command-line numbers: the whole text must be a finite decimal number.
#include <initializer_list>
#include <string>
#include <utility>

#include "vfbeam/core/invalid_input.hpp"

namespace vfbeam::cli {

/// Throws InvalidInput(option, "'text' is not a number") for anything but a finite number.
double parse_number(const std::string& option, const std::string& text);
/// Parse and require lo ≤ v ≤ hi.
double parse_number_in(const std::string& option, const std::string& text, double lo, double hi);
/// Parse a length in metres and require lo_m ≤ v ≤ hi_m; the message says that the unit is
/// metres (a value typed in millimetres is the usual slip).
double parse_length_in(const std::string& option, const std::string& text, double lo_m, double hi_m);
/// Parse an integer in [lo, hi].
int parse_int_in(const std::string& option, const std::string& text, int lo, int hi);

/// One of a fixed set of keywords: throws InvalidInput(option, 'text', "{a, b, …}") otherwise.
template <class T>
T parse_choice(const std::string& option, const std::string& text,
               std::initializer_list<std::pair<const char*, T>> choices) {
  std::string allowed = "{";
  for (const auto& [name, value] : choices) {
    if (text == name) return value;
    allowed += (allowed.size() > 1 ? ", " : "") + std::string(name);
  }
  throw InvalidInput(option, "'" + text + "'", allowed + "}");
}

}  // namespace vfbeam::cli
