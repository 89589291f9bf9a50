#include "examples/rcdpr/csv_table.h"

#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "examples/rcdpr/atomic_file.h"

namespace rcdpr::tool {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

std::string Write(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  WriteFileAtomically(path, text);
  return path;
}

TEST(CsvTable, RoundTripsThroughFormatAndRead) {
  Eigen::MatrixXd rows(2, 3);
  rows << 0.0, 1.5, -2.25, 0.1, 1e-9, 3.0;
  const std::string path = Write("table.csv", FormatCsv({"t", "a", "b"}, rows));
  const CsvTable table = ReadCsv(path, {"t", "b"});
  EXPECT_EQ(table.header, (std::vector<std::string>{"t", "a", "b"}));
  EXPECT_EQ(table.rows, rows);
  EXPECT_EQ(table.Column("b"), 2);
}

TEST(CsvTable, NamesFileLineAndColumnOfBadCells) {
  const std::string bad = Write("bad.csv", "t,a\n0,1\n0.1,x\n");
  EXPECT_THAT([&] { ReadCsv(bad, {}); },
              ThrowsMessage<std::runtime_error>(HasSubstr("bad.csv:3: column 'a': expected a finite number, got 'x'")));
  const std::string short_row = Write("short.csv", "t,a\n0\n");
  EXPECT_THAT([&] { ReadCsv(short_row, {}); },
              ThrowsMessage<std::runtime_error>(HasSubstr("short.csv:2: expected 2 values, got 1")));
  const std::string missing = Write("missing.csv", "t,a\n0,1\n");
  EXPECT_THAT([&] { ReadCsv(missing, {"t", "tau1"}); },
              ThrowsMessage<std::runtime_error>(HasSubstr("missing.csv:1: missing column 'tau1'")));
  EXPECT_THAT([] { ReadCsv("/nonexistent.csv", {}); },
              ThrowsMessage<std::runtime_error>(HasSubstr("/nonexistent.csv: cannot open")));
}

TEST(AtomicFile, LeavesNoTemporaryBehind) {
  const std::string path = Write("atomic.txt", "hello");
  std::ifstream temporary(path + ".tmp");
  EXPECT_FALSE(temporary.good());
  std::ifstream file(path);
  std::string text;
  std::getline(file, text);
  EXPECT_EQ(text, "hello");
}

}  // namespace
}  // namespace rcdpr::tool
