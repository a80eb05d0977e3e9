#pragma once
/// \file invalid_input.hpp
/// The one exception type for bad input: it names the parameter, the offending value and
/// the allowed range, so every front end can print a message a user can act on.
#include <string>

#include "vfbeam/core/errors.hpp"

namespace vfbeam {

class InvalidInput : public Error {
public:
  /// \param parameter the field's name in the library (e.g. "a_lca", "elements", or a parameter
  ///                  file's key path "beam.L0_m"); front ends map it to their own names
  /// \param value     the offending value, as text
  /// \param allowed   the allowed range or set, as text (e.g. "(-1, inf)")
  InvalidInput(std::string parameter, std::string value, std::string allowed);

  /// A free-form message for errors that are not a single value (e.g. a malformed file).
  InvalidInput(std::string parameter, std::string message);

  const std::string& parameter() const noexcept { return parameter_; }

private:
  std::string parameter_;
};

/// Format a double for error messages with enough digits to be unambiguous ("nan", "inf" too).
std::string format_value(double v);

/// Throw InvalidInput unless v is finite and lo <= v <= hi (closed interval).
void require_in_closed(const std::string& parameter, double v, double lo, double hi);
/// Throw InvalidInput unless v is finite and v > lo.
void require_greater(const std::string& parameter, double v, double lo);

}  // namespace vfbeam
