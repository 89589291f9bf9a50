#include "systems/io/csv_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>

#include "systems/io/atomic_file.h"

namespace rcdpr::systems {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

std::string Write(const std::string& name, const std::string& text) {
  std::string path = ::testing::TempDir() + name;
  WriteFileAtomically(path, text);
  return path;
}

TEST(CsvFile, RoundTripsEveryDoubleExactly) {
  // Shortest round-trip text: values that need all 17 digits, tiny and huge ones, negative zero.
  Eigen::MatrixXd rows(2, 4);
  rows << 0.1, 1.0 / 3.0, -2.2250738585072014e-308, 1e300, std::nextafter(1.0, 2.0), -0.0, 123456789.125, 5e-324;
  CsvWriter csv({"t", "a", "b", "c"});
  for (Eigen::Index r = 0; r < rows.rows(); ++r) csv.AddNumericRow(rows.row(r));
  const CsvTable table = ReadCsv(Write("table.csv", csv.Text()), {"t", "b"});
  EXPECT_EQ(table.header, (std::vector<std::string>{"t", "a", "b", "c"}));
  for (Eigen::Index r = 0; r < rows.rows(); ++r) {
    for (Eigen::Index c = 0; c < rows.cols(); ++c) EXPECT_EQ(table.rows(r, c), rows(r, c)) << r << "," << c;
  }
  EXPECT_EQ(table.Column("b"), 2);
  EXPECT_EQ(table.line_numbers, (std::vector<int>{2, 3}));
}

TEST(CsvFile, WritesTheShortestTextOfEachNumber) {
  EXPECT_EQ(FormatShortest(0.1), "0.1");
  EXPECT_EQ(FormatShortest(2.5), "2.5");
  EXPECT_EQ(FormatShortest(1e-7), "1e-07");
  EXPECT_EQ(FormatShortest(0.30000000000000004), "0.30000000000000004");
  EXPECT_EQ(FormatShortest(std::numeric_limits<double>::quiet_NaN()), "nan");
  CsvWriter csv({"name", "index", "seed", "value"});
  csv.AddRow({"pi3", 7, 18446744073709551615ULL, -1.25});
  EXPECT_EQ(csv.Text(), "name,index,seed,value\npi3,7,18446744073709551615,-1.25\n");
}

TEST(CsvFile, ContinuesEarlierRows) {
  CsvWriter first({"a", "b"});
  first.AddRow({1, 2.5});
  CsvWriter continued({"a", "b"}, first.body());
  continued.AddRow({2, 3.5});
  EXPECT_EQ(continued.num_rows(), 2);
  EXPECT_EQ(continued.Text(), "a,b\n1,2.5\n2,3.5\n");
  EXPECT_THAT([] { CsvWriter({"a"}, "1"); }, ThrowsMessage<std::invalid_argument>(HasSubstr("do not end a line")));
}

TEST(CsvFile, RejectsRowsThatDoNotFitAndCellsThatWouldBreakTheFormat) {
  CsvWriter csv({"a", "b"});
  EXPECT_THAT([&] { csv.AddRow({1.0}); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("a row of 1 cells for 2 columns")));
  EXPECT_THAT(
      [&] {
        csv.AddRow({"x,y", 1.0});
      },
      ThrowsMessage<std::invalid_argument>(HasSubstr("the cell 'x,y' holds a comma")));
  EXPECT_THAT([] { CsvWriter({}); }, ThrowsMessage<std::invalid_argument>(HasSubstr("names no column")));
  EXPECT_EQ(csv.num_rows(), 0);
}

TEST(CsvFile, NamesFileLineAndColumnOfBadCells) {
  const std::string bad = Write("bad.csv", "t,a\n0,1\n\n0.1,x\n");
  EXPECT_THAT([&] { ReadCsv(bad, {}); },
              ThrowsMessage<std::runtime_error>(HasSubstr("bad.csv:4: column 'a': expected a finite number, got 'x'")));
  const std::string not_finite = Write("nan.csv", "t,a\n0,nan\n");
  EXPECT_THAT(
      [&] { ReadCsv(not_finite, {}); },
      ThrowsMessage<std::runtime_error>(HasSubstr("nan.csv:2: column 'a': expected a finite number, got 'nan'")));
  const std::string short_row = Write("short.csv", "t,a\n0\n");
  EXPECT_THAT([&] { ReadCsv(short_row, {}); },
              ThrowsMessage<std::runtime_error>(HasSubstr("short.csv:2: expected 2 values, got 1")));
  const std::string missing = Write("missing.csv", "t,a\n0,1\n");
  EXPECT_THAT(
      [&] {
        ReadCsv(missing, {"t", "tau1"});
      },
      ThrowsMessage<std::runtime_error>(HasSubstr("missing.csv:1: missing column 'tau1'")));
  EXPECT_THAT([] { ReadCsv("/nonexistent.csv", {}); },
              ThrowsMessage<std::runtime_error>(HasSubstr("/nonexistent.csv: cannot open")));
}

std::string ReadText(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
}

// D8: bounded before the rows are stored (the file's size before it is read); D15: a column named
// twice is an error, not a second column silently ignored; a spreadsheet's byte-order mark is not
// part of the first column's name.
TEST(CsvFile, BoundsTheFileNamesARepeatedColumnAndSkipsAByteOrderMark) {
  CsvLimits limits;
  limits.max_rows = 3;
  const std::string four_rows = "t,a\n0,1\n1,2\n2,3\n3,4\n";
  EXPECT_EQ(ParseCsv("t,a\n0,1\n1,2\n2,3\n", "three.csv", {"t"}, limits).rows.rows(), 3);
  EXPECT_THAT(
      [&] { ParseCsv(four_rows, "four.csv", {"t"}, limits); },
      ThrowsMessage<std::runtime_error>(HasSubstr("four.csv:5: more than the 3 data rows a CSV file may have")));
  limits = CsvLimits();
  limits.max_bytes = 10;
  const std::string path = Write("csv_bounded.csv", four_rows);
  EXPECT_THAT(
      [&] { ReadCsv(path, {"t"}, limits); },
      ThrowsMessage<std::runtime_error>(HasSubstr(path + ": 20 bytes, more than the 10 a CSV file may have here")));
  EXPECT_EQ(ReadCsv(path, {"t"}).rows.rows(), 4);  // the default limits are far larger

  EXPECT_THAT(
      [&] { ParseCsv("t,tau1,tau2,tau1\n0,1,2,3\n", "twice.csv", {"t"}); },
      ThrowsMessage<std::runtime_error>(HasSubstr("twice.csv:1: column 'tau1' is named twice (columns 2 and 4)")));
  const CsvTable marked = ParseCsv("\xEF\xBB\xBFt,a\n0,1\n", "marked.csv", {"t", "a"});
  EXPECT_EQ(marked.header.front(), "t");
}

TEST(AtomicFile, ReplacesTheFileAndLeavesNoTemporaryBehind) {
  const std::string path = Write("atomic.txt", "first");
  Write("atomic.txt", "second");
  EXPECT_EQ(ReadText(path), "second");
  std::ifstream temporary(TemporaryPathFor(path));
  EXPECT_FALSE(temporary.good());
}

TEST(AtomicFile, AFailedWriteLeavesTheOldFile) {
  const std::string path = Write("kept.txt", "old");
  // The temporary cannot be created when a directory stands in its place.
  ASSERT_EQ(std::system(("mkdir -p '" + TemporaryPathFor(path) + "'").c_str()), 0);
  EXPECT_THAT(
      [&] { WriteFileAtomically(path, "new", "Test"); },
      ThrowsMessage<std::runtime_error>(HasSubstr("Test: cannot open '" + TemporaryPathFor(path) + "' for writing")));
  EXPECT_EQ(ReadText(path), "old");
  EXPECT_THAT([] { WriteFileAtomically("/nonexistent_dir/x.txt", "x"); },
              ThrowsMessage<std::runtime_error>(HasSubstr("cannot open")));
}

TEST(AtomicFile, MovesAnotherProgramsFileIntoPlace) {
  const std::string temporary = Write("made_elsewhere.tmp", "figure");
  const std::string path = ::testing::TempDir() + "figure.png";
  ReplaceAtomically(temporary, path);
  EXPECT_EQ(ReadText(path), "figure");
  EXPECT_THAT([&] { ReplaceAtomically(temporary, path, "Test"); },
              ThrowsMessage<std::runtime_error>(HasSubstr("Test: cannot open '" + temporary + "'")));
}

}  // namespace
}  // namespace rcdpr::systems
