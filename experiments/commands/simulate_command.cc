#include "experiments/commands/simulate_command.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "cdpr/blocks/input_replay.h"
#include "cdpr/closed_loop/closed_loop.h"
#include "cdpr/closed_loop/episode_metrics.h"
#include "experiments/animation/animation_page.h"
#include "experiments/commands/command_line.h"
#include "experiments/commands/expectations.h"
#include "experiments/commands/run_flags.h"
#include "experiments/config/experiment_config.h"
#include "experiments/config/shipped_files.h"
#include "experiments/controllers/controller_run.h"
#include "experiments/controllers/slider_swap.h"
#include "experiments/reporting/closed_loop_log.h"
#include "experiments/reporting/gnuplot.h"
#include "experiments/reporting/output_folder.h"
#include "experiments/reporting/progress.h"
#include "experiments/reporting/text_format.h"
#include "experiments/reporting/trajectory_figure.h"
#include "optim/slider_prior_block.h"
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
                     " puts the platform outside the frame [0, " +
                     systems::FormatShortest(model.parameters().frame_side_m) + "] m x [0, " +
                     systems::FormatShortest(model.parameters().frame_side_m) + "] m");
  }
  const Eigen::Vector4d initial_sliders = commands.row(0).tail<4>().transpose();
  const cdpr::PoseQuality quality = model.CalcPoseQuality(initial_pose, initial_sliders);
  if (!(quality.kappa > 0.0)) {
    std::fprintf(stderr,
                 "%s: warning: the cables cannot hold the platform at the initial pose %s with the first "
                 "row's sliders (kappa = %.3g: not wrench-feasible)\n",
                 line.command().c_str(), line.Get("initial-pose").c_str(), quality.kappa);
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

// What simulate was asked for, checked.
struct SimulateRequest {
  std::string controller;
  bool open_loop = false;
  SliderSwap sliders = SliderSwap::kOwn;
  std::uint64_t seed = 0;
  std::vector<std::string> metric_names;  // what the summary reports (no tracking in open loop)
  std::vector<Expectation> expectations;
};

SimulateRequest ParseRequest(const CommandLine& line, const ControllerRegistry& registry) {
  const std::string& command = line.command();
  SimulateRequest request;
  request.controller = line.Get("controller");
  request.open_loop = request.controller == kOpenLoopReplay;
  if (!request.open_loop && !registry.Has(request.controller)) {
    throw UsageError(command + ": --controller: no controller '" + request.controller +
                     "' (registered: " + Join(registry.Names(), ", ") + ", and the replay, open-loop)");
  }
  if (!request.open_loop && (line.Has("inputs") || line.Has("initial-pose"))) {
    throw UsageError(command + ": --inputs and --initial-pose go with --controller open-loop");
  }
  try {
    request.sliders = ParseSliderSwap(line.Get("sliders"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(command + ": --sliders: " + e.what());
  }
  request.seed = line.GetUnsigned("seed");
  for (const cdpr::EpisodeMetricInfo& metric : cdpr::EpisodeMetricList()) {
    if (!(request.open_loop && metric.tracking)) request.metric_names.push_back(metric.name);
  }
  if (line.Has("expect")) request.expectations = ParseExpectations(line.Get("expect"), request.metric_names);
  return request;
}

// One simulated run, replayed or of a registered controller, advanced to its end, and the loop
// and context its log is read from.
struct SimulatedRun {
  Replay replay;
  std::unique_ptr<ControllerEpisode> episode;
  const cdpr::ClosedLoop* loop = nullptr;
  const systems::Context* context = nullptr;
};

void Simulate(const CommandLine& line, const ControllerRegistry& registry, const SimulateRequest& request,
              const ExperimentConfig& config, SimulatedRun* run) {
  if (request.open_loop) {
    run->replay = PrepareReplay(line, config, request.seed);
    AdvanceWithProgress(run->replay.simulator.get(), run->replay.duration_s);
    run->loop = run->replay.loop.get();
    run->context = &run->replay.simulator->get_context();
    return;
  }
  const ControllerDefinition definition = WithSliders(registry.Get(request.controller), request.sliders);
  const TrainedActors actors = TrainedActors::Load(line.Get("policies"), {&definition}, config);
  if (!definition.needs.actors.empty()) std::printf("actors from %s\n", actors.directory().c_str());
  ControllerSimulationOptions options;
  options.measurement_noise = !line.GetSwitch("no-noise");
  options.play_back_shared_priors = false;
  run->episode = std::make_unique<ControllerEpisode>(definition, config, actors, request.seed, options);
  AdvanceWithProgress(&run->episode->simulation.simulator(), run->episode->reference.duration_s());
  run->loop = &run->episode->simulation.loop();
  run->context = &run->episode->simulation.context();
}

// The summary's metrics, in simulate's order.
std::vector<std::pair<std::string, double>> SummaryMetrics(const systems::VectorLog& log,
                                                           const std::vector<std::string>& names) {
  std::vector<std::pair<std::string, double>> metrics;
  for (const auto& entry : cdpr::NamedMetrics(cdpr::CalcEpisodeMetrics(log))) {
    if (std::find(names.begin(), names.end(), entry.first) != names.end()) metrics.push_back(entry);
  }
  return metrics;
}

void PrintSummary(const std::vector<std::pair<std::string, double>>& metrics, const SimulateRequest& request,
                  const SimulatedRun& run) {
  std::printf("summary:\n");
  for (const auto& [name, value] : metrics) std::printf("  %-26s %.6g\n", name.c_str(), value);
  if (request.open_loop) std::printf("  (open loop: no reference, so no tracking metrics)\n");
  if (const auto* prior = dynamic_cast<const optim::SliderPriorBlock*>(run.loop->slider_block())) {
    const auto statistics = prior->GetStatistics(run.loop->diagram().GetSubsystemContext(*prior, *run.context));
    std::printf("  slider priors: %ld solves, %ld global searches, %ld failures (kept the last sliders)\n",
                statistics.solves, statistics.global_searches, statistics.failures);
  }
}

// trajectory.png (with gnuplot) and trajectory.html beside the log.
void WritePictures(const std::filesystem::path& directory, const std::string& log_csv, const std::string& title,
                   const std::string& controller, const SimulatedRun& run) {
  const systems::VectorLog& log = run.loop->GetLog(*run.context);
  const std::string png = (directory / "trajectory.png").string();
  if (GnuplotAvailable()) {
    PlotTrajectory(log_csv, png, run.loop->model(), log, title);
    std::printf("wrote %s\n", png.c_str());
  } else {
    std::printf("gnuplot not found: no %s (install gnuplot-nox); the CSV is complete\n", png.c_str());
  }
  const std::string html = (directory / "trajectory.html").string();
  AnimationPage page(run.loop->model(), title);
  page.AddRun(controller, log, log_csv);
  page.Write(html);
  std::printf("wrote %s\n", html.c_str());
}

// Prints each bound's result; 1 when one failed.
int CheckBounds(const std::string& command, const std::vector<Expectation>& expectations,
                const std::vector<std::pair<std::string, double>>& metrics) {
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

}  // namespace

int RunSimulateCommand(const std::string& program, const ControllerRegistry& registry,
                       const std::vector<std::string>& arguments) {
  CommandLine line = MakeSimulateCommandLine(program + " simulate", registry);
  if (!line.Parse(arguments)) {
    std::cout << line.Usage();
    return 0;
  }
  const SimulateRequest request = ParseRequest(line, registry);
  const ExperimentConfig config = LoadExperimentConfig(line.Get("config"));
  SimulatedRun run;
  Simulate(line, registry, request, config, &run);
  const systems::VectorLog& log = run.loop->GetLog(*run.context);
  const std::vector<std::pair<std::string, double>> metrics = SummaryMetrics(log, request.metric_names);

  const std::filesystem::path directory = line.Get("out");
  const OutputFolder folder(directory, CommandText(line, arguments),
                            {"log.csv", "trajectory.png", "trajectory.html", "*.geometry.tmp"});
  const std::string log_csv = (directory / "log.csv").string();
  WriteClosedLoopLog(log_csv, log);
  PrintSummary(metrics, request, run);
  std::printf("wrote %s\n", log_csv.c_str());
  if (!line.GetSwitch("no-plot")) {
    const std::string title = line.command() + ": " + request.controller + ", seed " + std::to_string(request.seed);
    WritePictures(directory, log_csv, title, request.controller, run);
  }
  folder.Finish();
  return CheckBounds(line.command(), request.expectations, metrics);
}

}  // namespace rcdpr::experiments
