#include "experiments/training/agent_training.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>

#include "experiments/reporting/gnuplot.h"
#include "experiments/reporting/text_format.h"
#include "experiments/training/evaluation_tracking.h"
#include "experiments/training/initial_actor.h"
#include "experiments/training/randomized_environment.h"
#include "experiments/training/training_folder.h"
#include "experiments/training/training_record.h"
#include "experiments/training/training_run.h"
#include "experiments/training/training_setting.h"
#include "learning/off_policy/off_policy_trainer.h"
#include "learning/td3/td3_agent.h"
#include "systems/math/constants.h"

namespace rcdpr::experiments {
namespace {

// The progress line every 10 episodes: the mean RMSE since the last line, the steps per second,
// and an ETA. The ETA assumes the remaining episodes run their references to the end (early
// episodes end after a few steps when the platform strays; extrapolating them underestimates
// badly), at the rate of the last ten past the warm-up (whose random actions need no updates):
// remaining episodes x the mean reference length / recent steps per second.
class TrainingProgress {
 public:
  TrainingProgress(std::string agent_name, int episodes) : agent_name_(std::move(agent_name)), episodes_(episodes) {}

  // Counts the episode; returns the progress line when one is due, else an empty string.
  std::string AddEpisode(const learning::EpisodeReport& episode, double rmse_mm, int reference_steps) {
    rmse_sum_ += rmse_mm;
    ++rmse_count_;
    reference_steps_sum_ += reference_steps;
    ++references_;
    if (episode.steps_per_second > 0.0) {
      const double seconds = episode.episode_steps / episode.steps_per_second;
      shown_steps_ += episode.episode_steps;
      shown_seconds_ += seconds;
      if (!episode.warmup) {
        recent_steps_ += episode.episode_steps;
        recent_seconds_ += seconds;
      }
    }
    const int done = episode.episode + 1;
    if (done % 10 != 0 && done != episodes_) return "";
    const double rate = recent_seconds_ > 0.0 ? recent_steps_ / recent_seconds_ : 0.0;
    const std::string eta =
        rate > 0.0 ? StringPrintf("%.0f s", (episodes_ - done) * (reference_steps_sum_ / references_) / rate)
                   : std::string("unknown (warm-up)");
    const double shown_rate = shown_seconds_ > 0.0 ? shown_steps_ / shown_seconds_ : 0.0;
    std::string line =
        StringPrintf("rcdpr train %s: episode %d/%d, return %.2f, rmse %.2f mm (mean of last %d), %.0f steps/s, ETA %s",
                     agent_name_.c_str(), done, episodes_, episode.episode_return, rmse_sum_ / rmse_count_, rmse_count_,
                     shown_rate, eta.c_str());
    recent_steps_ = recent_seconds_ = shown_steps_ = shown_seconds_ = 0.0;
    rmse_sum_ = 0.0;
    rmse_count_ = 0;
    return line;
  }

 private:
  std::string agent_name_;
  int episodes_;
  double rmse_sum_ = 0.0;
  int rmse_count_ = 0;
  double reference_steps_sum_ = 0.0, recent_steps_ = 0.0, recent_seconds_ = 0.0, shown_steps_ = 0.0,
         shown_seconds_ = 0.0;
  int references_ = 0;
};

// One run of TrainAgent: its environments, trainer, record and folder.
class AgentTrainingRun {
 public:
  AgentTrainingRun(const ExperimentConfig& config, const AgentTrainingSpec& spec)
      : config_(config),
        spec_(spec),
        agent_name_(cdpr::AgentName(spec.agent)),
        initial_(spec.init_policy.empty() ? std::nullopt
                                          : std::optional<InitialActor>(LoadInitialActor(spec.init_policy, spec.agent,
                                                                                         spec.slider_policy, config))),
        observation_(initial_ ? initial_->observation : cdpr::ObservationVariant::kEq7),
        loop_(LoopOf(config, spec)),
        training_(MakeTrainingEnvironment(config, spec.agent, spec.slider_policy, observation_)),
        evaluation_(MakeTrainingEnvironment(config, spec.agent, spec.slider_policy, observation_)),
        trainer_(training_.env.get(), learning::Td3Agent::Factory(Td3Of(config, spec, initial_)), loop_,
                 evaluation_.env.get()),
        setting_(FormatSettingFields(Setting())) {
    if (initial_ && (initial_->policy.action_bounds().low() != trainer_.algorithm().action_bounds().low() ||
                     initial_->policy.action_bounds().high() != trainer_.algorithm().action_bounds().high())) {
      throw std::runtime_error(spec.init_policy + ": its action bounds differ from the " + agent_name_ +
                               " agent's in this configuration");
    }
  }

