#include "vfbeam/cli/number_parse.hpp"

#include <charconv>
#include <cmath>

#include "vfbeam/core/invalid_input.hpp"

namespace vfbeam::cli {

double parse_number(const std::string& option, const std::string& text) {
  double v = 0.0;
  const char* b = text.data();
  const char* e = b + text.size();
  if (b != e && *b == '+') ++b;
  const auto [ptr, ec] = std::from_chars(b, e, v);
  if (text.empty() || ec != std::errc() || ptr != e || !std::isfinite(v))
    throw InvalidInput(option, "'" + text + "' is not a finite number");
  return v;
}

double parse_number_in(const std::string& option, const std::string& text, double lo, double hi) {
  const double v = parse_number(option, text);
  require_in_closed(option, v, lo, hi);
  return v;
}

double parse_length_in(const std::string& option, const std::string& text, double lo_m, double hi_m) {
  const double v = parse_number(option, text);
  if (!(v >= lo_m && v <= hi_m))
    throw InvalidInput(option, text,
                       "[" + format_value(lo_m) + ", " + format_value(hi_m) + "] m (the unit is metres: 0.1 mm is 1e-4)");
  return v;
}

int parse_int_in(const std::string& option, const std::string& text, int lo, int hi) {
  long long v = 0;
  const char* b = text.data();
  const char* e = b + text.size();
  if (b != e && *b == '+') ++b;
  const auto [ptr, ec] = std::from_chars(b, e, v);
  if (text.empty() || ec != std::errc() || ptr != e)
    throw InvalidInput(option, "'" + text + "' is not an integer");
  if (v < lo || v > hi)
    throw InvalidInput(option, text, "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return static_cast<int>(v);
}

}  // namespace vfbeam::cli
