#pragma once
// Reads the CSV files of tests/reference (header row, comma separated; copied from the project's specification; provenance in tests/reference/README.md).
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace vfbeam::test {

struct CsvRow {
  std::map<std::string, std::string> text;
  double num(const std::string& key) const { return std::stod(text.at(key)); }
  const std::string& str(const std::string& key) const { return text.at(key); }
};

inline std::vector<CsvRow> read_reference_csv(const std::string& name) {
  std::ifstream in(std::string(VFBEAM_REFERENCE_DIR) + "/" + name);
  std::vector<CsvRow> rows;
  if (!in) return rows;
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) header.push_back(c);
  }
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::stringstream ss(line);
    CsvRow row;
    std::size_t k = 0;
    for (std::string c; std::getline(ss, c, ',') && k < header.size(); ++k) row.text[header[k]] = c;
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace vfbeam::test
