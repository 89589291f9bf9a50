#include "experiments/commands/simulate_command.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "cdpr/closed_loop/closed_loop.h"
#include "cdpr/closed_loop/episode_metrics.h"
#include "experiments/animation/animation_page.h"
#include "experiments/reporting/closed_loop_log.h"
#include "experiments/commands/command_line.h"
#include "experiments/controllers/controller_run.h"
#include "experiments/commands/expectations.h"
#include "experiments/config/experiment_config.h"
#include "experiments/reporting/gnuplot.h"
#include "experiments/reporting/progress.h"
#include "experiments/config/shipped_files.h"
#include "experiments/controllers/slider_swap.h"
#include "experiments/reporting/text_format.h"
#include "experiments/reporting/trajectory_figure.h"
#include "optim/slider_prior_block.h"
#include "cdpr/blocks/input_replay.h"
#include "systems/io/csv_file.h"

namespace rcdpr::experiments {
namespace {

std::string DefaultController(const ControllerRegistry& registry) {
  if (registry.Has("computed-torque")) return "computed-torque";
  return registry.definitions().empty() ? kOpenLoopReplay : registry.definitions().front().name;
}

CommandLine MakeSimulateCommandLine(const std::string& command, const ControllerRegistry& registry) {
  return CommandLine(
      command,
      "Runs one closed-loop trajectory of the rCDPR with a controller on the reference of --seed and writes\n"
      "DIR/log.csv (time, desired, true and measured pose and velocity, tensions, sliders, slider commands,\n"
      "kappa, lambda), DIR/trajectory.png and DIR/trajectory.html (the run animated, as animate draws it);\n"
      "prints a summary. --sliders swaps the controller's slider\n"
      "block. With --controller open-loop it replays recorded inputs (--inputs, columns t,tau1..tau4,\n"
      "ls1..ls4, zero-order hold, through the same slider clamp and tension limits) from --initial-pose,\n"
      "without noise. With --expect it exits with status 1, naming each failed bound, unless all hold.",
      {{"config", "FILE", "robot configuration (YAML)", ShippedPath("config/default.yaml")},
       {"controller", "NAME", Join(registry.Names(), ", ") + " or open-loop", DefaultController(registry)},
       {"policies", "DIR",
        "trained policies of learned controllers (of a folder of seed-<n> folders: the lowest seed's)",
        ShippedPath("policies")},
       {"sliders", "NAME",
        "own (the controller's), fixed (at 0) or prior (Ipopt slider priors, started at the initial-point "
        "optimum)",
        "own"},
       {"seed", "N", "seed of the reference trajectory and the noise", "0"},
       {"out", "DIR", "output directory (created if needed)", "", true},
       {"inputs", "FILE.csv", "inputs to replay (open-loop)", ""},
       {"initial-pose", "x,y,phi", "initial platform pose (open-loop), m and rad", ""},
       {"expect", "BOUNDS", "bounds on the summary, e.g. \"rmse_mm<0.5, feasible_share>=1\"", ""},
       {"no-noise", "", "switch off the measurement noise", ""},
       {"no-plot", "", "do not draw trajectory.png and trajectory.html", ""}});
}

// The closed loop that replays recorded inputs, prepared to run from --initial-pose.
struct Replay {
  std::unique_ptr<cdpr::ClosedLoop> loop;
  std::unique_ptr<systems::Simulator> simulator;
  double duration_s = 0.0;
};

Replay PrepareReplay(const CommandLine& line, const ExperimentConfig& config, std::uint64_t seed) {
  if (!line.Has("inputs") || !line.Has("initial-pose")) {
    throw UsageError(line.command() + ": --controller open-loop needs --inputs FILE.csv and --initial-pose x,y,phi");
  }
  if (ParseSliderSwap(line.Get("sliders")) != SliderSwap::kOwn) {
    throw UsageError(line.command() + ": the open-loop inputs command the sliders themselves");
  }
  const cdpr::RecordedInputs inputs = cdpr::ReadRecordedInputs(line.Get("inputs"));
  const Eigen::VectorXd& times = inputs.times_s;
  const Eigen::MatrixXd& commands = inputs.commands;
  const std::vector<double> pose = line.GetDoubles("initial-pose", 3);
  const Eigen::Vector3d initial_pose(pose[0], pose[1], pose[2]);
  const cdpr::CdprModel model(config.cdpr.robot);
  if (!model.PlatformInsideFrame(initial_pose)) {
    throw UsageError(line.command() + ": '--initial-pose' " + line.Get("initial-pose") +
                     " puts the platform outside the frame [0, " + systems::FormatShortest(model.parameters().frame_side_m) +
                     "] m x [0, " + systems::FormatShortest(model.parameters().frame_side_m) + "] m");
  }
  const Eigen::Vector4d initial_sliders = commands.row(0).tail<4>().transpose();
  const cdpr::PoseQuality quality = model.CalcPoseQuality(initial_pose, initial_sliders);
  if (!(quality.kappa > 0.0)) {
    std::fprintf(stderr, "%s: warning: the cables cannot hold the platform at the initial pose %s with the first "
                 "row's sliders (kappa = %.3g: not wrench-feasible)\n", line.command().c_str(),
                 line.Get("initial-pose").c_str(), quality.kappa);
  }
  cdpr::ControllerBlocks blocks;
  blocks.combined = std::make_unique<cdpr::InputReplay>(times, commands);
  cdpr::ClosedLoopOptions options;
  options.measurement_noise = false;
  options.expected_duration_s = times[times.size() - 1];
  Replay replay;
  replay.duration_s = times[times.size() - 1];
  replay.loop = std::make_unique<cdpr::ClosedLoop>(config.cdpr, std::move(blocks), options);
  replay.simulator =
      std::make_unique<systems::Simulator>(replay.loop->diagram(), nullptr, config.cdpr.simulation.integrator);
  systems::Context& context = replay.simulator->get_mutable_context();
  replay.loop->PrepareEpisode(&context, seed, initial_sliders);
  const auto& plant = replay.loop->plant();
  plant.SetPose(&replay.loop->diagram().GetMutableSubsystemContext(plant, &context), initial_pose,
                Eigen::Vector3d::Zero());
  return replay;
}

// A registered controller's run on the reference of one seed, with what the simulation refers to.
struct ControllerEpisode {
  ControllerEpisode(const ControllerDefinition& controller, const ExperimentConfig& config, const TrainedActors& actors,
                    std::uint64_t seed, const ControllerSimulationOptions& options)
      : initial_point(cdpr::CdprModel(config.cdpr.robot), config.prior),
        probe(MakeReferenceProbe(config)),
        reference(config, probe, seed, &initial_point),
        simulation(controller, config, actors, &reference, options) {}

