#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace rcdpr::tool {

// A numeric CSV file: one header line of column names, then one row of numbers per line.
struct CsvTable {
  std::vector<std::string> header;
  Eigen::MatrixXd rows;  // one row per data line

  // The column named `name`; throws std::runtime_error when absent.
  int Column(const std::string& name) const;
};

// Reads `path`; every column of `required_columns` must be present. Throws std::runtime_error
// naming the file, line and column for anything that is not a finite number, a short or long row,
// a missing column or an empty table.
CsvTable ReadCsv(const std::string& path, const std::vector<std::string>& required_columns);
// CSV text with `header` and `rows`, numbers to 10 significant digits.
std::string FormatCsv(const std::vector<std::string>& header, const Eigen::Ref<const Eigen::MatrixXd>& rows);

}  // namespace rcdpr::tool
