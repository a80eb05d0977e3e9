#pragma once
// The reference trace of the phonation model (tests/reference/phonation/, see its README):
// decompressed with zlib at test time.
#include <zlib.h>

#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace vfbeam::test {

/// The whole text of a gzipped file under tests/reference ("" when it cannot be read).
inline std::string read_gzip_reference(const std::string& name) {
  const std::string path = std::string(VFBEAM_REFERENCE_DIR) + "/" + name;
  gzFile f = gzopen(path.c_str(), "rb");
  if (!f) return {};
  std::string text;
  char buf[1 << 16];
  for (int n; (n = gzread(f, buf, sizeof buf)) > 0;) text.append(buf, static_cast<std::size_t>(n));
  gzclose(f);
  return text;
}

/// The numeric columns of a CSV text whose first non-'#' line is the header.
inline std::map<std::string, std::vector<double>> csv_columns(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::vector<std::string> header;
  std::map<std::string, std::vector<double>> cols;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    if (header.empty()) {
      for (std::string c; std::getline(ss, c, ',');) header.push_back(c);
      continue;
    }
    std::size_t k = 0;
    for (std::string c; std::getline(ss, c, ',') && k < header.size(); ++k) cols[header[k]].push_back(std::stod(c));
  }
  return cols;
}

/// The reference trace: caseA_nonoise_fulltrace.csv.gz.
inline const std::string& reference_trace_text() {
  static const std::string text = read_gzip_reference("phonation/caseA_nonoise_fulltrace.csv.gz");
  return text;
}

}  // namespace vfbeam::test
