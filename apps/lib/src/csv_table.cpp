#include "vfbeam/cli/csv_table.hpp"

#include <algorithm>
#include <cctype>
#include <cstring>

#include "vfbeam/core/invalid_input.hpp"

namespace vfbeam::cli {
namespace {

constexpr const char* kUtf8Bom = "\xEF\xBB\xBF";

}  // namespace

std::vector<std::string> split_fields(const std::string& text, char sep) {
  std::vector<std::string> parts;
  std::string cur;
  for (char c : text) {
    if (c == sep) { parts.push_back(cur); cur.clear(); }
    else cur += c;
  }
  parts.push_back(cur);
  return parts;
}

std::string trimmed_field(const std::string& f) {
  const auto b = f.find_first_not_of(" \t\"");
  const auto e = f.find_last_not_of(" \t\"");
  return b == std::string::npos ? std::string() : f.substr(b, e - b + 1);
}

ColumnHeader parse_column_header(const std::string& field, const std::vector<std::string>& units) {
  std::string f = trimmed_field(field);
  std::string lower = f;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  // "name [unit]" or "name (unit)".
  for (const auto& [open, close] : {std::pair<char, char>{'[', ']'}, std::pair<char, char>{'(', ')'}}) {
    const auto b = lower.find(open);
    if (b != std::string::npos && !lower.empty() && lower.back() == close)
      return {trimmed_field(lower.substr(0, b)), trimmed_field(f.substr(b + 1, f.size() - b - 2))};
  }
  // "name_unit" for a known unit.
  for (const std::string& u : units) {
    std::string lu = u;
    std::transform(lu.begin(), lu.end(), lu.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (lower.size() > lu.size() + 1 && lower.compare(lower.size() - lu.size() - 1, std::string::npos, "_" + lu) == 0)
      return {lower.substr(0, lower.size() - lu.size() - 1), f.substr(f.size() - u.size())};
  }
  return {lower, ""};
}

const std::vector<std::string>& length_units() {
  static const std::vector<std::string> units{"m", "cm", "mm", "um", "µm"};
  return units;
}

double metres_per(const std::string& unit) {
  if (unit.empty() || unit == "m") return 1.0;
  if (unit == "cm") return 1e-2;
  if (unit == "mm") return 1e-3;
  if (unit == "um" || unit == "µm" || unit == "μm") return 1e-6;
  return 0.0;
}

CsvTable read_csv_table(const std::string& source, const std::string& csv, const std::string& expected) {
  CsvTable t;
  std::size_t line_no = 0;
  std::size_t start = csv.rfind(kUtf8Bom, 0) == 0 ? std::strlen(kUtf8Bom) : 0;
  bool header = true;
  char sep = ',';
  while (start < csv.size()) {
    std::size_t end = csv.find('\n', start);
    if (end == std::string::npos) end = csv.size();
    std::string line = csv.substr(start, end - start);
    start = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;  // blank
    const std::string where = source + " line " + std::to_string(line_no);
    if (header) sep = line.find('\t') != std::string::npos ? '\t' : line.find(';') != std::string::npos ? ';' : ',';
    std::vector<std::string> fields = split_fields(line, sep);
    for (std::string& f : fields) {
      f = trimmed_field(f);
      if (!header && sep != ',') std::replace(f.begin(), f.end(), ',', '.');  // a decimal comma
    }
    if (header) {
      t.header = std::move(fields);
      t.header_line = line_no;
      t.separator = sep;
      header = false;
      continue;
    }
    if (fields.size() != t.header.size())
      throw InvalidInput(where, "the row has " + std::to_string(fields.size()) +
                                    (fields.size() == 1 ? " field" : " fields") + ", but the header has " +
                                    std::to_string(t.header.size()) + " columns (one field per column)" +
                                    (sep == ',' && line.find(';') != std::string::npos
                                         ? "; the row has ';' between fields where the header has ','"
                                         : ""));
    t.rows.push_back(std::move(fields));
    t.lines.push_back(line_no);
  }
  if (header) throw InvalidInput(source, "no header row (expected " + expected + ")");
  return t;
}

}  // namespace vfbeam::cli
