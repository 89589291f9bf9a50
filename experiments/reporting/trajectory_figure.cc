#include "experiments/reporting/trajectory_figure.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "cdpr/closed_loop/closed_loop.h"
#include "experiments/reporting/gnuplot.h"
#include "systems/io/atomic_file.h"

namespace rcdpr::experiments {
namespace {

// Rows of the ClosedLoop log used here.
const int kPose = cdpr::ClosedLoop::LogRow("x"), kSliders = cdpr::ClosedLoop::LogRow("ls1");

// The gnuplot column of a log signal in the CSV of WriteClosedLoopLog (1: time), as a number ...
std::string Column(const std::string& name) { return std::to_string(cdpr::ClosedLoop::LogRow(name) + 2); }
// ... and as a value in a gnuplot expression.
std::string Value(const std::string& name) { return "$" + Column(name); }

// Segments (gnuplot blocks separated by blank lines), in three indices: rails, cables, platform.
std::string Geometry(const cdpr::CdprModel& model, const systems::VectorLog& log) {
  const auto& p = model.parameters();
  std::ostringstream out;
  for (int i = 0; i < cdpr::kNumCables; ++i) {
    const Eigen::Vector2d a = model.Anchor(i, p.slider_min_m), b = model.Anchor(i, p.slider_max_m);
    out << a.x() << "," << a.y() << "\n" << b.x() << "," << b.y() << "\n\n";
  }
  out << "\n";
  const auto data = log.data();
  const int n = static_cast<int>(data.cols());
  const int instants[3] = {0, n / 2, n - 1};
  std::ostringstream platform;
  for (int k : instants) {
    const Eigen::Vector3d pose = data.col(k).segment<3>(kPose);
    const Eigen::Vector4d sliders = data.col(k).segment<4>(kSliders);
    const cdpr::CableState cables = model.CalcCables(pose, sliders);
    const auto anchors = model.Anchors(sliders);
    for (int i = 0; i < cdpr::kNumCables; ++i) {
      const Eigen::Vector2d attachment = pose.head<2>() + cables.attachments_m.col(i);
      out << attachment.x() << "," << attachment.y() << "\n" << anchors(0, i) << "," << anchors(1, i) << "\n\n";
    }
    const double c = std::cos(pose[2]), s = std::sin(pose[2]);
    const double corners[5][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}, {-1, -1}};
    for (const auto& corner : corners) {
      const double bx = 0.5 * p.platform_width_m * corner[0], by = 0.5 * p.platform_height_m * corner[1];
      platform << pose[0] + c * bx - s * by << "," << pose[1] + s * bx + c * by << "\n";
    }
    platform << "\n";
  }
  out << "\n" << platform.str();
  return out.str();
}

}  // namespace

void PlotTrajectory(const std::string& log_csv, const std::string& png, const cdpr::CdprModel& model,
                    const systems::VectorLog& log, const std::string& title) {
  const std::string geometry_path = png + ".geometry.tmp";
  systems::WriteFileAtomically(geometry_path, Geometry(model, log), "PlotTrajectory");
  const std::string data = GnuplotQuote(log_csv), geometry = GnuplotQuote(geometry_path);
  const double side = model.parameters().frame_side_m;
  std::ostringstream script;
  script << "set terminal pngcairo size 1500,900 font ',10'\n"
         << "set output " << GnuplotQuote(png + ".tmp") << "\n"
         << "set datafile separator ','\n"
         << "set key top left font ',8'\nset grid\n"
         << "set multiplot layout 2,3 title " << GnuplotQuote(title) << " noenhanced\n"
         << "set title 'path in the frame (cables at start, middle, end)'\n"
         << "set size ratio -1\nset xrange [0:" << side << "]\nset yrange [0:" << side << "]\n"
         << "set xlabel 'x [m]'\nset ylabel 'y [m]'\n"
         << "plot " << geometry << " index 0 with lines lw 6 lc 'gray' title 'rails', " << geometry
         << " index 1 with lines lc 'orange' title 'cables', " << geometry
         << " index 2 with lines lw 2 lc 'black' title 'platform', \\\n"
         << "  " << data << " using " << Column("x_d") << ":" << Column("y_d")
         << " skip 1 with lines dt 2 lw 2 lc 'blue' title 'desired' noautoscale, '' using " << Column("x") << ":"
         << Column("y") << " skip 1 with lines lc 'red' title 'actual'\n"
         << "set size noratio\nset autoscale\nset xlabel 't [s]'\n"
         << "set title 'position error'\nset ylabel 'mm'\n"
         << "plot " << data << " using 1:(1000*sqrt((" << Value("x") << "-" << Value("x_d") << ")**2+(" << Value("y")
         << "-" << Value("y_d") << ")**2)) skip 1 with lines title '|e_x|'\n"
         << "set title 'realised tensions'\nset ylabel 'N'\n"
         << "plot for [i=1:4] " << data << " using 1:(column(" << Column("tau1")
         << "-1+i)) skip 1 with lines title sprintf('tau%d', i)\n"
         << "set title 'slider positions (dashed: commands)'\nset ylabel 'm'\n"
         << "set yrange [" << model.parameters().slider_min_m - 0.02 << ":" << model.parameters().slider_max_m + 0.02
         << "]\n"
         << "plot for [i=1:4] " << data << " using 1:(column(" << Column("ls1")
         << "-1+i)) skip 1 with lines lc i title sprintf('l_s%d', i), "
         << "for [i=1:4] " << data << " using 1:(column(" << Column("ls_cmd1")
         << "-1+i)) skip 1 with lines dt 2 lc i notitle\n"
         << "set autoscale y\nset title 'pose quality'\nset ylabel ''\n"
         << "plot " << data << " using 1:" << Column("kappa")
         << " skip 1 with lines title 'kappa', '' using 1:" << Column("lambda") << " skip 1 with lines title 'lambda'\n"
         << "set title 'speed'\nset ylabel 'm/s'\n"
         << "plot " << data << " using 1:(sqrt(" << Value("vx_d") << "**2+" << Value("vy_d")
         << "**2)) skip 1 with lines dt 2 title 'desired', '' using 1:(sqrt(" << Value("vx") << "**2+" << Value("vy")
         << "**2)) skip 1 with lines title 'actual'\n"
         << "unset multiplot\n";
  try {
    RenderWithGnuplot(script.str(), png + ".tmp", png);
  } catch (...) {
    std::remove(geometry_path.c_str());
    throw;
  }
  std::remove(geometry_path.c_str());
}

}  // namespace rcdpr::experiments
