#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace rcdpr::systems {

// A numeric CSV file as read: one header line of column names, then one row of numbers per line.
struct CsvTable {
  std::vector<std::string> header;
  Eigen::MatrixXd rows;           // one row per data line
  std::vector<int> line_numbers;  // the file line (1-based) of each row, for messages

  // The column named `name`; throws std::runtime_error when absent.
  int Column(const std::string& name) const;
};

// The largest CSV file ReadCsv and ParseCsv take, in bytes and in data rows: checked before the
// file is read and as rows are stored, so that a runaway file fails at once instead of exhausting
// memory. A 600 s closed-loop log at a 1 ms log period is 600,000 rows of about 250 bytes.
struct CsvLimits {
  std::size_t max_bytes = std::size_t{512} << 20;  // 512 MiB
  std::size_t max_rows = 2000000;
};

// Reads `path`; every column of `required_columns` must be present. Blank lines are skipped, and a
// UTF-8 byte-order mark before the header. Throws std::runtime_error naming the file, line and
// column for anything that is not a finite number, a short or long row, a missing column, a column
// named twice, an empty table, or a file beyond `limits`.
CsvTable ReadCsv(const std::string& path, const std::vector<std::string>& required_columns,
                 const CsvLimits& limits = {});
// The same for CSV text, reported as the file `path`.
CsvTable ParseCsv(const std::string& text, const std::string& path, const std::vector<std::string>& required_columns,
                  const CsvLimits& limits = {});

// One cell of a CsvWriter row: a number or a name.
class CsvCell {
 public:
  CsvCell(double value);  // NOLINT: implicit, so that rows read as lists of values
  CsvCell(int value);
  CsvCell(long value);
  CsvCell(long long value);
  CsvCell(unsigned long value);
  CsvCell(unsigned long long value);
  CsvCell(const char* text);
  CsvCell(const std::string& text);

  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

// The one writer of CSV files in this project. Numbers are written in the shortest form that reads
// back to the same double (std::to_chars), so no file chooses a precision and none loses digits;
// integers as integers; text as given (it may not hold a comma, a quote or a line break: there is
// no quoting). Non-finite numbers are written as nan, inf, -inf (ReadCsv rejects them).
class CsvWriter {
 public:
  explicit CsvWriter(std::vector<std::string> header);
  // Continues the rows `body` that a CsvWriter with the same header wrote earlier (e.g. kept in a
  // checkpoint to be continued after a resume).
  CsvWriter(std::vector<std::string> header, std::string body);

  // Appends one row; throws std::invalid_argument unless it has one cell per column.
  void AddRow(const std::vector<CsvCell>& cells);
  void AddNumericRow(const Eigen::Ref<const Eigen::RowVectorXd>& values);

  const std::vector<std::string>& header() const { return header_; }
  int num_rows() const { return num_rows_; }
  const std::string& body() const { return body_; }  // the rows, without the header line
  std::string Text() const;                          // the header line and the rows
  // Writes Text() to `path` with WriteFileAtomically.
  void Write(const std::string& path) const;

 private:
  std::vector<std::string> header_;
  std::string body_;
  int num_rows_ = 0;
};

// The shortest decimal text that reads back to `value` exactly ("0.1", "1e-07", "nan").
std::string FormatShortest(double value);

}  // namespace rcdpr::systems
