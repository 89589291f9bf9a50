#include "experiments/robustness/robustness_report.h"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "experiments/reporting/gnuplot.h"
#include "experiments/reporting/text_format.h"
#include "systems/io/atomic_file.h"
#include "systems/io/csv_file.h"

namespace rcdpr::experiments {
namespace {

std::string LevelText(double level) { return systems::FormatShortest(level); }

std::string HeadingOf(const std::string& column) { return RunColumns()[RunColumnIndex(column)].heading; }

// "diverged 2, failed 1" for a summary with runs that did not complete, else "".
std::string Outcomes(const LevelSummary& summary) {
  std::string text;
  if (summary.diverged > 0) text += StringPrintf(" %d diverged", summary.diverged);
  if (summary.failed > 0) text += StringPrintf(" %d failed", summary.failed);
  return text;
}

// One axis's table in one column: a row per controller, a cell per level.
std::string FormatAxisTable(const RobustnessResult& result, std::size_t axis, const std::string& column) {
  const RobustnessAxis& a = result.study.axes[axis];
  int width = 16;
  for (const std::string& name : result.controllers) width = std::max(width, static_cast<int>(name.size()) + 2);
  std::string text = StringPrintf("%-*s", width, HeadingOf(column).c_str());
  for (double level : a.levels) text += StringPrintf(" %22s", LevelText(level).c_str());
  text += "\n";
  for (std::size_t c = 0; c < result.controllers.size(); ++c) {
    text += StringPrintf("%-*s", width, (result.controllers[c] + (result.learned[c] ? " *" : "")).c_str());
    for (std::size_t l = 0; l < a.levels.size(); ++l) {
      const LevelSummary s = SummarizeLevel(result, axis, l, c, column);
      const std::string cell = s.completed == 0 ? "-" : StringPrintf("%.4g +- %.2g", s.value.mean, s.value.half_width);
      text += StringPrintf(" %22s", (cell + Outcomes(s)).c_str());
    }
    text += "\n";
  }
  return text;
}

// "holds at 0.7, 1.3; reversed at 1; not distinguishable at 0.85, 1.15" for one axis and column.
std::string FormatAxisVerdicts(const RobustnessResult& result, const std::vector<RobustnessVerdict>& verdicts,
                               std::size_t axis, const std::string& column) {
  const std::vector<std::string> kinds = {"holds", "reversed", "not distinguishable", "untestable"};
  std::string text;
  for (const std::string& kind : kinds) {
    std::string levels;
    for (const RobustnessVerdict& v : verdicts) {
      if (v.axis != axis || v.column != column || v.verdict != kind) continue;
      levels += (levels.empty() ? "" : ", ") + LevelText(result.study.axes[axis].levels[v.level]);
    }
    if (!levels.empty()) text += (text.empty() ? "" : "; ") + kind + " at " + levels;
  }
  return text;
}

}  // namespace

std::string FormatRobustnessReport(const RobustnessResult& result, const std::vector<RobustnessVerdict>& verdicts) {
  std::string text = StringPrintf(
      "%zu references (seeds %llu..%llu), %zu sets of trained actors, %d %s, %.1f s; mean +- 95%% half-width "
      "across the training seeds (* learned tensions); a run diverged when its position error exceeded %.4g mm\n",
      result.seeds.size(), static_cast<unsigned long long>(result.seeds.front()),
      static_cast<unsigned long long>(result.seeds.back()), result.set_labels.size(), result.workers,
      result.on_ranks ? "MPI ranks" : "worker processes", result.wall_time_s, result.divergence_mm);
  for (std::size_t a = 0; a < result.study.axes.size(); ++a) {
    const RobustnessAxis& axis = result.study.axes[a];
    text += "\n" +
            (axis.IsScenario() ? "scenario " + axis.name + " (0: the configuration's robot, 1: the scenario)"
                               : "axis " + axis.name) +
            ":\n";
    for (const std::string& column : RobustnessColumns()) text += FormatAxisTable(result, a, column);
  }
  text +=
      "\ndoes learning pay? the best learned controller against the best model-based one of equal or lower "
      "cost, per level (95% intervals of learned - model-based):\n";
  for (std::size_t a = 0; a < result.study.axes.size(); ++a) {
    for (const std::string& column : RobustnessColumns()) {
      text += StringPrintf("  %-28s %-12s %s\n", result.study.axes[a].name.c_str(), column.c_str(),
                           FormatAxisVerdicts(result, verdicts, a, column).c_str());
    }
  }
  return text;
}

void WriteRobustnessCsv(const RobustnessResult& result, const std::string& path) {
  std::vector<std::string> header = {"controller", "learned", "axis", "level", "reference", "training_seed", "outcome"};
  for (const RunColumn& column : RunColumns()) header.push_back(column.name);
  systems::CsvWriter csv(header);
  for (std::size_t a = 0; a < result.study.axes.size(); ++a) {
    const RobustnessAxis& axis = result.study.axes[a];
    for (std::size_t l = 0; l < axis.levels.size(); ++l) {
      for (std::size_t c = 0; c < result.controllers.size(); ++c) {
        for (std::size_t s = 0; s < result.SetsOf(c); ++s) {
          for (std::size_t r = 0; r < result.seeds.size(); ++r) {
            const StudyRun& run = result.At(a, l, c, s, r);
            std::vector<systems::CsvCell> row = {result.controllers[c],
                                                 result.learned[c] ? 1 : 0,
                                                 axis.name,
                                                 axis.levels[l],
                                                 static_cast<unsigned long long>(result.seeds[r]),
                                                 result.per_set[c] ? result.set_labels[s] : std::string("none"),
                                                 RunOutcomeName(run.outcome)};
            for (const RunColumn& column : RunColumns()) row.emplace_back(column.value(run.run));
            csv.AddRow(row);
          }
        }
      }
    }
  }
  csv.Write(path);
}

void WriteRobustnessVerdictsCsv(const RobustnessResult& result, const std::vector<RobustnessVerdict>& verdicts,
                                const std::string& path) {
  systems::CsvWriter csv(
      {"axis", "level", "column", "learned", "model_based", "mean", "ci_low", "ci_high", "n", "basis", "verdict"});
  for (const RobustnessVerdict& v : verdicts) {
    std::string basis = v.basis.empty() ? v.reason : v.basis;
    std::replace(basis.begin(), basis.end(), ',', ';');
    csv.AddRow({result.study.axes[v.axis].name, result.study.axes[v.axis].levels[v.level], v.column, v.learned,
                v.model_based, v.difference.mean, v.difference.low(), v.difference.high(), v.difference.n, basis,
                v.verdict});
  }
  csv.Write(path);
}

void PlotRobustnessAxis(const RobustnessResult& result, std::size_t axis, const std::string& directory) {
  const RobustnessAxis& a = result.study.axes[axis];
  // One data block per column and controller: level index, level, mean, low, high (the levels at
  // equal spacing, in the study's order: a stiffness axis runs from rigid, 0, down to soft). The
  // palette has 8 colours: the ninth controller on is dashed, each with a point type of its own.
  std::ostringstream data;
  for (const std::string& column : RobustnessColumns()) {
    for (std::size_t c = 0; c < result.controllers.size(); ++c) {
      for (std::size_t l = 0; l < a.levels.size(); ++l) {
        const LevelSummary s = SummarizeLevel(result, axis, l, c, column);
        if (s.completed == 0) continue;
        data << l << " " << systems::FormatShortest(a.levels[l]) << " " << s.value.mean << " " << s.value.low() << " "
             << s.value.high() << "\n";
      }
      data << "\n\n";
    }
  }
  const std::filesystem::path folder = directory;
  const std::string stem = "robustness_" + a.name;
  const std::string data_path = (folder / (stem + ".dat.tmp")).string();
  systems::WriteFileAtomically(data_path, data.str(), "PlotRobustnessAxis");
  const std::string png = (folder / (stem + ".png")).string();
  std::ostringstream script;
  script << "set terminal pngcairo size 1500,600 font ',10' noenhanced\nset output " << GnuplotQuote(png + ".tmp")
         << "\n"
         << "set multiplot layout 1,2 title "
         << GnuplotQuote("rcdpr robustness: " + a.name + " (mean over " + std::to_string(result.seeds.size()) +
                         " references, 95% band across the training seeds)")
         << "\nset grid\nset key outside right\nset xlabel " << GnuplotQuote(a.name) << "\nset yrange [0:*]\n"
         << "set style fill transparent solid 0.2 noborder\n";
  const std::size_t count = result.controllers.size();
  for (std::size_t k = 0; k < RobustnessColumns().size(); ++k) {
    script << "set title " << GnuplotQuote(HeadingOf(RobustnessColumns()[k])) << "\nplot ";
    for (std::size_t c = 0; c < count; ++c) {
      const std::size_t block = k * count + c;
      script << (c == 0 ? "" : ", ") << GnuplotQuote(data_path) << " index " << block
             << " using 1:4:5 with filledcurves lc " << c + 1 << " notitle, '' index " << block
             << " using 1:3:xtic(2) with linespoints lc " << c + 1 << " pt " << c + 1 << " dt " << c / 8 + 1
             << " lw 2 title " << GnuplotQuote(result.controllers[c] + (result.learned[c] ? " (learned)" : ""));
    }
    script << "\n";
  }
  script << "unset multiplot\n";
  RenderWithGnuplotData(script.str(), data_path, png + ".tmp", png);
}

}  // namespace rcdpr::experiments
