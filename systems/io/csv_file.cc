#include "systems/io/csv_file.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <system_error>

#include "systems/io/atomic_file.h"

namespace rcdpr::systems {
namespace {

std::vector<std::string> SplitLine(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream stream(line);
  std::string cell;
  while (std::getline(stream, cell, ',')) {
    const auto first = cell.find_first_not_of(" \t\r");
    const auto last = cell.find_last_not_of(" \t\r");
    cells.push_back(first == std::string::npos ? "" : cell.substr(first, last - first + 1));
  }
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

void CheckText(const std::string& text) {
  if (text.find_first_of(",\"\r\n") != std::string::npos) {
    throw std::invalid_argument("CsvWriter: the cell '" + text + "' holds a comma, a quote or a line break");
  }
}

std::string JoinHeader(const std::vector<std::string>& header) {
  std::string line;
  for (std::size_t c = 0; c < header.size(); ++c) line += (c ? "," : "") + header[c];
  return line + "\n";
}

}  // namespace

int CsvTable::Column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return static_cast<int>(i);
  }
  throw std::runtime_error("CSV table has no column '" + name + "'");
}

CsvTable ReadCsv(const std::string& path, const std::vector<std::string>& required_columns, const CsvLimits& limits) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw std::runtime_error(path + ": cannot open the CSV file");
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (!error && size > limits.max_bytes) {
    throw std::runtime_error(path + ": " + std::to_string(size) + " bytes, more than the " +
                             std::to_string(limits.max_bytes) + " a CSV file may have here");
  }
  std::ostringstream text;
  text << file.rdbuf();
  if (file.bad()) throw std::runtime_error(path + ": reading the CSV file failed");
  return ParseCsv(text.str(), path, required_columns, limits);
}

CsvTable ParseCsv(const std::string& text, const std::string& path, const std::vector<std::string>& required_columns,
                  const CsvLimits& limits) {
  if (text.size() > limits.max_bytes) {
    throw std::runtime_error(path + ": " + std::to_string(text.size()) + " bytes, more than the " +
                             std::to_string(limits.max_bytes) + " a CSV file may have here");
  }
  // A UTF-8 byte-order mark (spreadsheets write one) is not part of the first column's name.
  const std::string_view bom = "\xEF\xBB\xBF";
  std::istringstream file(text.compare(0, bom.size(), bom) == 0 ? text.substr(bom.size()) : text);
  CsvTable table;
  std::string line;
  int line_number = 0;
  std::vector<std::vector<double>> rows;
  while (std::getline(file, line)) {
    ++line_number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::vector<std::string> cells = SplitLine(line);
    if (table.header.empty()) {
      for (std::size_t c = 0; c < cells.size(); ++c) {
        for (std::size_t before = 0; before < c; ++before) {
          if (cells[before] == cells[c]) {
            throw std::runtime_error(path + ":" + std::to_string(line_number) + ": column '" + cells[c] +
                                     "' is named twice (columns " + std::to_string(before + 1) + " and " +
                                     std::to_string(c + 1) + ")");
          }
        }
      }
      table.header = cells;
      continue;
    }
    if (rows.size() >= limits.max_rows) {
      throw std::runtime_error(path + ":" + std::to_string(line_number) + ": more than the " +
                               std::to_string(limits.max_rows) + " data rows a CSV file may have here");
    }
    if (cells.size() != table.header.size()) {
      throw std::runtime_error(path + ":" + std::to_string(line_number) + ": expected " +
                               std::to_string(table.header.size()) + " values, got " + std::to_string(cells.size()));
    }
    std::vector<double> row;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      // std::from_chars: exact, independent of the locale, and subnormal numbers are numbers.
      const char* end = cells[c].data() + cells[c].size();
      double value = 0.0;
      const auto [stop, error] = std::from_chars(cells[c].data(), end, value);
      if (cells[c].empty() || error != std::errc() || stop != end || !std::isfinite(value)) {
        throw std::runtime_error(path + ":" + std::to_string(line_number) + ": column '" + table.header[c] +
                                 "': expected a finite number, got '" + cells[c] + "'");
      }
      row.push_back(value);
    }
    rows.push_back(std::move(row));
    table.line_numbers.push_back(line_number);
  }
  if (table.header.empty() || rows.empty()) throw std::runtime_error(path + ": no header and data rows");
  for (const std::string& required : required_columns) {
    bool found = false;
    for (const std::string& column : table.header) found = found || column == required;
    if (!found) throw std::runtime_error(path + ":1: missing column '" + required + "'");
  }
  table.rows.resize(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(table.header.size()));
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (std::size_t c = 0; c < rows[r].size(); ++c) table.rows(r, c) = rows[r][c];
  }
  return table;
}

std::string FormatShortest(double value) {
  char buffer[32];
  const std::to_chars_result result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  if (result.ec != std::errc()) throw std::logic_error("FormatShortest: std::to_chars failed");
  return std::string(buffer, result.ptr);
}

CsvCell::CsvCell(double value) : text_(FormatShortest(value)) {}
CsvCell::CsvCell(int value) : text_(std::to_string(value)) {}
CsvCell::CsvCell(long value) : text_(std::to_string(value)) {}
CsvCell::CsvCell(long long value) : text_(std::to_string(value)) {}
CsvCell::CsvCell(unsigned long value) : text_(std::to_string(value)) {}
CsvCell::CsvCell(unsigned long long value) : text_(std::to_string(value)) {}
CsvCell::CsvCell(const char* text) : text_(text) { CheckText(text_); }
CsvCell::CsvCell(const std::string& text) : text_(text) { CheckText(text_); }

CsvWriter::CsvWriter(std::vector<std::string> header) : CsvWriter(std::move(header), "") {}

CsvWriter::CsvWriter(std::vector<std::string> header, std::string body)
    : header_(std::move(header)), body_(std::move(body)) {
  if (header_.empty()) throw std::invalid_argument("CsvWriter: the header names no column");
  for (const std::string& name : header_) CheckText(name);
  if (!body_.empty() && body_.back() != '\n')
    throw std::invalid_argument("CsvWriter: the rows to continue do not end a line");
  for (char c : body_) num_rows_ += c == '\n' ? 1 : 0;
}

void CsvWriter::AddRow(const std::vector<CsvCell>& cells) {
  if (cells.size() != header_.size()) {
    throw std::invalid_argument("CsvWriter: a row of " + std::to_string(cells.size()) + " cells for " +
                                std::to_string(header_.size()) + " columns");
  }
  for (std::size_t c = 0; c < cells.size(); ++c) {
    if (c > 0) body_ += ',';
    body_ += cells[c].text();
  }
  body_ += '\n';
  ++num_rows_;
}

void CsvWriter::AddNumericRow(const Eigen::Ref<const Eigen::RowVectorXd>& values) {
  std::vector<CsvCell> cells;
  cells.reserve(static_cast<std::size_t>(values.size()));
  for (Eigen::Index c = 0; c < values.size(); ++c) cells.emplace_back(values[c]);
  AddRow(cells);
}

std::string CsvWriter::Text() const { return JoinHeader(header_) + body_; }

void CsvWriter::Write(const std::string& path) const { WriteFileAtomically(path, Text(), "CsvWriter"); }

}  // namespace rcdpr::systems
