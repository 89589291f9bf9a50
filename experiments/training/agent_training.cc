#include "experiments/training/agent_training.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "experiments/training/agent_environment.h"
#include "experiments/reporting/gnuplot.h"
#include "experiments/reporting/text_format.h"
#include "experiments/training/training_folder.h"
#include "experiments/training/training_record.h"
#include "experiments/training/training_setting.h"
#include "learning/off_policy/off_policy_trainer.h"
#include "learning/td3/td3_agent.h"
#include "systems/io/atomic_file.h"
#include "systems/math/constants.h"

namespace rcdpr::experiments {
std::string TrainAgent(const ExperimentConfig& config, const AgentTrainingSpec& spec,
                       const std::function<void(const std::string& line)>& report) {
  using cdpr::Agent;
  if (!spec.slider_policy.empty() && spec.agent != Agent::kTension) {
    throw std::invalid_argument("TrainAgent: a slider policy goes with the tension agent");
  }
  const std::string agent_name = cdpr::AgentName(spec.agent);
  const AgentTrainingConfig& settings = config.learning.For(spec.agent, spec.slider_policy.empty());
  learning::OffPolicyConfig loop = settings.loop;
  loop.seed = spec.seed;
  if (spec.episodes) loop.episodes = *spec.episodes;
  cdpr::CdprEnvironment training = MakeAgentEnvironment(config, spec.agent, spec.slider_policy);
  cdpr::CdprEnvironment evaluation = MakeAgentEnvironment(config, spec.agent, spec.slider_policy);
  learning::OffPolicyTrainer trainer(training.env.get(), learning::Td3Agent::Factory(settings.td3), loop,
                                     evaluation.env.get());
  const std::filesystem::path directory = spec.out_dir;
  const std::string setting = FormatSettingFields(TrainingFields(config, spec.agent, spec.slider_policy));
  TrainingRecord record;
  if (!spec.resume.empty()) {
    const learning::CheckpointMetadata stored = trainer.LoadCheckpoint(spec.resume);
    const auto recorded = stored.strings.find(kTrainingSettingKey);
    if (recorded == stored.strings.end()) {
      throw std::runtime_error(spec.resume +
                               ": records no training setting (written before checkpoints did), so it "
                               "cannot be checked against this configuration; start a new run");
    }
    const std::string differences =
        DescribeSettingDifferences(ParseSettingFields(recorded->second), ParseSettingFields(setting));
    if (!differences.empty()) {
      throw std::runtime_error(spec.resume + ": trained with another configuration (" + differences + ")");
    }
    try {
      record.RestoreFrom(stored);
    } catch (const std::exception& e) {
      throw std::runtime_error(spec.resume + ": " + e.what());
    }
  }

  const TrainingFolder folder(spec.out_dir, spec.resume, spec.overwrite);
  learning::CheckpointMetadata metadata;
  metadata.strings["agent"] = agent_name;
  metadata.strings["config"] = spec.config_path;
  metadata.strings["seed"] = std::to_string(spec.seed);
  metadata.strings["slider_policy"] = spec.slider_policy;
  RecordDeploymentFields(config, &metadata);
  cdpr::PolicyBlock::StoreScaling(
      cdpr::MakeObservationScaling(config.cdpr.robot, config.cdpr.trajectory.peak_speed_m_per_s,
                                       config.learning.scales),
      &metadata);
  const auto start = std::chrono::steady_clock::now();
  auto elapsed_s = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  auto path = [&](const char* name) { return (directory / name).string(); };
  auto save = [&] {
    learning::CheckpointMetadata checkpoint_metadata = metadata;
    checkpoint_metadata.strings[kTrainingSettingKey] = setting;
    record.StoreIn(elapsed_s(), &checkpoint_metadata);
    trainer.SaveCheckpoint(path("checkpoint.ckpt"), checkpoint_metadata);
    trainer.MakePolicy(metadata).Save(path("policy.policy"));
    record.Write(directory.string());
  };

  double rmse_sum = 0.0;
  int rmse_count = 0;
  // The ETA assumes the remaining episodes run their references to the end (early episodes end
  // after a few steps when the platform strays; extrapolating them underestimates badly), at the
  // rate of the last ten past the warm-up (whose random actions need no updates): remaining
  // episodes x the mean reference length / recent steps per second.
  double reference_steps_sum = 0.0, recent_steps = 0.0, recent_seconds = 0.0, shown_steps = 0.0, shown_seconds = 0.0;
  int references = 0;
  learning::OffPolicyCallbacks callbacks;
  callbacks.on_episode = [&](const learning::EpisodeReport& episode) {
    const double rmse_mm = training.tracking->RmseMm();
    record.AddEpisode(episode, rmse_mm);
    rmse_sum += rmse_mm;
    ++rmse_count;
    reference_steps_sum += training.tracking->reference_steps;
    ++references;
    if (episode.steps_per_second > 0.0) {
      const double seconds = episode.episode_steps / episode.steps_per_second;
      shown_steps += episode.episode_steps;
      shown_seconds += seconds;
      if (!episode.warmup) {
        recent_steps += episode.episode_steps;
        recent_seconds += seconds;
      }
    }
    const int done = episode.episode + 1;
    if (done % 10 == 0 || done == loop.episodes) {
      const double rate = recent_seconds > 0.0 ? recent_steps / recent_seconds : 0.0;
      const std::string eta =
          rate > 0.0 ? StringPrintf("%.0f s", (loop.episodes - done) * (reference_steps_sum / references) / rate)
                     : std::string("unknown (warm-up)");
      const double shown_rate = shown_seconds > 0.0 ? shown_steps / shown_seconds : 0.0;
      recent_steps = recent_seconds = shown_steps = shown_seconds = 0.0;
      report(StringPrintf(
          "rcdpr train %s: episode %d/%d, return %.2f, rmse %.2f mm (mean of last %d), %.0f steps/s, ETA %s",
          agent_name.c_str(), done, loop.episodes, episode.episode_return, rmse_sum / rmse_count, rmse_count,
          shown_rate, eta.c_str()));
      rmse_sum = 0.0;
      rmse_count = 0;
    }
    if (done % config.learning.checkpoint_every_episodes == 0) save();
    return true;
  };
  cdpr::EpisodeTracking before_evaluation = *evaluation.tracking;
  callbacks.on_evaluation = [&](const learning::EvaluationReport& evaluated) {
    const cdpr::EpisodeTracking& after = *evaluation.tracking;
    const double steps = static_cast<double>(after.lifetime_steps - before_evaluation.lifetime_steps);
    const double squared_m2 = after.lifetime_squared_error_sum_m2 - before_evaluation.lifetime_squared_error_sum_m2;
    const double squared_rad2 = after.lifetime_squared_orientation_error_sum_rad2 -
                                before_evaluation.lifetime_squared_orientation_error_sum_rad2;
    const double rmse_mm = steps > 0 ? 1e3 * std::sqrt(squared_m2 / steps) : 0.0;
    const double phi_rms_deg = steps > 0 ? 180.0 / systems::kPi * std::sqrt(squared_rad2 / steps) : 0.0;
    before_evaluation = after;
    record.AddEvaluation(evaluated, rmse_mm, phi_rms_deg);
    if (evaluated.is_best) trainer.MakeBestPolicy(metadata).Save(path("best.policy"));
    report(StringPrintf("rcdpr train %s: evaluation after %lld steps: mean return %.2f, rmse %.2f mm, phi %.2f deg%s",
                        agent_name.c_str(), static_cast<long long>(evaluated.env_steps), evaluated.mean_return,
                        rmse_mm, phi_rms_deg, evaluated.is_best ? " (best so far)" : ""));
    return true;
  };
  const learning::TrainingSummary summary = trainer.Train(callbacks);
  callbacks.on_evaluation(trainer.EvaluateAndKeepBest());
  save();
  if (!std::filesystem::exists(path("best.policy"))) trainer.MakeBestPolicy(metadata).Save(path("best.policy"));
  std::ostringstream text;
  text << "command: " << spec.command << "\nagent: " << agent_name << "\nseed: " << loop.seed
       << "\nepisodes: " << summary.episodes_completed << "\nenv_steps: " << summary.env_steps
       << "\nwall_time_s: " << record.total_wall_time_s(summary.wall_time_s)
       << "\nbest_evaluation_return: " << record.best_return() << "\nbest_evaluation_rmse_mm: " << record.best_rmse_mm()
       << "\nfinal_evaluation_return: " << record.last_evaluation_return()
       << "\nfinal_evaluation_rmse_mm: " << record.last_evaluation_rmse_mm()
       << "\nbest_evaluation_phi_rms_deg: " << record.best_phi_rms_deg()
       << "\nfinal_evaluation_phi_rms_deg: " << record.last_evaluation_phi_rms_deg() << "\n";
  systems::WriteFileAtomically(path("training.txt"), text.str(), "TrainAgent");
  if (GnuplotAvailable()) {
    PlotLearningCurve(directory.string(), "rcdpr train: " + agent_name);
  } else {
    report("gnuplot not found: no learning_curve.png (install gnuplot-nox); the CSV files are complete");
  }
  return text.str();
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