  std::string Run(const std::function<void(const std::string& line)>& report);

 private:
  static learning::OffPolicyConfig LoopOf(const ExperimentConfig& config, const AgentTrainingSpec& spec) {
    const AgentTrainingConfig& training = config.learning.For(spec.agent, spec.slider_policy.empty());
    learning::OffPolicyConfig loop = spec.init_policy.empty() ? training.loop : training.fine_tuning_loop;
    loop.seed = spec.seed;
    if (spec.episodes) loop.episodes = *spec.episodes;
    return loop;
  }
  // The agent's TD3 settings; from a given actor, the fine-tuning ones in that actor's shape.
  static learning::Td3Config Td3Of(const ExperimentConfig& config, const AgentTrainingSpec& spec,
                                   const std::optional<InitialActor>& initial) {
    const AgentTrainingConfig& training = config.learning.For(spec.agent, spec.slider_policy.empty());
    return initial ? WithActorShapeOf(training.fine_tuning_td3, initial->policy) : training.td3;
  }
  // What a resumed run must match: TrainingFields, and a fine-tuning run's start and observation.
  SettingFields Setting() const {
    SettingFields fields = TrainingFields(config_, spec_.agent, spec_.slider_policy);
    if (initial_) {
      fields.emplace_back("init_policy", spec_.init_policy);
      fields.emplace_back("observation", cdpr::ObservationVariantName(observation_));
    }
    return fields;
  }

  // Continues spec.resume, which must have been trained with this configuration.
  void Resume();
  // What the policies and checkpoints record: the agent, the configuration, the robot it was
  // trained with, the observation scaling.
  learning::CheckpointMetadata PolicyMetadata() const;
  std::string Path(const char* name) const { return (std::filesystem::path(spec_.out_dir) / name).string(); }
  void Save(double elapsed_s) const;
  std::string Summary(const learning::TrainingSummary& summary) const;

  const ExperimentConfig& config_;
  const AgentTrainingSpec& spec_;
  std::string agent_name_;
  std::optional<InitialActor> initial_;
  cdpr::ObservationVariant observation_;
  learning::OffPolicyConfig loop_;
  AgentEnvironment training_;
  AgentEnvironment evaluation_;
  learning::OffPolicyTrainer trainer_;
  std::string setting_;
  TrainingRecord record_;
  learning::CheckpointMetadata metadata_;
};

void AgentTrainingRun::Resume() {
  ContinueTrainingRecord(spec_.resume, trainer_.LoadCheckpoint(spec_.resume), setting_, &record_);
  if (trainer_.episodes_completed() >= loop_.episodes) {
    throw std::runtime_error(spec_.resume + ": has completed " + std::to_string(trainer_.episodes_completed()) +
                             " episodes, so a run of " + std::to_string(loop_.episodes) +
                             " would train nothing (ask for more with --episodes)");
  }
}

learning::CheckpointMetadata AgentTrainingRun::PolicyMetadata() const {
  learning::CheckpointMetadata metadata =
      MakePolicyMetadata(config_, spec_.agent, spec_.slider_policy, spec_.config_path, spec_.seed, observation_);
  if (initial_) metadata.strings["initial_policy"] = spec_.init_policy;
  return metadata;
}

void AgentTrainingRun::Save(double elapsed_s) const {
  SaveTrainingRun(trainer_, spec_.out_dir, metadata_, setting_, record_, elapsed_s);
}

std::string AgentTrainingRun::Summary(const learning::TrainingSummary& summary) const {
  std::ostringstream text;
  text << "command: " << spec_.command << "\nagent: " << agent_name_;
  if (initial_) {
    text << "\ninitial_policy: " << spec_.init_policy
         << "\nobservation: " << cdpr::ObservationVariantName(observation_);
  }
  text << "\nseed: " << loop_.seed << "\nepisodes: " << summary.episodes_completed
       << "\nenv_steps: " << summary.env_steps << "\n"
       << EvaluationSummaryLines(record_, summary.wall_time_s);
  return text.str();
}

std::string AgentTrainingRun::Run(const std::function<void(const std::string& line)>& report) {
  if (!spec_.resume.empty()) Resume();
  const TrainingFolder folder(spec_.out_dir, spec_.resume, spec_.overwrite);
  metadata_ = PolicyMetadata();
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed_s = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };

