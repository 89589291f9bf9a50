#include "examples/rcdpr/simulate_command.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "diagrams/closed_loop.h"
#include "diagrams/episode_metrics.h"
#include "examples/rcdpr/command_line.h"
#include "examples/rcdpr/csv_table.h"
#include "examples/rcdpr/expectations.h"
#include "examples/rcdpr/gnuplot.h"
#include "examples/rcdpr/input_replay.h"
#include "examples/rcdpr/progress.h"
#include "examples/rcdpr/tool_config.h"
#include "examples/rcdpr/tool_paths.h"
#include "examples/rcdpr/trajectory_plot.h"
#include "optim/prior_episode.h"
#include "optim/slider_prior_block.h"
#include "systems/analysis/simulator.h"
#include "systems/controllers/computed_torque_controller.h"
#include "systems/primitives/constant_vector_source.h"

namespace rcdpr::tool {
namespace {

const std::vector<std::string> kReplayColumns = {"t", "tau1", "tau2", "tau3", "tau4", "ls1", "ls2", "ls3", "ls4"};
// Metrics that compare against the reference; meaningless when replaying recorded inputs.
const std::vector<std::string> kTrackingMetrics = {"rmse_mm", "velocity_rmse_mm_per_s", "max_error_mm"};

CommandLine MakeSimulateCommandLine() {
  return CommandLine(
      "simulate",
      "Runs one closed-loop trajectory of the rCDPR and writes DIR/log.csv (time, desired, true and measured\n"
      "pose and velocity, tensions, sliders, slider commands, kappa, lambda) and DIR/trajectory.png; prints a\n"
      "summary. With --controller open-loop it replays recorded inputs (--inputs, columns t,tau1..tau4,\n"
      "ls1..ls4, zero-order hold, through the same slider clamp and tension limits) from --initial-pose,\n"
      "without noise. With --expect it exits with status 1, naming each failed bound, unless all hold.",
      {{"config", "FILE", "robot configuration (YAML)", ShippedPath("config/default.yaml")},
       {"controller", "NAME", "computed-torque or open-loop", "computed-torque"},
       {"sliders", "NAME", "fixed (at 0) or prior (Ipopt slider priors, started at the initial-point optimum)",
        "fixed"},
       {"seed", "N", "seed of the reference trajectory and the noise", "0"},
       {"out", "DIR", "output directory (created if needed)", "", true},
       {"inputs", "FILE.csv", "inputs to replay (open-loop)", ""},
       {"initial-pose", "x,y,phi", "initial platform pose (open-loop), m and rad", ""},
       {"expect", "BOUNDS", "bounds on the summary, e.g. \"rmse_mm<0.5, feasible_share>=1\"", ""},
       {"no-noise", "", "switch off the measurement noise", ""},
       {"no-plot", "", "do not draw trajectory.png", ""}});
}

struct Run {
  std::unique_ptr<diagrams::ClosedLoop> loop;
  double duration_s = 0.0;
  std::unique_ptr<systems::Simulator> simulator;
  const optim::SliderPriorBlock* prior_block = nullptr;
};

Run Prepare(const CommandLine& line, const ToolConfig& tool_config) {
  const systems::CdprConfig& config = tool_config.cdpr;
  const std::string controller = line.Get("controller");
  const std::uint64_t seed = static_cast<std::uint64_t>(line.GetInt("seed"));
  Run run;
  diagrams::ControllerBlocks blocks;
  diagrams::ClosedLoopOptions options;
  options.measurement_noise = !line.GetSwitch("no-noise");
  Eigen::Vector4d initial_sliders = Eigen::Vector4d::Zero();
  CsvTable inputs;
  const std::string sliders = line.Get("sliders");
  if (sliders != "fixed" && sliders != "prior") {
    throw UsageError("rcdpr simulate: --sliders must be fixed or prior, got '" + sliders + "'");
  }
  const systems::CdprModel model(config.robot);
  if (controller == "computed-torque") {
    if (line.Has("inputs") || line.Has("initial-pose")) {
      throw UsageError("rcdpr simulate: --inputs and --initial-pose go with --controller open-loop");
    }
    if (sliders == "prior") {
      blocks.slider = std::make_unique<optim::SliderPriorBlock>(model, tool_config.prior, config.simulation.control_period_s);
    } else {
      auto fixed = std::make_unique<systems::ConstantVectorSource>(Eigen::Vector4d::Zero());
      fixed->set_name("fixed_sliders");
      blocks.slider = std::move(fixed);
    }
    blocks.tension = std::make_unique<systems::ComputedTorqueController>(systems::CdprModel(config.robot), config.controller,
                                                                         config.simulation.control_period_s);
  } else if (controller == "open-loop") {
    if (!line.Has("inputs") || !line.Has("initial-pose")) {
      throw UsageError("rcdpr simulate: --controller open-loop needs --inputs FILE.csv and --initial-pose x,y,phi");
    }
    if (sliders != "fixed") throw UsageError("rcdpr simulate: the open-loop inputs command the sliders themselves");
    inputs = ReadCsv(line.Get("inputs"), kReplayColumns);
    Eigen::MatrixXd commands(inputs.rows.rows(), 8);
    for (int c = 0; c < 8; ++c) commands.col(c) = inputs.rows.col(inputs.Column(kReplayColumns[c + 1]));
    const Eigen::VectorXd times = inputs.rows.col(inputs.Column("t"));
    if (!(times[times.size() - 1] > 0.0)) {
      throw std::runtime_error(line.Get("inputs") + ": the inputs must reach a time t > 0 s");
    }
    initial_sliders = commands.row(0).tail<4>().transpose();
    blocks.combined = std::make_unique<InputReplay>(times, commands);
    options.measurement_noise = false;
    run.duration_s = times[times.size() - 1];
  } else {
    throw UsageError("rcdpr simulate: --controller must be computed-torque or open-loop, got '" + controller + "'");
  }
  run.loop = std::make_unique<diagrams::ClosedLoop>(config, std::move(blocks), options);
  run.simulator = std::make_unique<systems::Simulator>(run.loop->diagram(), nullptr, config.simulation.integrator);
  systems::Context& context = run.simulator->get_mutable_context();
  if (sliders == "prior") {
    optim::InitialPointOptimizer initial_point(model, tool_config.prior);
    initial_sliders = optim::SolveInitialPoint(*run.loop, seed, &initial_point);
    run.prior_block = static_cast<const optim::SliderPriorBlock*>(run.loop->slider_block());
  }
  optim::PrepareEpisode(*run.loop, &context, seed, initial_sliders);
  if (controller == "open-loop") {
    const std::vector<double> pose = line.GetDoubles("initial-pose", 3);
    const auto& plant = run.loop->plant();
    plant.SetPose(&run.loop->diagram().GetMutableSubsystemContext(plant, &context),
                  Eigen::Vector3d(pose[0], pose[1], pose[2]), Eigen::Vector3d::Zero());
  } else {
    run.duration_s = run.loop->GetDuration(context);
  }
  return run;
}

void PrintSummary(const std::vector<std::pair<std::string, double>>& metrics, bool open_loop) {
  std::printf("summary:\n");
  for (const auto& [name, value] : metrics) std::printf("  %-26s %.6g\n", name.c_str(), value);
  if (open_loop) std::printf("  (open loop: no reference, so no tracking metrics)\n");
}

}  // namespace

int RunSimulate(const std::vector<std::string>& arguments) {
  CommandLine line = MakeSimulateCommandLine();
  if (!line.Parse(arguments)) {
    std::cout << line.Usage();
    return 0;
  }
  const bool open_loop = line.Get("controller") == "open-loop";
  std::vector<std::string> metric_names;
  for (const auto& [name, value] : diagrams::NamedMetrics({})) {
    const bool tracking = std::find(kTrackingMetrics.begin(), kTrackingMetrics.end(), name) != kTrackingMetrics.end();
    if (!(open_loop && tracking)) metric_names.push_back(name);
  }
  const std::vector<Expectation> expectations =
      line.Has("expect") ? ParseExpectations(line.Get("expect"), metric_names) : std::vector<Expectation>{};
  const ToolConfig config = LoadToolConfig(line.Get("config"));
  Run run = Prepare(line, config);

  Progress progress("simulate", run.duration_s);
  run.simulator->set_monitor([&progress](const systems::Context& context) { progress.Update(context.get_time()); });
  run.simulator->AdvanceTo(run.duration_s);
  progress.Finish();

  const systems::VectorLog& log = run.loop->GetLog(run.simulator->get_context());
  std::vector<std::pair<std::string, double>> metrics;
  for (const auto& entry : diagrams::NamedMetrics(diagrams::CalcEpisodeMetrics(log))) {
    if (std::find(metric_names.begin(), metric_names.end(), entry.first) != metric_names.end()) metrics.push_back(entry);
  }

  const std::filesystem::path directory = line.Get("out");
  std::filesystem::create_directories(directory);
  const std::string log_csv = (directory / "log.csv").string();
  WriteClosedLoopLog(log_csv, log);
  PrintSummary(metrics, open_loop);
  if (run.prior_block != nullptr) {
    const auto statistics = run.prior_block->GetStatistics(
        run.loop->diagram().GetSubsystemContext(*run.prior_block, run.simulator->get_context()));
    std::printf("  slider priors: %ld solves, %ld global searches, %ld failures (kept the last sliders)\n",
                statistics.solves, statistics.global_searches, statistics.failures);
  }
  std::printf("wrote %s\n", log_csv.c_str());
  if (!line.GetSwitch("no-plot")) {
    const std::string png = (directory / "trajectory.png").string();
    if (GnuplotAvailable()) {
      PlotTrajectory(log_csv, png, run.loop->model(), log,
                     "rcdpr simulate: " + line.Get("controller") + ", seed " + line.Get("seed"));
      std::printf("wrote %s\n", png.c_str());
    } else {
      std::printf("gnuplot not found: no %s (install gnuplot-nox); the CSV is complete\n", png.c_str());
    }
  }
  int status = 0;
  for (const ExpectationResult& result : CheckExpectations(expectations, metrics)) {
    std::printf("expect %s\n", result.Describe().c_str());
    if (!result.passed) {
      std::fprintf(stderr, "rcdpr simulate: bound failed: %s\n", result.Describe().c_str());
      status = 1;
    }
  }
  return status;
}

}  // namespace rcdpr::tool
