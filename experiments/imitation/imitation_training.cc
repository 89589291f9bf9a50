#include "experiments/imitation/imitation_training.h"

#include <chrono>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "cdpr/learning/wrench_space_loss.h"
#include "experiments/controllers/controller_resources.h"
#include "experiments/controllers/trained_actors.h"
#include "experiments/reporting/text_format.h"
#include "experiments/training/agent_environment.h"
#include "experiments/training/evaluation_tracking.h"
#include "experiments/training/training_folder.h"
#include "experiments/training/training_record.h"
#include "experiments/training/training_run.h"
#include "experiments/training/training_setting.h"
#include "learning/imitation/dagger_trainer.h"

namespace rcdpr::experiments {
namespace {

std::shared_ptr<const learning::ImitationLoss> MakeLoss(const ExperimentConfig& config,
                                                        const ImitationTrainingSpec& spec) {
  if (spec.loss == "mse") return std::make_shared<learning::MeanSquaredLoss>();
  if (spec.loss == "wrench") {
    return std::make_shared<cdpr::WrenchSpaceLoss>(
        cdpr::CdprModel(config.cdpr.robot),
        cdpr::MakeObservationScaling(config.cdpr.robot, config.cdpr.trajectory.peak_speed_m_per_s,
                                     config.learning.scales, spec.observation),
        config.cdpr.controller, config.learning.imitation.null_weight_m_per_n);
  }
  throw std::invalid_argument("TrainImitation: unknown loss '" + spec.loss + "' (expected mse or wrench)");
}

learning::DaggerConfig DaggerOf(const ExperimentConfig& config, const ImitationTrainingSpec& spec) {
  learning::DaggerConfig dagger = config.learning.imitation.dagger;
  dagger.seed = spec.seed;
  if (spec.rounds) dagger.rounds = *spec.rounds;
  dagger.Validate();
  return dagger;
}

// The progress line of a round, with an ETA from the rates measured so far: collection seconds per
// episode, and training seconds per sample and epoch applied to the dataset each remaining round
// will have (it grows by about the mean round's samples until it is full).
class ImitationProgress {
 public:
  ImitationProgress(std::string name, const learning::DaggerConfig& dagger) : name_(std::move(name)), dagger_(dagger) {}

  void AddEpisodeSeconds(double seconds) {
    collection_s_ += seconds;
    ++episodes_;
  }

  std::string AddRound(const learning::DaggerRoundReport& round, double round_s, double rmse_mm, double phi_deg,
                       bool is_best) {
    const double collected_s = collection_s_ - counted_collection_s_;
    counted_collection_s_ = collection_s_;
    const double training_s = std::max(0.0, round_s - collected_s);
    const double per_sample_epoch_s = training_s / (static_cast<double>(round.dataset_size) * dagger_.epochs_per_round);
    samples_ += round.samples;
    const int done = round.round + 1;
    const double samples_per_round = static_cast<double>(samples_) / done;
    double eta_s = 0.0, dataset = round.dataset_size;
    for (int r = done; r < dagger_.rounds; ++r) {
      dataset = std::min<double>(dataset + samples_per_round, dagger_.max_samples);
      eta_s += collection_s_ / episodes_ * dagger_.episodes_per_round +
               per_sample_epoch_s * dataset * dagger_.epochs_per_round;
    }
    return StringPrintf(
        "rcdpr train %s: round %d/%d, teacher share %.3g, %lld samples, loss %.3g, held-out rmse %.3f mm, phi "
        "%.3f deg%s, ETA %.0f s",
        name_.c_str(), done, dagger_.rounds, round.teacher_share, static_cast<long long>(round.dataset_size),
        round.training_loss, rmse_mm, phi_deg, is_best ? " (best so far)" : "", eta_s);
  }

