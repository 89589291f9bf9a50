#include "learning/imitation/dagger_trainer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>

#include "learning/common/random_generator.h"

namespace rcdpr::learning {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

// x' = A x + B u with the teacher u* = 2 tanh(K x): a student without hidden layers (2 tanh(W x +
// b) over the bounds [-2, 2]^2) can represent it exactly, W = K and b = 0.
// (Dynamic sizes throughout: GCC 12 warns falsely on fixed 2-vectors copied into dynamic ones.)
struct LinearSystem {
  Eigen::MatrixXd a = (Eigen::MatrixXd(2, 2) << 0.9, 0.2, 0.0, 0.8).finished();
  Eigen::MatrixXd b = 0.3 * Eigen::MatrixXd::Identity(2, 2);
  Eigen::MatrixXd k = (Eigen::MatrixXd(2, 2) << -0.5, 0.2, 0.1, -0.4).finished();
  int length = 20;

  Eigen::VectorXd Start(uint64_t seed) const {
    RandomGenerator generator(seed);
    Eigen::VectorXd x(2);
    x << generator.Uniform(-1.0, 1.0), generator.Uniform(-1.0, 1.0);
    return x;
  }
  Eigen::VectorXd Teacher(const Eigen::VectorXd& x) const { return 2.0 * (k * x).array().tanh().matrix(); }
  Eigen::VectorXd Clip(const Eigen::Ref<const Eigen::VectorXd>& u) const { return u.cwiseMax(-2.0).cwiseMin(2.0); }
};

// The system with its teacher, counting the steps the teacher drove.
class LinearTeacherEnv final : public ImitationEnvironment {
 public:
  explicit LinearTeacherEnv(LinearSystem system) : system_(std::move(system)) {
    step_.observation = Eigen::VectorXd::Zero(2);
    step_.teacher_action = Eigen::VectorXd::Zero(2);
  }
  int observation_size() const override { return 2; }
  const Eigen::VectorXd& action_low() const override { return low_; }
  const Eigen::VectorXd& action_high() const override { return high_; }
  const Eigen::VectorXd& Reset(uint64_t seed) override {
    x_ = system_.Start(seed);
    steps_ = 0;
    first_ = x_;
    return first_;
  }
  const ImitationStep& Step(const Eigen::Ref<const Eigen::VectorXd>& action, bool teacher_acts) override {
    step_.teacher_action = system_.Teacher(x_);
    Eigen::VectorXd u = system_.Clip(action);
    if (teacher_acts) u = step_.teacher_action;
    teacher_steps += teacher_acts ? 1 : 0;
    ++total_steps;
    x_ = system_.a * x_ + system_.b * u;
    step_.observation = x_;
    step_.reward = -x_.squaredNorm();
    step_.terminated = false;
    step_.truncated = ++steps_ >= system_.length;
    return step_;
  }

  int teacher_steps = 0;
  int total_steps = 0;

 private:
  LinearSystem system_;
  Eigen::VectorXd low_ = Eigen::VectorXd::Constant(2, -2.0), high_ = Eigen::VectorXd::Constant(2, 2.0);
  Eigen::VectorXd x_ = Eigen::VectorXd::Zero(2);
  Eigen::VectorXd first_;
  int steps_ = 0;
  ImitationStep step_;
};

// The same system as an MDP, for the held-out evaluation.
class LinearEnv final : public Environment {
 public:
  explicit LinearEnv(LinearSystem system)
      : Environment(2, Eigen::VectorXd::Constant(2, -2.0), Eigen::VectorXd::Constant(2, 2.0)),
        system_(std::move(system)) {}

