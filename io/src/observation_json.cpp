#include "vfbeam/io/observation_json.hpp"

#include <string>

#include <nlohmann/json.hpp>

#include "vfbeam/core/invalid_input.hpp"

namespace vfbeam {

namespace {

double json_number(const std::string& where, const nlohmann::json& j) {
  if (!j.is_number()) throw InvalidInput(where, "must be a number, not " + j.dump());
  return j.get<double>();
}

MeasuredValue measured(const std::string& where, const nlohmann::json& j) {
  if (!j.is_object() || !j.contains("value") || !j.contains("sigma") || j.size() != 2)
    throw InvalidInput(where, "must be {\"value\": number, \"sigma\": number}, not " + j.dump());
  return {json_number(where + ".value", j["value"]), json_number(where + ".sigma", j["sigma"])};
}

}  // namespace

void read_features_json(const std::string& source, const std::string& text, GlottisObservation& o) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // a syntax error, or a number out of range
    throw InvalidInput(source, std::string("not valid JSON (") + e.what() + ")");
  }
  if (!j.is_object() || j.empty())
    throw InvalidInput(source, "must be a JSON object with any of pattern, posterior_gap, max_gap, gap_area, glottic_angle_deg, fold_length");
  for (const auto& [key, value] : j.items()) {
    const std::string where = source + " " + key;
    if (key == "pattern") {
      ObservedPattern p;
      if (value.is_string()) {
        p.pattern = pattern_from_string(where, value.get<std::string>());
        p.sigma_m = o.noise_m;
      } else if (value.is_object() && value.contains("value") && value["value"].is_string() &&
                 (value.size() == 1 || (value.size() == 2 && value.contains("sigma")))) {
        p.pattern = pattern_from_string(where + ".value", value["value"].get<std::string>());
        p.sigma_m = value.contains("sigma") ? json_number(where + ".sigma", value["sigma"]) : o.noise_m;
      } else {
        throw InvalidInput(where, "must be a pattern name or {\"value\": name, \"sigma\": metres}, not " + value.dump());
      }
      o.pattern = p;
    } else if (key == "posterior_gap") {
      o.posterior_gap_m = measured(where, value);
    } else if (key == "max_gap") {
      o.max_gap_m = measured(where, value);
    } else if (key == "gap_area") {
      o.gap_area_m2 = measured(where, value);
    } else if (key == "glottic_angle_deg") {
      o.glottic_angle_deg = measured(where, value);
    } else if (key == "fold_length") {
      o.fold_length_m = measured(where, value);
    } else {
      throw InvalidInput(where, "unknown feature '" + key +
                                    "' (the features are pattern, posterior_gap, max_gap, gap_area, glottic_angle_deg, "
                                    "fold_length)");
    }
  }
}

}  // namespace vfbeam
