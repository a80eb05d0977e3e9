#include "vfbeam/cli/fit_input.hpp"

#include <cstdlib>
#include <optional>
#include <sstream>

#include "vfbeam/cli/activation_path.hpp"
#include "vfbeam/cli/csv_table.hpp"
#include "vfbeam/cli/number_parse.hpp"
#include "vfbeam/core/invalid_input.hpp"
#include "vfbeam/core/muscle.hpp"

namespace vfbeam::cli {

void parse_observed_csv(const std::string& source, const std::string& csv, GlottisObservation& o,
                        std::vector<std::string>* warnings) {
  const CsvTable t = read_csv_table(source, csv, "x1,x2");
  const std::string header_where = source + " line " + std::to_string(t.header_line);
  int c1 = -1, c2 = -1;
  double s1 = 1.0, s2 = 1.0;  // metres per unit of each column
  std::vector<std::string> ignored;
  for (std::size_t c = 0; c < t.header.size(); ++c) {
    const std::string& field = t.header[c];
    const ColumnHeader h = parse_column_header(field, length_units());
    if (h.name != "x1" && h.name != "x2") {
      char* end = nullptr;
      std::strtod(field.c_str(), &end);
      if (!field.empty() && end && *end == '\0')
        throw InvalidInput(header_where, "holds numbers; the first line must be the header x1,x2 (in metres)");
      ignored.push_back(field);
      continue;
    }
    const double scale = metres_per(h.unit);
    if (!(scale > 0.0))
      throw InvalidInput(header_where, "column '" + field + "' has the unit '" + h.unit +
                                           "'; a length in m, cm, mm or um (none: metres)");
    int& slot = h.name == "x1" ? c1 : c2;
    if (slot >= 0) throw InvalidInput(header_where, "column '" + h.name + "' is given twice");
    slot = static_cast<int>(c);
    (h.name == "x1" ? s1 : s2) = scale;
  }
  if (c1 < 0 || c2 < 0)
    throw InvalidInput(header_where, "the header must name the columns x1 and x2" +
                                         (ignored.empty() ? std::string() : " (unknown column '" + ignored.front() + "')"));
  if (!ignored.empty() && warnings) {
    std::string names;
    for (const std::string& n : ignored) names += (names.empty() ? "'" : ", '") + n + "'";
    warnings->push_back(source + ": column" + (ignored.size() == 1 ? " " : "s ") + names + (ignored.size() == 1 ? " is" : " are") +
                        " not x1 or x2 and ignored");
  }
  if (t.rows.empty()) throw InvalidInput(source, "no data rows after the header");
  o.x1_m.clear();
  o.x2_m.clear();
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const std::string where = source + " line " + std::to_string(t.lines[r]);
    o.x1_m.push_back(s1 * parse_number(where + " column x1", t.rows[r][static_cast<std::size_t>(c1)]));
    o.x2_m.push_back(s2 * parse_number(where + " column x2", t.rows[r][static_cast<std::size_t>(c2)]));
  }
}

namespace {

/// Items "muscle=A:B" of a comma-separated list, each muscle at most once.
template <class F>
void for_each_pair(const std::string& option, const std::string& text, const char* what, F&& f) {
  std::stringstream ss(text);
  PerMuscle<bool> seen;
  int items = 0;
  for (std::string item; std::getline(ss, item, ',');) {
    ++items;
    const auto eq = item.find('='), colon = item.find(':');
    if (eq == std::string::npos || colon == std::string::npos || colon < eq)
      throw InvalidInput(option, "item '" + item + "' must be muscle=" + what);
    std::string key = item.substr(0, eq);
    key.erase(0, key.find_first_not_of(" \t"));
    key.erase(key.find_last_not_of(" \t") + 1);
    const std::optional<Muscle> named = muscle_named(key);
    if (!named) throw InvalidInput(option, "unknown muscle '" + key + "' (the muscles are lca, ia, pca, ct, ta)");
    const Muscle k = *named;
    if (seen[k]) throw InvalidInput(option, "names " + std::string(to_string(k)) + " twice");
    seen[k] = true;
    f(k, item.substr(eq + 1, colon - eq - 1), item.substr(colon + 1));
  }
  if (items == 0) throw InvalidInput(option, "is empty; give muscle=" + std::string(what) + ",…");
}

}  // namespace

void parse_bounds(const std::string& option, const std::string& text, std::array<double, 5>& lower,
                  std::array<double, 5>& upper) {
  for_each_pair(option, text, "lower:upper", [&](Muscle k, const std::string& a, const std::string& b) {
    const std::string where = option + " " + to_string(k);
    const double lo = parse_number_in(where, a, 0.0, 1.0), hi = parse_number_in(where, b, 0.0, 1.0);
    if (!(lo < hi)) throw InvalidInput(where, a + ":" + b, "lower:upper with 0 <= lower < upper <= 1");
    lower[index_of(k)] = lo;
    upper[index_of(k)] = hi;
  });
}

void parse_priors(const std::string& option, const std::string& text,
                  std::array<std::optional<ActivationPrior>, 5>& priors) {
  for_each_pair(option, text, "mean:sigma", [&](Muscle k, const std::string& a, const std::string& b) {
    const std::string where = option + " " + to_string(k);
    ActivationPrior p;
    p.mean = parse_number_in(where + " mean", a, 0.0, 1.0);
    p.sigma = parse_number(where + " sigma", b);
    if (!(p.sigma > 0.0) || p.sigma > 100.0) throw InvalidInput(where + " sigma", b, "(0, 100]");
    priors[index_of(k)] = p;
  });
}

}  // namespace vfbeam::cli
