#include "vfbeam/core/phonation/tract_area_function.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "vfbeam/core/invalid_input.hpp"
#include "vfbeam/core/phonation/detail/tract_area_data.hpp"

namespace vfbeam::phonation {

namespace {

/// The half-sample section length c/(2 fs) at c = 350 m/s, fs = 44.1 kHz [m] (docs/phonation.md §8.1).
constexpr double kHalfSampleLength_m = 350.0 / (2.0 * 44100.0);

TractAreaFunction from_record(const std::string& record_name, const std::string& name) {
  for (const auto& r : detail::tract_area_records())
    if (record_name == r.name) return TractAreaFunction{name, r.area_m2, r.section_length_m};
  throw InvalidInput("vowel", "no compiled tract named '" + record_name + "'");
}

}  // namespace

void TractAreaFunction::validate(const std::string& parameter) const {
  if (area_m2.size() < 2)
    throw InvalidInput(parameter, std::to_string(area_m2.size()) + " sections; at least 2 are needed");
  for (std::size_t k = 0; k < area_m2.size(); ++k)
    if (!std::isfinite(area_m2[k]) || !(area_m2[k] > 0))
      throw InvalidInput(parameter, "section " + std::to_string(k + 1) + " has area " +
                                        format_value(area_m2[k]) + " m^2; every area must be > 0");
  if (!std::isfinite(section_length_m) || !(section_length_m > 0))
    throw InvalidInput(parameter, "section length " + format_value(section_length_m) + " m; must be > 0");
}

const std::vector<std::string>& vowel_names() {
  static const std::vector<std::string> names{"i", "I", "e", "E", "AE", "V", "A", "O", "o", "U", "u", "uniform"};
  return names;
}

TractAreaFunction vowel_tract(const std::string& name) {
  if (name == "uniform") return TractAreaFunction{"uniform", std::vector<double>(44, 3e-4), kHalfSampleLength_m};
  for (const auto& v : vowel_names())
    if (v == name) return from_record("vowel_" + name, name);
  std::string allowed;
  for (const auto& v : vowel_names()) allowed += (allowed.empty() ? "" : ", ") + v;
  throw InvalidInput("vowel", "'" + name + "'", "{" + allowed + "}");
}

TractAreaFunction subglottal_tract() { return from_record("subglottal_story_smooth", "subglottal_story_smooth"); }

TractAreaFunction read_tract_csv(const std::string& path, const std::string& parameter) {
  std::ifstream in(path);
  if (!in) throw InvalidInput(parameter, "cannot read '" + path + "'");
  std::string line;
  if (!std::getline(in, line)) throw InvalidInput(parameter, "'" + path + "' is empty");
  std::vector<std::string> header;
  {
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) {
      while (!c.empty() && (c.back() == '\r' || c.back() == ' ')) c.pop_back();
      header.push_back(c);
    }
  }
  int area_col = -1, length_col = -1;
  for (std::size_t k = 0; k < header.size(); ++k) {
    if (header[k] == "area_m2") area_col = static_cast<int>(k);
    if (header[k] == "section_length_m") length_col = static_cast<int>(k);
  }
  if (area_col < 0) throw InvalidInput(parameter, "'" + path + "' has no column area_m2");
  TractAreaFunction t{path, {}, kHalfSampleLength_m};
  bool have_length = false;
  int row = 1;
  while (std::getline(in, line)) {
    ++row;
    if (line.empty() || line == "\r") continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    auto number = [&](int col) {
      if (col >= static_cast<int>(cells.size()))
        throw InvalidInput(parameter, "'" + path + "' row " + std::to_string(row) + " has too few columns");
      try {
        std::size_t used = 0;
        const double v = std::stod(cells[static_cast<std::size_t>(col)], &used);
        return v;
      } catch (const std::exception&) {
        throw InvalidInput(parameter, "'" + path + "' row " + std::to_string(row) + ": '" +
                                          cells[static_cast<std::size_t>(col)] + "' is not a number");
      }
    };
    t.area_m2.push_back(number(area_col));
    if (length_col >= 0 && !have_length) {
      t.section_length_m = number(length_col);
      have_length = true;
    }
  }
  t.validate(parameter);
  return t;
}

}  // namespace vfbeam::phonation
