#include "vfbeam/core/invalid_input.hpp"

#include <cmath>
#include <cstdio>

namespace vfbeam {

InvalidInput::InvalidInput(std::string parameter, std::string value, std::string allowed)
    : Error(parameter + ": value " + value + " is outside the allowed range " +
                            allowed),
      parameter_(std::move(parameter)) {}

InvalidInput::InvalidInput(std::string parameter, std::string message)
    : Error(parameter + ": " + message), parameter_(std::move(parameter)) {}

std::string format_value(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

void require_in_closed(const std::string& parameter, double v, double lo, double hi) {
  if (!std::isfinite(v) || v < lo || v > hi)
    throw InvalidInput(parameter, format_value(v),
                       "[" + format_value(lo) + ", " + format_value(hi) + "]");
}

void require_greater(const std::string& parameter, double v, double lo) {
  if (!std::isfinite(v) || !(v > lo))
    throw InvalidInput(parameter, format_value(v), "(" + format_value(lo) + ", inf)");
}

}  // namespace vfbeam
