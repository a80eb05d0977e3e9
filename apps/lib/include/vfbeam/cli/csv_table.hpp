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
  char separator = ',';                        ///< the header's: ',', ';' or '\t'
};

/// A header field split into its name and its unit: "X1 [mm]", "x1 (mm)" and "x1_mm" are
/// {"x1", "mm"}; the name is in lower case, the unit as written ("" for none). A suffix
/// "_UNIT" counts only for a unit of `units` (so "a_ta" stays a name).
struct ColumnHeader {
  std::string name;
  std::string unit;
};
ColumnHeader parse_column_header(const std::string& field, const std::vector<std::string>& units);

/// Metres per `unit` of length ("m", "cm", "mm", "um", "µm"; "" is metres); 0 for another.
double metres_per(const std::string& unit);
/// The length units parse_column_header recognises.
const std::vector<std::string>& length_units();

/// `text` split at every `sep` (empty parts kept).
std::vector<std::string> split_fields(const std::string& text, char sep);
/// `field` without the blanks and double quotes around it.
std::string trimmed_field(const std::string& field);

/// Splits `csv` into its header and rows. A leading UTF-8 byte-order mark, blank lines and
/// Windows line ends (CRLF) are accepted; fields are separated by the header's separator (a
/// tab if it has one, else ';' if it has one, else ',') and trimmed of blanks and double
/// quotes. With ';' or a tab between fields a decimal comma is read as a point ("0,5" is 0.5, as
/// a spreadsheet in such a locale writes). Throws InvalidInput naming `source` and the line: a
/// row with another number of fields than the header (a ';' in a row of a ',' table said so),
/// or no header at all (`expected` says what the header should be).
CsvTable read_csv_table(const std::string& source, const std::string& csv, const std::string& expected);

}  // namespace vfbeam::cli
