// Fails (exit 1) unless CSV files A and B have the same header and, row by row, the same cells but
// in the ignored columns, numbers agreeing to a relative tolerance and every other cell exactly:
//   same_csv_within A B TOLERANCE [IGNORED_COLUMN...]
// The tolerance is for results that are the same computation on another instruction set (AVX2
// against AVX-512 reorders Eigen's sums; the last bits differ), not a licence for other changes.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

std::vector<std::string> Cells(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream stream(line);
  std::string cell;
  while (std::getline(stream, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

bool Number(const std::string& text, double* value) {
  if (text.empty()) return false;
  char* end = nullptr;
  *value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size();
}

std::vector<std::string> Lines(const char* path) {
  std::ifstream file(path);
  if (!file) {
    std::fprintf(stderr, "cannot read %s\n", path);
    std::exit(1);
  }
  std::vector<std::string> lines;
  for (std::string line; std::getline(file, line);) lines.push_back(line);
  return lines;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: same_csv_within A B TOLERANCE [IGNORED_COLUMN...]\n");
    return 2;
  }
  const std::vector<std::string> a = Lines(argv[1]), b = Lines(argv[2]);
  const double tolerance = std::strtod(argv[3], nullptr);
  if (a.size() != b.size() || a.empty()) {
    std::fprintf(stderr, "%s has %zu lines, %s %zu\n", argv[1], a.size(), argv[2], b.size());
    return 1;
  }
  if (a[0] != b[0]) {
    std::fprintf(stderr, "the headers differ:\n  %s\n  %s\n", a[0].c_str(), b[0].c_str());
    return 1;
  }
  const std::vector<std::string> names = Cells(a[0]);
  std::vector<bool> ignored(names.size(), false);
  for (int i = 4; i < argc; ++i) {
    for (size_t c = 0; c < names.size(); ++c) ignored[c] = ignored[c] || names[c] == argv[i];
  }
  for (size_t row = 1; row < a.size(); ++row) {
    const std::vector<std::string> x = Cells(a[row]), y = Cells(b[row]);
    bool same = x.size() == names.size() && y.size() == names.size();
    for (size_t c = 0; same && c < names.size(); ++c) {
      if (ignored[c] || x[c] == y[c]) continue;
      double u = 0.0, v = 0.0;
      same = Number(x[c], &u) && Number(y[c], &v) &&
             std::abs(u - v) <= tolerance * std::max({std::abs(u), std::abs(v), 1e-300});
      if (!same) {
        std::fprintf(stderr, "line %zu, column %s: %s against %s\n", row, names[c].c_str(), x[c].c_str(), y[c].c_str());
      }
    }
    if (!same) {
      std::fprintf(stderr, "line %zu differs:\n  %s\n  %s\n", row, a[row].c_str(), b[row].c_str());
      return 1;
    }
  }
  std::printf("%s and %s: %zu rows alike to a relative %g\n", argv[1], argv[2], a.size() - 1, tolerance);
  return 0;
}