  TrainingProgress progress(agent_name_, loop_.episodes);
  learning::OffPolicyCallbacks callbacks;
  callbacks.on_episode = [&](const learning::EpisodeReport& episode) {
    const double rmse_mm = training_.tracking->RmseMm();
    record_.AddEpisode(episode, rmse_mm);
    const std::string line = progress.AddEpisode(episode, rmse_mm, training_.tracking->reference_steps);
    if (!line.empty()) report(line);
    if ((episode.episode + 1) % config_.learning.checkpoint_every_episodes == 0) Save(elapsed_s());
    return true;
  };
  EvaluationTracking held_out(*evaluation_.tracking);
  callbacks.on_evaluation = [&](const learning::EvaluationReport& evaluated) {
    const auto [rmse_mm, phi_rms_deg] = held_out.TakeRmseMmAndPhiRmsDeg();
    record_.AddEvaluation(evaluated, rmse_mm, phi_rms_deg);
    if (evaluated.is_best) trainer_.MakeBestPolicy(metadata_).Save(Path("best.policy"));
    report(StringPrintf("rcdpr train %s: evaluation after %lld steps: mean return %.2f, rmse %.2f mm, phi %.2f deg%s",
                        agent_name_.c_str(), static_cast<long long>(evaluated.env_steps), evaluated.mean_return,
                        rmse_mm, phi_rms_deg, evaluated.is_best ? " (best so far)" : ""));
    return true;
  };
  if (initial_ && spec_.resume.empty()) {
    trainer_.StartFrom(initial_->policy.actor());
    callbacks.on_evaluation(trainer_.EvaluateAndKeepBest());
  }
  const learning::TrainingSummary summary = trainer_.Train(callbacks);
  callbacks.on_evaluation(trainer_.EvaluateAndKeepBest());
  Save(elapsed_s());
  if (!std::filesystem::exists(Path("best.policy"))) trainer_.MakeBestPolicy(metadata_).Save(Path("best.policy"));
  std::string text = Summary(summary);
  FinishTrainingFolder(spec_.out_dir, text, "rcdpr train: " + agent_name_, report);
  return text;
}

}  // namespace

std::string TrainAgent(const ExperimentConfig& config, const AgentTrainingSpec& spec,
                       const std::function<void(const std::string& line)>& report) {
  if (!spec.slider_policy.empty() && spec.agent != cdpr::Agent::kTension) {
    throw std::invalid_argument("TrainAgent: a slider policy goes with the tension agent");
  }
  AgentTrainingRun run(config, spec);
  return run.Run(report);
}

void PlotLearningCurve(const std::string& directory, const std::string& title) {
  const std::filesystem::path folder = directory;
  const std::string curve = GnuplotQuote((folder / "learning_curve.csv").string());
  const std::string evaluations = GnuplotQuote((folder / "evaluations.csv").string());
  const std::string png = (folder / "learning_curve.png").string();
  std::ostringstream script;
  script << "set terminal pngcairo size 1200,800 font ',10'\nset output " << GnuplotQuote(png + ".tmp") << "\n"
         << "set datafile separator ','\nset grid\nset key top left\n"
         << "set multiplot layout 2,1 title " << GnuplotQuote(title) << " noenhanced\n"
         << "set ylabel 'return'\nset xlabel 'episode'\n"
         << "plot " << curve << " using 1:3 skip 1 with lines lc 'gray' title 'training episodes', " << evaluations
         << " using 1:3 skip 1 with linespoints lw 2 lc 'blue' title 'evaluation (held-out references)'\n"
         << "set ylabel 'position RMSE [mm]'\nset logscale y\n"
         << "plot " << curve << " using 1:4 skip 1 with lines lc 'gray' title 'training episodes', " << evaluations
         << " using 1:4 skip 1 with linespoints lw 2 lc 'blue' title 'evaluation'\n"
         << "unset multiplot\n";
  RenderWithGnuplot(script.str(), png + ".tmp", png);
}

}  // namespace rcdpr::experiments
