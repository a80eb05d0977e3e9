#include "vfbeam/cli/csv_table.hpp"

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

CsvTable read_csv_table(const std::string& source, const std::string& csv, const std::string& expected) {
  CsvTable t;
  std::size_t line_no = 0;
  std::size_t start = csv.rfind(kUtf8Bom, 0) == 0 ? std::strlen(kUtf8Bom) : 0;
  bool header = true;
  while (start < csv.size()) {
    std::size_t end = csv.find('\n', start);
    if (end == std::string::npos) end = csv.size();
    std::string line = csv.substr(start, end - start);
    start = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;  // blank
    const std::string where = source + " line " + std::to_string(line_no);
    if (line.find(';') != std::string::npos)
      throw InvalidInput(where, "the fields are separated by ';', but the table needs ',' (a spreadsheet in a "
                                "locale with a decimal comma writes ';'; save as CSV with ',' between fields and "
                                "'.' as the decimal point)");
    std::vector<std::string> fields = split_fields(line, ',');
    for (std::string& f : fields) f = trimmed_field(f);
    if (header) {
      t.header = std::move(fields);
      t.header_line = line_no;
      header = false;
      continue;
    }
    if (fields.size() != t.header.size())
      throw InvalidInput(where, "the row has " + std::to_string(fields.size()) +
                                    (fields.size() == 1 ? " field" : " fields") + ", but the header has " +
                                    std::to_string(t.header.size()) + " columns (one field per column)");
    t.rows.push_back(std::move(fields));
    t.lines.push_back(line_no);
  }
  if (header) throw InvalidInput(source, "no header row (expected " + expected + ")");
  return t;
}

}  // namespace vfbeam::cli
