#include "experiments/training/sweep_figure.h"

#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "experiments/reporting/gnuplot.h"

namespace rcdpr::experiments {

void PlotSweepEvaluations(const std::string& png, const std::string& title, const std::vector<std::string>& runs,
                          const std::vector<std::string>& labels) {
  if (runs.empty() || runs.size() != labels.size()) {
    throw std::invalid_argument("PlotSweepEvaluations: one label per run, at least one run");
  }
  // One "plot" line per panel: column 4 is mean_rmse_mm, 7 mean_phi_rms_deg, of env_steps (2).
  const auto panel = [&](int column) {
    std::ostringstream plot;
    plot << "plot ";
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const std::string evaluations = (std::filesystem::path(runs[i]) / "evaluations.csv").string();
      if (!std::filesystem::exists(evaluations)) {
        throw std::runtime_error(evaluations + ": no such file (the run's held-out evaluations)");
      }
      plot << (i == 0 ? "" : ", ") << GnuplotQuote(evaluations) << " using 2:" << column
           << " skip 1 with linespoints lw 2 title " << GnuplotQuote(labels[i]);
    }
    return plot.str() + "\n";
  };
  std::ostringstream script;
  script << "set terminal pngcairo size 1200,800 font ',10'\nset output " << GnuplotQuote(png + ".tmp") << "\n"
         << "set datafile separator ','\nset grid\nset key top right noenhanced\n"
         << "set multiplot layout 2,1 title " << GnuplotQuote(title) << " noenhanced\n"
         << "set xlabel 'environment steps'\nset ylabel 'held-out position RMSE [mm]'\nset logscale y\n"
         << panel(4) << "set ylabel 'held-out phi RMS [deg]'\n"
         << panel(7) << "unset multiplot\n";
  RenderWithGnuplot(script.str(), png + ".tmp", png);
}

}  // namespace rcdpr::experiments
