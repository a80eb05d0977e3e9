#pragma once
// The tests' one CSV reader: the reference files of tests/reference (header row, comma
// separated; copied from the project's specification; provenance in tests/reference/README.md)
// and the CSV the command line writes. Windows line ends (CRLF) are accepted.
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace vfbeam::test {

/// The fields of every line of `text` (comma separated, a trailing CR dropped), the header
/// and empty lines included.
inline std::vector<std::vector<std::string>> csv_fields(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::vector<std::string> f;
    std::string cur;
    for (char c : line) {
      if (c == ',') {
        f.push_back(cur);
        cur.clear();
      } else {
        cur += c;
      }
    }
    f.push_back(cur);
    rows.push_back(std::move(f));
  }
  return rows;
}

struct CsvRow {
  std::map<std::string, std::string> text;
  double num(const std::string& key) const { return std::stod(text.at(key)); }
  const std::string& str(const std::string& key) const { return text.at(key); }
};

/// The rows of a CSV text whose first line is its header, by column name (empty lines skipped).
inline std::vector<CsvRow> csv_rows(const std::string& text) {
  const std::vector<std::vector<std::string>> lines = csv_fields(text);
  std::vector<CsvRow> rows;
  if (lines.empty()) return rows;
  const std::vector<std::string>& header = lines.front();
  for (std::size_t i = 1; i < lines.size(); ++i) {
    if (lines[i].size() == 1 && lines[i][0].empty()) continue;
    CsvRow row;
    for (std::size_t k = 0; k < header.size() && k < lines[i].size(); ++k) row.text[header[k]] = lines[i][k];
    rows.push_back(std::move(row));
  }
  return rows;
}

/// The rows of the CSV file at `path` (none when it cannot be read).
inline std::vector<CsvRow> read_csv_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::ostringstream all;
  all << in.rdbuf();
  return csv_rows(all.str());
}

/// The rows of the reference file `name` of tests/reference.
inline std::vector<CsvRow> read_reference_csv(const std::string& name) {
  return read_csv_file(std::string(VFBEAM_REFERENCE_DIR) + "/" + name);
}

}  // namespace vfbeam::test
