#include "examples/rcdpr/train_command.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "examples/rcdpr/agent_setup.h"
#include "examples/rcdpr/atomic_file.h"
#include "examples/rcdpr/command_line.h"
#include "examples/rcdpr/gnuplot.h"
#include "examples/rcdpr/tool_config.h"
#include "examples/rcdpr/tool_paths.h"
#include "learning/td3_trainer.h"

namespace rcdpr::tool {
namespace {

using learning::Agent;

CommandLine MakeTrainCommandLine() {
  return CommandLine(
      "train",
      "Trains one TD3 agent of Table I on random references (a new seeded trajectory every episode):\n"
      "  tau         A_tau: tensions only, sliders fixed at 0, reward eq. (9)\n"
      "  end-to-end  A_{ls,tau}: sliders and tensions, reward eq. (8), episodes from initial-point sliders\n"
      "  slider      dA_ls: sliders imitating the Ipopt priors, reward eq. (10), tensions by computed torque\n"
      "  tension     dA_tau: tensions, reward eq. (11), sliders from the priors or from --slider-policy\n"
      "Table I's episodes, learning rates, buffer and batch are the defaults; the configuration's learning\n"
      "section overrides any TD3 field (learning.td3 for all agents, then learning.agents.NAME.td3, and for\n"
      "the tension agent on the priors learning.agents.tension.on_priors.td3 on top). Writes to DIR:\n"
      "checkpoint.ckpt (resumable), policy.policy (latest actor), best.policy (best on the held-out\n"
      "evaluation references), learning_curve.csv, evaluations.csv, learning_curve.png and\n"
      "training.txt; checkpoints every learning.checkpoint_every_episodes episodes and at the end,\n"
      "atomically. Progress on stderr.",
      {{"agent", "NAME", "tau, end-to-end, slider or tension", "", true},
       {"config", "FILE", "configuration (YAML)", ShippedPath("config/default.yaml")},
       {"out", "DIR", "output directory (created if needed)", "", true},
       {"seed", "N", "training seed (networks, noise, replay, episode references)", "0"},
       {"episodes", "N", "episodes to train (default: Table I, or the configuration)", ""},
       {"resume", "CKPT", "continue from this checkpoint (same configuration)", ""},
       {"slider-policy", "FILE", "tension agent: sliders from this slider policy (pi4) instead of the priors", ""}});
}

std::string Join(const std::vector<std::string>& arguments) {
  std::string text = "rcdpr train";
  for (const auto& argument : arguments) text += " " + argument;
  return text;
}

// The training outputs, kept as text and rewritten atomically. The record travels in the checkpoint
// too, so a resumed run continues the learning curve, the best metrics and the wall time exactly
// where the checkpoint left them.
class TrainingRecord {
 public:
  explicit TrainingRecord(std::filesystem::path directory) : directory_(std::move(directory)) {}

  void AddEpisode(const learning::EpisodeReport& r, double rmse_mm) {
    char row[256];
    std::snprintf(row, sizeof(row), "%d,%lld,%.6g,%.6g,%d,%.6g,%.6g\n", r.episode, static_cast<long long>(r.env_steps),
                  r.episode_return, rmse_mm, r.episode_steps, r.steps_per_second, earlier_wall_time_s_ + r.wall_time_s);
    episodes_ += row;
  }
  void AddEvaluation(const learning::EvaluationReport& r, double rmse_mm) {
    char row[256];
    std::snprintf(row, sizeof(row), "%d,%lld,%.6g,%.6g,%d\n", r.episodes_completed, static_cast<long long>(r.env_steps),
                  r.mean_return, rmse_mm, r.is_best ? 1 : 0);
    evaluations_ += row;
    last_evaluation_return_ = r.mean_return;
    last_evaluation_rmse_mm_ = rmse_mm;
    if (r.is_best) {
      best_return_ = r.mean_return;
      best_rmse_mm_ = rmse_mm;
    }
  }
  void Write() const {
    WriteFileAtomically((directory_ / "learning_curve.csv").string(),
                        "episode,env_steps,return,rmse_mm,steps,steps_per_s,wall_time_s\n" + episodes_);
    WriteFileAtomically((directory_ / "evaluations.csv").string(),
                        "episodes,env_steps,mean_return,mean_rmse_mm,is_best\n" + evaluations_);
  }
  // `wall_time_s`: this process's training time so far.
  void StoreIn(double wall_time_s, learning::CheckpointMetadata* metadata) const {
    metadata->strings["record.episodes"] = episodes_;
    metadata->strings["record.evaluations"] = evaluations_;
    metadata->strings["record.numbers"] = FormatNumbers(
        {earlier_wall_time_s_ + wall_time_s, best_return_, best_rmse_mm_, last_evaluation_return_, last_evaluation_rmse_mm_});
  }
  // Continues the record stored in a checkpoint (none in one written by another program: then the
  // record starts empty, as before).
  void RestoreFrom(const learning::CheckpointMetadata& metadata) {
    const auto numbers = metadata.strings.find("record.numbers");
    if (numbers == metadata.strings.end()) return;
    episodes_ = metadata.strings.at("record.episodes");
    evaluations_ = metadata.strings.at("record.evaluations");
    std::istringstream in(numbers->second);
    in >> earlier_wall_time_s_ >> best_return_ >> best_rmse_mm_ >> last_evaluation_return_ >> last_evaluation_rmse_mm_;
    if (!in) throw std::runtime_error("rcdpr train: --resume: the checkpoint's training record is malformed");
  }
  double total_wall_time_s(double wall_time_s) const { return earlier_wall_time_s_ + wall_time_s; }
  double best_return() const { return best_return_; }
  double best_rmse_mm() const { return best_rmse_mm_; }
  double last_evaluation_return() const { return last_evaluation_return_; }
  double last_evaluation_rmse_mm() const { return last_evaluation_rmse_mm_; }