 private:
  void DoReset(uint64_t seed, Eigen::Ref<Eigen::VectorXd> observation) override {
    x_ = system_.Start(seed);
    steps_ = 0;
    observation = x_;
  }
  void DoStep(const Eigen::Ref<const Eigen::VectorXd>& action, StepResult* result) override {
    x_ = system_.a * x_ + system_.b * system_.Clip(action);
    result->observation = x_;
    result->reward = -x_.squaredNorm();
    result->truncated = ++steps_ >= system_.length;
  }
  LinearSystem system_;
  Eigen::VectorXd x_ = Eigen::VectorXd::Zero(2);
  int steps_ = 0;
};

// Weighs only the first action entry: the second is left free.
class FirstEntryLoss final : public ImitationLoss {
 public:
  std::string name() const override { return "first-entry"; }
  void CalcMetric(const Eigen::Ref<const Eigen::VectorXd>&, Eigen::Ref<Eigen::MatrixXd> metric) const override {
    metric.setZero();
    metric(0, 0) = 1.0;
  }
};

DaggerConfig LinearConfig() {
  DaggerConfig config;
  config.rounds = 4;
  config.episodes_per_round = 20;
  config.epochs_per_round = 150;
  config.batch_size = 32;
  config.max_samples = 5000;
  config.hidden_sizes = {};
  config.learning_rate = 1e-2;
  config.evaluation_seeds = {1000, 1001};
  config.seed = 3;
  return config;
}

class DaggerTrainerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = fs::temp_directory_path() / ("rcdpr_dagger_test_" + std::to_string(::getpid()) + "_" +
                                              ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(directory_);
    fs::create_directories(directory_);
  }
  void TearDown() override { fs::remove_all(directory_); }
  std::string Path(const std::string& name) const { return (directory_ / name).string(); }

  LinearSystem system_;
  LinearTeacherEnv imitation_{system_};
  LinearEnv evaluation_{system_};
  fs::path directory_;
};

TEST_F(DaggerTrainerTest, RecoversALinearTeacher) {
  DaggerTrainer trainer(&imitation_, std::make_shared<MeanSquaredLoss>(), LinearConfig(), &evaluation_);
  const DaggerSummary summary = trainer.Train();
  EXPECT_EQ(summary.rounds_completed, 4);
  EXPECT_EQ(summary.episodes_completed, 80);
  EXPECT_EQ(trainer.dataset().size(), 80 * system_.length);
  const Eigen::MatrixXd weight = trainer.student().weight(0).cast<double>();
  EXPECT_LT((weight - system_.k).cwiseAbs().maxCoeff(), 2e-3) << weight;
  EXPECT_LT(trainer.student().bias(0).cwiseAbs().maxCoeff(), 2e-3) << trainer.student().bias(0).transpose();
  // Deployed, the student acts as the teacher does.
  const ActorPolicy policy = trainer.MakeBestPolicy();
  Eigen::VectorXd action(2);
  Eigen::VectorXd x(2);
  x << 0.7, -0.4;
  ActorPolicy deployed = policy;
  deployed.CalcAction(x, action);
  EXPECT_LT((action - system_.Teacher(x)).cwiseAbs().maxCoeff(), 5e-3);
}

TEST_F(DaggerTrainerTest, TheTeacherActsWithTheRoundsShare) {
  DaggerConfig config = LinearConfig();
  config.rounds = 1;
  config.episodes_per_round = 50;
  config.epochs_per_round = 1;
  DaggerTrainer cloning(&imitation_, std::make_shared<MeanSquaredLoss>(), config, &evaluation_);
  cloning.Train();
  EXPECT_EQ(imitation_.teacher_steps, imitation_.total_steps);  // round 0, share 1: behaviour cloning

  config.first_teacher_share = 0.5;
  LinearTeacherEnv mixed(system_);
  DaggerTrainer dagger(&mixed, std::make_shared<MeanSquaredLoss>(), config, &evaluation_);
  EXPECT_DOUBLE_EQ(dagger.TeacherShare(0), 0.5);
  EXPECT_DOUBLE_EQ(dagger.TeacherShare(2), 0.125);
  dagger.Train();
  const double share = static_cast<double>(mixed.teacher_steps) / mixed.total_steps;
  EXPECT_NEAR(share, 0.5, 0.1) << mixed.teacher_steps << " of " << mixed.total_steps;
}

TEST_F(DaggerTrainerTest, TheLossMetricDecidesWhatIsLearned) {
  DaggerTrainer trainer(&imitation_, std::make_shared<FirstEntryLoss>(), LinearConfig(), &evaluation_);
  trainer.Train();
  const Eigen::MatrixXd weight = trainer.student().weight(0).cast<double>();
  EXPECT_LT((weight.row(0) - system_.k.row(0)).cwiseAbs().maxCoeff(), 2e-3) << weight;
  // The unweighted entry gets no gradient: its row keeps its initial draw, far from K's.
  DaggerConfig untrained = LinearConfig();
  const DaggerTrainer fresh(&imitation_, std::make_shared<FirstEntryLoss>(), untrained, &evaluation_);
  EXPECT_EQ(trainer.student().weight(0).row(1), fresh.student().weight(0).row(1));
}

