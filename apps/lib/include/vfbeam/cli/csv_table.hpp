#pragma once
/// \file csv_table.hpp
/// The rows of a small CSV input (a header row, then data rows) as text fields, for the
/// parsers of the batch's activation tables and the fit's observed points.
#include <cstddef>
#include <string>
#include <vector>

namespace vfbeam::cli {

struct CsvTable {
  std::vector<std::string> header;             ///< the header's fields, trimmed
  std::size_t header_line = 0;                 ///< its line number (from 1)
  std::vector<std::vector<std::string>> rows;  ///< the data rows' fields, trimmed
  std::vector<std::size_t> lines;              ///< the line number (from 1) of each data row
};

/// `text` split at every `sep` (empty parts kept).
std::vector<std::string> split_fields(const std::string& text, char sep);
/// `field` without the blanks and double quotes around it.
std::string trimmed_field(const std::string& field);

/// Splits `csv` into its header and rows. A leading UTF-8 byte-order mark, blank lines and
/// Windows line ends (CRLF) are accepted; fields are separated by ',' and trimmed of blanks and
/// double quotes. Throws InvalidInput naming `source` and the line: a line with ';' (as a
/// spreadsheet in a decimal-comma locale writes), a row with another number of fields than the
/// header, or no header at all (`expected` says what the header should be).
CsvTable read_csv_table(const std::string& source, const std::string& csv, const std::string& expected);

}  // namespace vfbeam::cli