 private:
  static std::string FormatNumbers(std::initializer_list<double> values) {
    std::ostringstream out;
    out.precision(17);
    for (double value : values) out << value << ' ';
    return out.str();
  }

  std::filesystem::path directory_;
  std::string episodes_;
  std::string evaluations_;
  double earlier_wall_time_s_ = 0.0;
  double best_return_ = 0.0, best_rmse_mm_ = 0.0, last_evaluation_return_ = 0.0, last_evaluation_rmse_mm_ = 0.0;
};

void PlotLearningCurve(const std::filesystem::path& directory, const std::string& agent) {
  const std::string curve = GnuplotQuote((directory / "learning_curve.csv").string());
  const std::string evaluations = GnuplotQuote((directory / "evaluations.csv").string());
  const std::string png = (directory / "learning_curve.png").string();
  std::ostringstream script;
  script << "set terminal pngcairo size 1200,800 font ',10'\nset output " << GnuplotQuote(png + ".tmp") << "\n"
         << "set datafile separator ','\nset grid\nset key top left\n"
         << "set multiplot layout 2,1 title " << GnuplotQuote("rcdpr train: " + agent) << " noenhanced\n"
         << "set ylabel 'return'\nset xlabel 'episode'\n"
         << "plot " << curve << " using 1:3 skip 1 with lines lc 'gray' title 'training episodes', " << evaluations
         << " using 1:3 skip 1 with linespoints lw 2 lc 'blue' title 'evaluation (held-out references)'\n"
         << "set ylabel 'position RMSE [mm]'\nset logscale y\n"
         << "plot " << curve << " using 1:4 skip 1 with lines lc 'gray' title 'training episodes', " << evaluations
         << " using 1:4 skip 1 with linespoints lw 2 lc 'blue' title 'evaluation'\n"
         << "unset multiplot\n";
  RenderWithGnuplot(script.str(), png + ".tmp", png);
}

}  // namespace

int RunTrain(const std::vector<std::string>& arguments) {
  CommandLine line = MakeTrainCommandLine();
  if (!line.Parse(arguments)) {
    std::cout << line.Usage();
    return 0;
  }
  const Agent agent = learning::ParseAgent(line.Get("agent"));
  const std::string slider_policy = line.Has("slider-policy") ? line.Get("slider-policy") : "";
  if (!slider_policy.empty() && agent != Agent::kTension) {
    throw UsageError("rcdpr train: --slider-policy goes with --agent tension");
  }
  const ToolConfig config = LoadToolConfig(line.Get("config"));
  learning::Td3Config td3 = config.learning.For(agent, slider_policy.empty()).td3;
  td3.seed = static_cast<std::uint64_t>(line.GetInt("seed"));
  if (line.Has("episodes")) {
    td3.episodes = static_cast<int>(line.GetInt("episodes"));
    if (td3.episodes < 1) throw UsageError("rcdpr train: --episodes must be at least 1");
  }
  learning::CdprEnvironment training = MakeAgentEnvironment(config, agent, slider_policy);
  learning::CdprEnvironment evaluation = MakeAgentEnvironment(config, agent, slider_policy);
  learning::Td3Trainer trainer(training.env.get(), td3, evaluation.env.get());
  const std::filesystem::path directory = line.Get("out");
  TrainingRecord record(directory);
  if (line.Has("resume")) record.RestoreFrom(trainer.LoadCheckpoint(line.Get("resume")));
  const int first_episode = trainer.episodes_completed();

  std::filesystem::create_directories(directory);
  learning::CheckpointMetadata metadata;
  metadata.strings["agent"] = learning::AgentName(agent);
  metadata.strings["config"] = line.Get("config");
  metadata.strings["seed"] = line.Get("seed");
  metadata.strings["slider_policy"] = slider_policy;
  learning::PolicyBlock::StoreScaling(
      learning::MakeObservationScaling(config.cdpr.robot, config.cdpr.trajectory.peak_speed_m_per_s,
                                       config.learning.scales),
      &metadata);
  const auto start = std::chrono::steady_clock::now();
  auto elapsed_s = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  auto save = [&] {
    learning::CheckpointMetadata checkpoint_metadata = metadata;
    record.StoreIn(elapsed_s(), &checkpoint_metadata);
    trainer.SaveCheckpoint((directory / "checkpoint.ckpt").string(), checkpoint_metadata);
    trainer.MakePolicy(metadata).Save((directory / "policy.policy").string());
    record.Write();
  };

  double rmse_sum = 0.0;
  int rmse_count = 0;
  learning::Td3TrainerCallbacks callbacks;
  callbacks.on_episode = [&](const learning::EpisodeReport& report) {
    const double rmse_mm = training.tracking->RmseMm();
    record.AddEpisode(report, rmse_mm);
    rmse_sum += rmse_mm;
    ++rmse_count;
    const int done = report.episode + 1;
    if (done % 10 == 0 || done == td3.episodes) {
      const double eta_s = elapsed_s() * (td3.episodes - done) / std::max(1, done - first_episode);
      std::fprintf(stderr, "rcdpr train %s: episode %d/%d, return %.2f, rmse %.2f mm (mean of last %d), %.0f steps/s, ETA %.0f s\n",
                   learning::AgentName(agent).c_str(), done, td3.episodes, report.episode_return, rmse_sum / rmse_count,
                   rmse_count, report.steps_per_second, eta_s);
      rmse_sum = 0.0;
      rmse_count = 0;
    }
    if (done % config.learning.checkpoint_every_episodes == 0) save();
    return true;
  };
  learning::EpisodeTracking before_evaluation = *evaluation.tracking;
  callbacks.on_evaluation = [&](const learning::EvaluationReport& report) {
    const learning::EpisodeTracking& after = *evaluation.tracking;
    const double steps = static_cast<double>(after.lifetime_steps - before_evaluation.lifetime_steps);
    const double rmse_mm =
        steps > 0 ? 1e3 * std::sqrt((after.lifetime_squared_error_sum_m2 - before_evaluation.lifetime_squared_error_sum_m2) / steps)
                  : 0.0;
    before_evaluation = after;
    record.AddEvaluation(report, rmse_mm);
    if (report.is_best) trainer.MakeBestPolicy(metadata).Save((directory / "best.policy").string());
    std::fprintf(stderr, "rcdpr train %s: evaluation after %lld steps: mean return %.2f, rmse %.2f mm%s\n",
                 learning::AgentName(agent).c_str(), static_cast<long long>(report.env_steps), report.mean_return, rmse_mm,
                 report.is_best ? " (best so far)" : "");
    return true;
  };
  const learning::TrainingSummary summary = trainer.Train(callbacks);
  const learning::EvaluationReport final_evaluation = trainer.EvaluateAndKeepBest();
  callbacks.on_evaluation(final_evaluation);
  save();
  if (!std::filesystem::exists(directory / "best.policy")) trainer.MakeBestPolicy(metadata).Save((directory / "best.policy").string());
  std::ostringstream text;
  text << "command: " << Join(arguments) << "\nagent: " << learning::AgentName(agent) << "\nseed: " << td3.seed
       << "\nepisodes: " << summary.episodes_completed << "\nenv_steps: " << summary.env_steps
       << "\nwall_time_s: " << record.total_wall_time_s(summary.wall_time_s) << "\nbest_evaluation_return: " << record.best_return()
       << "\nbest_evaluation_rmse_mm: " << record.best_rmse_mm()
       << "\nfinal_evaluation_return: " << record.last_evaluation_return()
       << "\nfinal_evaluation_rmse_mm: " << record.last_evaluation_rmse_mm() << "\n";
  WriteFileAtomically((directory / "training.txt").string(), text.str());
  std::cout << text.str();
  if (GnuplotAvailable()) {
    PlotLearningCurve(directory, learning::AgentName(agent));
  } else {
    std::printf("gnuplot not found: no learning_curve.png (install gnuplot-nox); the CSV files are complete\n");
  }
  return 0;
}

}  // namespace rcdpr::tool