  optim::InitialPointOptimizer initial_point;
  cdpr::ClosedLoop probe;
  SharedReference reference;
  ControllerSimulation simulation;
};

void AdvanceWithProgress(systems::Simulator* simulator, double duration_s) {
  Progress progress("simulate", duration_s);
  simulator->set_monitor([&progress](const systems::Context& context) { progress.Update(context.get_time()); });
  simulator->AdvanceTo(duration_s);
  simulator->set_monitor(nullptr);
  progress.Finish();
}

}  // namespace

int RunSimulateCommand(const std::string& program, const ControllerRegistry& registry,
                       const std::vector<std::string>& arguments) {
  CommandLine line = MakeSimulateCommandLine(program + " simulate", registry);
  if (!line.Parse(arguments)) {
    std::cout << line.Usage();
    return 0;
  }
  const std::string& command = line.command();
  const std::string controller = line.Get("controller");
  const bool open_loop = controller == kOpenLoopReplay;
  if (!open_loop && !registry.Has(controller)) {
    throw UsageError(command + ": --controller: no controller '" + controller +
                     "' (registered: " + Join(registry.Names(), ", ") + ", and the replay, open-loop)");
  }
  if (!open_loop && (line.Has("inputs") || line.Has("initial-pose"))) {
    throw UsageError(command + ": --inputs and --initial-pose go with --controller open-loop");
  }
  SliderSwap sliders = SliderSwap::kOwn;
  try {
    sliders = ParseSliderSwap(line.Get("sliders"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(command + ": --sliders: " + e.what());
  }
  const std::uint64_t seed = line.GetUnsigned("seed");
  std::vector<std::string> metric_names;
  for (const cdpr::EpisodeMetricInfo& metric : cdpr::EpisodeMetricList()) {
    if (!(open_loop && metric.tracking)) metric_names.push_back(metric.name);
  }
  const std::vector<Expectation> expectations =
      line.Has("expect") ? ParseExpectations(line.Get("expect"), metric_names) : std::vector<Expectation>{};
  const ExperimentConfig config = LoadExperimentConfig(line.Get("config"));

  const cdpr::ClosedLoop* loop = nullptr;
  const systems::Context* context = nullptr;
  Replay replay;
  std::unique_ptr<ControllerEpisode> episode;
  if (open_loop) {
    replay = PrepareReplay(line, config, seed);
    AdvanceWithProgress(replay.simulator.get(), replay.duration_s);
    loop = replay.loop.get();
    context = &replay.simulator->get_context();
  } else {
    const ControllerDefinition definition = WithSliders(registry.Get(controller), sliders);
    const TrainedActors actors = TrainedActors::Load(line.Get("policies"), {&definition}, config);
    if (!definition.needs.actors.empty()) std::printf("actors from %s\n", actors.directory().c_str());
    ControllerSimulationOptions options;
    options.measurement_noise = !line.GetSwitch("no-noise");
    options.play_back_shared_priors = false;
    episode = std::make_unique<ControllerEpisode>(definition, config, actors, seed, options);
    AdvanceWithProgress(&episode->simulation.simulator(), episode->reference.duration_s());
    loop = &episode->simulation.loop();
    context = &episode->simulation.context();
  }
  const systems::VectorLog* log = &loop->GetLog(*context);
  std::vector<std::pair<std::string, double>> metrics;
  for (const auto& entry : cdpr::NamedMetrics(cdpr::CalcEpisodeMetrics(*log))) {
    if (std::find(metric_names.begin(), metric_names.end(), entry.first) != metric_names.end())
      metrics.push_back(entry);
  }

  const std::filesystem::path directory = line.Get("out");
  std::filesystem::create_directories(directory);
  const std::string log_csv = (directory / "log.csv").string();
  WriteClosedLoopLog(log_csv, *log);
  std::printf("summary:\n");
  for (const auto& [name, value] : metrics) std::printf("  %-26s %.6g\n", name.c_str(), value);
  if (open_loop) std::printf("  (open loop: no reference, so no tracking metrics)\n");
  if (const auto* prior = dynamic_cast<const optim::SliderPriorBlock*>(loop->slider_block())) {
    const auto statistics = prior->GetStatistics(loop->diagram().GetSubsystemContext(*prior, *context));
    std::printf("  slider priors: %ld solves, %ld global searches, %ld failures (kept the last sliders)\n",
                statistics.solves, statistics.global_searches, statistics.failures);
  }
  std::printf("wrote %s\n", log_csv.c_str());
  if (!line.GetSwitch("no-plot")) {
    const std::string title = command + ": " + controller + ", seed " + std::to_string(seed);
    const std::string png = (directory / "trajectory.png").string();
    if (GnuplotAvailable()) {
      PlotTrajectory(log_csv, png, loop->model(), *log, title);
      std::printf("wrote %s\n", png.c_str());
    } else {
      std::printf("gnuplot not found: no %s (install gnuplot-nox); the CSV is complete\n", png.c_str());
    }
    const std::string html = (directory / "trajectory.html").string();
    AnimationPage page(loop->model(), title);
    page.AddRun(controller, *log, log_csv);
    page.Write(html);
    std::printf("wrote %s\n", html.c_str());
  }
  int status = 0;
  for (const ExpectationResult& result : CheckExpectations(expectations, metrics)) {
    std::printf("expect %s\n", result.Describe().c_str());
    if (!result.passed) {
      std::fprintf(stderr, "%s: bound failed: %s\n", command.c_str(), result.Describe().c_str());
      status = 1;
    }
  }
  return status;
}

}  // namespace rcdpr::experiments
