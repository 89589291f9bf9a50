#include "examples/rcdpr/csv_table.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace rcdpr::tool {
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

}  // namespace

int CsvTable::Column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return static_cast<int>(i);
  }
  throw std::runtime_error("CSV table has no column '" + name + "'");
}

CsvTable ReadCsv(const std::string& path, const std::vector<std::string>& required_columns) {
  std::ifstream file(path);
  if (!file) throw std::runtime_error(path + ": cannot open the CSV file");
  CsvTable table;
  std::string line;
  int line_number = 0;
  std::vector<std::vector<double>> rows;
  while (std::getline(file, line)) {
    ++line_number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::vector<std::string> cells = SplitLine(line);
    if (table.header.empty()) {
      table.header = cells;
      continue;
    }
    if (cells.size() != table.header.size()) {
      throw std::runtime_error(path + ":" + std::to_string(line_number) + ": expected " +
                               std::to_string(table.header.size()) + " values, got " + std::to_string(cells.size()));
    }
    std::vector<double> row;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      std::size_t used = 0;
      double value = 0.0;
      try {
        value = std::stod(cells[c], &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != cells[c].size() || !std::isfinite(value)) {
        throw std::runtime_error(path + ":" + std::to_string(line_number) + ": column '" + table.header[c] +
                                 "': expected a finite number, got '" + cells[c] + "'");
      }
      row.push_back(value);
    }
    rows.push_back(std::move(row));
  }
  if (table.header.empty() || rows.empty()) throw std::runtime_error(path + ": no header and data rows");
  for (const std::string& name : required_columns) {
    bool found = false;
    for (const std::string& column : table.header) found = found || column == name;
    if (!found) throw std::runtime_error(path + ":1: missing column '" + name + "'");
  }
  table.rows.resize(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(table.header.size()));
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (std::size_t c = 0; c < rows[r].size(); ++c) table.rows(r, c) = rows[r][c];
  }
  return table;
}

std::string FormatCsv(const std::vector<std::string>& header, const Eigen::Ref<const Eigen::MatrixXd>& rows) {
  std::string text;
  for (std::size_t c = 0; c < header.size(); ++c) text += (c ? "," : "") + header[c];
  text += "\n";
  char buffer[32];
  for (Eigen::Index r = 0; r < rows.rows(); ++r) {
    for (Eigen::Index c = 0; c < rows.cols(); ++c) {
      std::snprintf(buffer, sizeof(buffer), "%s%.10g", c ? "," : "", rows(r, c));
      text += buffer;
    }
    text += "\n";
  }
  return text;
}

}  // namespace rcdpr::tool
