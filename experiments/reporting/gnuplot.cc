#include "experiments/reporting/gnuplot.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "systems/io/atomic_file.h"

namespace rcdpr::experiments {

bool GnuplotAvailable() { return std::system("command -v gnuplot > /dev/null 2>&1") == 0; }

std::string GnuplotQuote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("''") : std::string(1, c);
  return quoted + "'";
}

void RenderWithGnuplot(const std::string& script, const std::string& temporary_png, const std::string& png) {
  // gnuplot's messages go to a side file, shown only when it fails.
  const std::string messages = png + ".gnuplot.log";
  FILE* pipe = popen(("gnuplot > " + GnuplotQuote(messages) + " 2>&1").c_str(), "w");
  if (pipe == nullptr) throw std::runtime_error("cannot start gnuplot to draw " + png);
  std::fwrite(script.data(), 1, script.size(), pipe);
  const int status = pclose(pipe);
  std::ifstream log(messages);
  const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  std::remove(messages.c_str());
  if (status != 0) {
    std::remove(temporary_png.c_str());
    throw std::runtime_error("gnuplot failed (status " + std::to_string(status) + ") drawing " + png + ":\n" + text);
  }
  systems::ReplaceAtomically(temporary_png, png, "gnuplot");
}

void RenderWithGnuplotData(const std::string& script, const std::string& data_path, const std::string& temporary_png,
                           const std::string& png) {
  try {
    RenderWithGnuplot(script, temporary_png, png);
  } catch (...) {
    std::filesystem::remove(data_path);
    throw;
  }
  std::filesystem::remove(data_path);
}

}  // namespace rcdpr::experiments