 private:
  std::string name_;
  learning::DaggerConfig dagger_;
  double collection_s_ = 0.0, counted_collection_s_ = 0.0;
  int episodes_ = 0;
  int64_t samples_ = 0;
};

// One run of TrainImitation: its environments, trainer, record and folder.
class ImitationRun {
 public:
  ImitationRun(const ExperimentConfig& config, const ControllerRegistry& registry, const ImitationTrainingSpec& spec)
      : config_(config),
        spec_(spec),
        name_(cdpr::AgentName(spec.agent) + " (dagger, teacher " + spec.teacher + ", " + spec.loss + " loss, " +
              cdpr::ObservationVariantName(spec.observation) + ")"),
        dagger_(DaggerOf(config, spec)),
        training_(MakeAgentEnvironment(
            config, spec.agent, spec.slider_policy,
            {spec.observation, MakeTeacherBlock(config, registry, spec.teacher, spec.teacher_policies)})),
        evaluation_(MakeAgentEnvironment(config, spec.agent, spec.slider_policy, {spec.observation, nullptr})),
        imitation_(training_.env.get()),
        trainer_(&imitation_, MakeLoss(config, spec), dagger_, evaluation_.env.get()),
        setting_(FormatSettingFields(Setting())) {}

  std::string Run(const std::function<void(const std::string& line)>& report);

 private:
  SettingFields Setting() const {
    SettingFields fields = TrainingFields(config_, spec_.agent, spec_.slider_policy);
    fields.emplace_back("trainer", "dagger");
    fields.emplace_back("teacher", spec_.teacher);
    fields.emplace_back("teacher_policies", spec_.teacher_policies);
    fields.emplace_back("observation", cdpr::ObservationVariantName(spec_.observation));
    fields.emplace_back("learning.imitation.null_weight_m_per_n",
                        systems::FormatShortest(config_.learning.imitation.null_weight_m_per_n));
    return fields;
  }
  void Resume();
  std::string Path(const char* name) const { return (std::filesystem::path(spec_.out_dir) / name).string(); }
  void Save(double elapsed_s) const;
  std::string Summary(const learning::DaggerSummary& summary) const;

