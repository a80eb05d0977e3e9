#pragma once
/// \file json_values.hpp
/// How the JSON writers render values that may be missing: a non-finite number and an empty
/// optional are JSON null (nlohmann's dump would write NaN as null too, but a null value stays
/// None in Python where a NaN number would become nan).
#include <cmath>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

namespace vfbeam {

/// v, or null when v is NaN or infinite.
inline nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

/// An array of finite_or_null of each value.
inline nlohmann::json finite_or_null(const std::vector<double>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (double x : v) a.push_back(finite_or_null(x));
  return a;
}

/// The value's JSON (its to_json), or null when there is none.
template <class T>
nlohmann::json value_or_null(const std::optional<T>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

}  // namespace vfbeam
