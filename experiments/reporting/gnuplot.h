#pragma once

#include <string>

namespace rcdpr::experiments {

// Plots are drawn by gnuplot (Debian: gnuplot-nox), optional at run time: the tool checks for it,
// says so when it is missing, and always writes its CSV files regardless.
bool GnuplotAvailable();
// Runs `script` with gnuplot; the script must write its figure to `temporary_png`, which then
// replaces `png` atomically. Throws std::runtime_error when gnuplot fails.
void RenderWithGnuplot(const std::string& script, const std::string& temporary_png, const std::string& png);
// RenderWithGnuplot for a script that reads the data file `data_path`, which is removed afterwards
// whether gnuplot succeeded or not.
void RenderWithGnuplotData(const std::string& script, const std::string& data_path, const std::string& temporary_png,
                           const std::string& png);
// Quotes a path for a gnuplot script.
std::string GnuplotQuote(const std::string& text);

}  // namespace rcdpr::experiments