TEST_F(DaggerTrainerTest, ResumingGivesTheSameStudentBitForBit) {
  const auto decaying = [] {
    DaggerConfig config = LinearConfig();
    config.learning_rate_decay = 0.7;
    return config;
  };
  DaggerTrainer straight(&imitation_, std::make_shared<MeanSquaredLoss>(), decaying(), &evaluation_);
  straight.Train();

  DaggerConfig half = decaying();
  half.rounds = 2;
  // A decaying learning rate resumes at its place in the schedule.
  LinearTeacherEnv first_env(system_);
  DaggerTrainer first(&first_env, std::make_shared<MeanSquaredLoss>(), half, &evaluation_);
  first.Train();
  CheckpointMetadata metadata;
  metadata.strings["note"] = "half way";
  first.SaveCheckpoint(Path("dagger.ckpt"), metadata);

  LinearTeacherEnv second_env(system_);
  DaggerTrainer second(&second_env, std::make_shared<MeanSquaredLoss>(), decaying(), &evaluation_);
  EXPECT_EQ(second.LoadCheckpoint(Path("dagger.ckpt")), metadata);
  EXPECT_EQ(second.rounds_completed(), 2);
  second.Train();
  EXPECT_EQ(second.student().parameters(), straight.student().parameters());
  EXPECT_EQ(second.MakeBestPolicy().actor().parameters(), straight.MakeBestPolicy().actor().parameters());
  EXPECT_EQ(second.best_evaluation_return(), straight.best_evaluation_return());
  EXPECT_EQ(second.env_steps(), straight.env_steps());
}

TEST_F(DaggerTrainerTest, ACheckpointOfOtherSettingsIsRefusedByName) {
  DaggerTrainer trainer(&imitation_, std::make_shared<MeanSquaredLoss>(), LinearConfig(), &evaluation_);
  trainer.SaveCheckpoint(Path("dagger.ckpt"));
  DaggerConfig other = LinearConfig();
  other.epochs_per_round = 7;
  DaggerTrainer different(&imitation_, std::make_shared<MeanSquaredLoss>(), other, &evaluation_);
  EXPECT_THAT([&] { different.LoadCheckpoint(Path("dagger.ckpt")); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("epochs_per_round (expected 7, got 150)")));
  DaggerTrainer other_loss(&imitation_, std::make_shared<FirstEntryLoss>(), LinearConfig(), &evaluation_);
  EXPECT_THAT([&] { other_loss.LoadCheckpoint(Path("dagger.ckpt")); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("loss (expected first-entry, got mse)")));
  EXPECT_EQ(other_loss.rounds_completed(), 0);
}

TEST(DaggerConfig, InvalidSettingsAreNamed) {
  DaggerConfig config;
  config.teacher_share_decay = 1.5;
  EXPECT_THAT([&] { config.Validate(); }, ::testing::ThrowsMessage<FieldError>(
                                              HasSubstr("teacher_share_decay is invalid (expected a value in [0, 1]")));
  config = DaggerConfig();
  config.max_samples = 10;
  EXPECT_THAT([&] { config.Validate(); }, ::testing::ThrowsMessage<FieldError>(HasSubstr("max_samples")));
  const DaggerConfig round_trip = DaggerConfig::FromFields(DaggerConfig().ToFields());
  EXPECT_EQ(round_trip.ToFields(), DaggerConfig().ToFields());
}

TEST(ImitationDataset, KeepsTheNewestSamplesInARing) {
  ImitationDataset dataset(1, 1, 3);
  const Eigen::MatrixXd metric = Eigen::MatrixXd::Identity(1, 1);
  for (int i = 0; i < 5; ++i) dataset.Add(Eigen::VectorXd::Constant(1, i), Eigen::VectorXd::Constant(1, -i), metric);
  EXPECT_EQ(dataset.size(), 3);
  EXPECT_EQ(dataset.samples_added(), 5);
  // Samples 3 and 4 overwrote 0 and 1.
  EXPECT_EQ(dataset.observation(0)[0], 3.0f);
  EXPECT_EQ(dataset.observation(1)[0], 4.0f);
  EXPECT_EQ(dataset.observation(2)[0], 2.0f);
  EXPECT_EQ(dataset.action(2)[0], -2.0f);
}

}  // namespace
}  // namespace rcdpr::learning
