#include "experiments/commands/prior_command.h"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>

#include "experiments/commands/command_line.h"
#include "experiments/config/experiment_config.h"
#include "experiments/config/shipped_files.h"
#include "optim/slider_prior_solver.h"
#include "systems/io/csv_file.h"

namespace rcdpr::experiments {

int RunPriorCommand(const std::string& program, const std::vector<std::string>& arguments) {
  CommandLine line(program + " prior",
                   "Computes the slider prior l_s*(x_d) of one desired pose: the slider positions that maximise\n"
                   "kappa_weight * kappa + lambda_weight * lambda (Section IV) within the rail travel, by the\n"
                   "global stage and Ipopt (cold), or by Ipopt from --warm-start. Prints the sliders, kappa,\n"
                   "lambda, the solver status and the time, next to the fixed robot's (sliders at 0).",
                   {{"config", "FILE", "robot configuration (YAML)", ShippedPath("config/default.yaml")},
                    {"pose", "x,y,phi", "desired pose, m and rad", "", true},
                    {"warm-start", "l1,l2,l3,l4", "start Ipopt from these sliders (m) instead of a cold solve", ""}});
  if (!line.Parse(arguments)) {
    std::cout << line.Usage();
    return 0;
  }
  const ExperimentConfig config = LoadExperimentConfig(line.Get("config"));
  const std::vector<double> p = line.GetDoubles("pose", 3);
  const Eigen::Vector3d pose(p[0], p[1], p[2]);
  const cdpr::CdprModel model(config.cdpr.robot);
  if (!model.PlatformInsideFrame(pose)) {
    throw UsageError(line.command() + ": '--pose' " + line.Get("pose") + " puts the platform outside the frame [0, " +
                     systems::FormatShortest(model.parameters().frame_side_m) + "] m x [0, " +
                     systems::FormatShortest(model.parameters().frame_side_m) + "] m");
  }
  optim::SliderPriorSolver solver(model, config.prior);
  std::optional<Eigen::Vector4d> warm;
  if (line.Has("warm-start")) {
    const std::vector<double> w = line.GetDoubles("warm-start", 4);
    warm = Eigen::Vector4d(w[0], w[1], w[2], w[3]);
    if (!model.SlidersWithinTravel(*warm)) {
      throw UsageError(line.command() + ": '--warm-start' " + line.Get("warm-start") + " leaves the slider travel [" +
                       systems::FormatShortest(model.parameters().slider_min_m) + ", " +
                       systems::FormatShortest(model.parameters().slider_max_m) + "] m");
    }
  }
  const auto start = std::chrono::steady_clock::now();
  const optim::SliderPrior prior = warm ? solver.SolveWarm(pose, *warm) : solver.SolveCold(pose);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const cdpr::PoseQuality fixed = model.CalcPoseQuality(pose, Eigen::Vector4d::Zero());
  std::printf("pose            %.6g %.6g %.6g\n", pose[0], pose[1], pose[2]);
  std::printf("sliders_m       %.6f %.6f %.6f %.6f\n", prior.sliders_m[0], prior.sliders_m[1], prior.sliders_m[2],
              prior.sliders_m[3]);
  std::printf("kappa           %.6f   (fixed sliders: %.6f)\n", prior.kappa, fixed.kappa);
  std::printf("lambda          %.6f   (fixed sliders: %.6f)\n", prior.lambda, fixed.lambda);
  std::printf("objective       %.6f\n", prior.objective);
  std::printf("status          %s%s\n", prior.status.c_str(), prior.used_global_search ? " (global stage ran)" : "");
  std::printf("solver          %s, %d iterations\n", prior.solver.c_str(), prior.iterations);
  std::printf("time_ms         %.3f\n", 1e3 * seconds);
  return prior.sliders_m.allFinite() ? 0 : 1;
}

}  // namespace rcdpr::experiments