  const ExperimentConfig& config_;
  const ImitationTrainingSpec& spec_;
  std::string name_;
  learning::DaggerConfig dagger_;
  cdpr::CdprEnvironment training_;
  cdpr::CdprEnvironment evaluation_;
  learning::DiagramImitationEnv imitation_;
  learning::DaggerTrainer trainer_;
  std::string setting_;
  TrainingRecord record_;
  learning::CheckpointMetadata metadata_;
};

void ImitationRun::Resume() {
  ContinueTrainingRecord(spec_.resume, trainer_.LoadCheckpoint(spec_.resume), setting_, &record_);
  if (trainer_.rounds_completed() >= dagger_.rounds) {
    throw std::runtime_error(spec_.resume + ": has completed " + std::to_string(trainer_.rounds_completed()) +
                             " rounds, so a run of " + std::to_string(dagger_.rounds) +
                             " would train nothing (ask for more with --rounds)");
  }
}

void ImitationRun::Save(double elapsed_s) const {
  SaveTrainingRun(trainer_, spec_.out_dir, metadata_, setting_, record_, elapsed_s);
}

std::string ImitationRun::Summary(const learning::DaggerSummary& summary) const {
  std::ostringstream text;
  text << "command: " << spec_.command << "\nagent: " << cdpr::AgentName(spec_.agent) << "\ntrainer: dagger"
       << "\nteacher: " << spec_.teacher << "\nloss: " << spec_.loss
       << "\nobservation: " << cdpr::ObservationVariantName(spec_.observation) << "\nseed: " << spec_.seed
       << "\nrounds: " << summary.rounds_completed << "\nepisodes: " << summary.episodes_completed
       << "\nenv_steps: " << summary.env_steps << "\nsamples: " << trainer_.dataset().size() << "\n"
       << EvaluationSummaryLines(record_, summary.wall_time_s);
  return text.str();
}

std::string ImitationRun::Run(const std::function<void(const std::string& line)>& report) {
  if (!spec_.resume.empty()) Resume();
  const TrainingFolder folder(spec_.out_dir, spec_.resume, spec_.overwrite);
  metadata_ =
      MakePolicyMetadata(config_, spec_.agent, spec_.slider_policy, spec_.config_path, spec_.seed, spec_.observation);
  metadata_.strings["trainer"] = "dagger";
  metadata_.strings["teacher"] = spec_.teacher;
  metadata_.strings["loss"] = spec_.loss;
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed_s = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  ImitationProgress progress(name_, dagger_);
  EvaluationTracking held_out(*evaluation_.tracking);
  double round_start_s = 0.0;
  learning::DaggerCallbacks callbacks;
  callbacks.on_episode = [&](const learning::EpisodeReport& episode) {
    record_.AddEpisode(episode, training_.tracking->RmseMm());
    if (episode.steps_per_second > 0.0) progress.AddEpisodeSeconds(episode.episode_steps / episode.steps_per_second);
  };
  callbacks.on_round = [&](const learning::DaggerRoundReport& round, const learning::EvaluationReport& evaluated) {
    const auto [rmse_mm, phi_rms_deg] = held_out.TakeRmseMmAndPhiRmsDeg();
    record_.AddEvaluation(evaluated, rmse_mm, phi_rms_deg);
    if (evaluated.is_best) trainer_.MakeBestPolicy(metadata_).Save(Path("best.policy"));
    const double now_s = elapsed_s();
    report(progress.AddRound(round, now_s - round_start_s, rmse_mm, phi_rms_deg, evaluated.is_best));
    round_start_s = now_s;
    Save(now_s);
    return true;
  };
  const learning::DaggerSummary summary = trainer_.Train(callbacks);
  Save(elapsed_s());
  if (!std::filesystem::exists(Path("best.policy"))) trainer_.MakeBestPolicy(metadata_).Save(Path("best.policy"));
  std::string text = Summary(summary);
  FinishTrainingFolder(spec_.out_dir, text, "rcdpr train: " + name_, report);
  return text;
}

}  // namespace

std::unique_ptr<systems::System> MakeTeacherBlock(const ExperimentConfig& config, const ControllerRegistry& registry,
                                                  const std::string& name, const std::string& policies) {
  const ControllerDefinition& teacher = registry.Get(name);
  const TrainedActors actors =
      teacher.needs.actors.empty() ? TrainedActors() : TrainedActors::Load(policies, {&teacher}, config);
  const ControllerResources resources(config, teacher, actors, nullptr);
  cdpr::ControllerBlocks blocks = teacher.make_blocks(resources);
  if (blocks.tension == nullptr) {
    throw std::invalid_argument("teacher '" + name +
                                "' runs one combined block, not a tension block a tension student can learn");
  }
  blocks.tension->set_name("teacher");
  return std::move(blocks.tension);
}

std::string TrainImitation(const ExperimentConfig& config, const ControllerRegistry& registry,
                           const ImitationTrainingSpec& spec,
                           const std::function<void(const std::string& line)>& report) {
  if (spec.agent != cdpr::Agent::kTau && spec.agent != cdpr::Agent::kTension) {
    throw std::invalid_argument("TrainImitation: a student learns tensions (agent tau or tension), not " +
                                cdpr::AgentName(spec.agent));
  }
  if (!spec.slider_policy.empty() && spec.agent != cdpr::Agent::kTension) {
    throw std::invalid_argument("TrainImitation: a slider policy goes with the tension agent");
  }
  if (config.learning.domain_randomization.Enabled()) {
    throw std::invalid_argument(
        "TrainImitation: students learn on the configuration's robot; learning.domain_randomization is for the "
        "TD3 agents");
  }
  ImitationRun run(config, registry, spec);
  return run.Run(report);
}

}  // namespace rcdpr::experiments
