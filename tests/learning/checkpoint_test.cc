#include "learning/common/checkpoint.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "learning/common/binary_writer.h"
#include "learning/config/checkpoint_fields.h"
#include "learning/environments/pendulum_env.h"
#include "learning/networks/actor_policy.h"
#include "learning/off_policy/off_policy_trainer.h"
#include "systems/io/atomic_file.h"
#include "tests/test_utilities/td3_training.h"

namespace rcdpr::learning {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

namespace fs = std::filesystem;

// A fresh directory per test under the system temporary directory.
class CheckpointTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    directory_ =
        fs::temp_directory_path() / ("rcdpr_checkpoint_test_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(directory_);
    fs::create_directories(directory_);
  }
  void TearDown() override { fs::remove_all(directory_); }

  std::string Path(const std::string& name) const { return (directory_ / name).string(); }

  static std::string ReadBytes(const std::string& path) {
    std::ifstream file(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
  }
  static void WriteBytes(const std::string& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  }

  // A small trainer on the pendulum, trained for two short episodes.
  static test::Td3Training SmallConfig() { return test::TinyTd3Training(); }

  static ActorPolicy SmallPolicy() {
    Mlp actor({3, 8, 1}, {Activation::kRelu, Activation::kTanh}, 5);
    CheckpointMetadata metadata;
    metadata.strings["agent"] = "tau";
    metadata.strings["config"] = "a: 1\nb: [2, 3]\n";
    Eigen::VectorXf scale(3);
    scale << 1.0f, 0.5f, 0.125f;
    metadata.vectors["observation_scale"] = scale;
    return ActorPolicy(actor, ActionBounds(Eigen::VectorXf::Constant(1, -2.0f), Eigen::VectorXf::Constant(1, 2.0f)),
                       metadata);
  }

  fs::path directory_;
};

TEST_F(CheckpointTest, PolicyRoundTrip) {
  ActorPolicy policy = SmallPolicy();
  policy.Save(Path("policy.bin"));
  ActorPolicy loaded = ActorPolicy::Load(Path("policy.bin"));
  EXPECT_EQ(loaded.actor().parameters(), policy.actor().parameters());
  EXPECT_EQ(loaded.actor().DescribeShape(), policy.actor().DescribeShape());
  EXPECT_EQ(loaded.action_bounds().low(), policy.action_bounds().low());
  EXPECT_EQ(loaded.action_bounds().high(), policy.action_bounds().high());
  EXPECT_TRUE(loaded.metadata() == policy.metadata());
  Eigen::VectorXf observation(3), a(1), b(1);
  observation << 0.1f, -0.7f, 2.0f;
  policy.CalcAction(observation, a);
  loaded.CalcAction(observation, b);
  EXPECT_EQ(a, b);
  // The policy file is small: header, bounds, shape, 41 parameters, metadata.
  EXPECT_LT(fs::file_size(Path("policy.bin")), 600u);
}

TEST_F(CheckpointTest, TrainingCheckpointRoundTrip) {
  PendulumEnv env;
  OffPolicyTrainer trainer = test::MakeTd3Trainer(&env, SmallConfig());
  trainer.Train();
  CheckpointMetadata metadata;
  metadata.strings["agent"] = "pendulum";
  trainer.SaveCheckpoint(Path("run.ckpt"), metadata);

  PendulumEnv other_env;
  OffPolicyTrainer restored = test::MakeTd3Trainer(&other_env, SmallConfig());
  EXPECT_TRUE(restored.LoadCheckpoint(Path("run.ckpt")) == metadata);
  EXPECT_EQ(restored.env_steps(), 400);
  EXPECT_EQ(restored.episodes_completed(), 2);
  const Td3Agent& a = test::Td3Of(trainer);
  const Td3Agent& b = test::Td3Of(restored);
  EXPECT_EQ(a.actor().parameters(), b.actor().parameters());
  EXPECT_EQ(a.target_critic2().parameters(), b.target_critic2().parameters());
  EXPECT_EQ(a.critic1_optimizer().second_moment(), b.critic1_optimizer().second_moment());
  EXPECT_EQ(a.actor_optimizer().step_count(), b.actor_optimizer().step_count());
  EXPECT_EQ(a.num_critic_updates(), 300);
  EXPECT_EQ(b.num_critic_updates(), 300);
  EXPECT_EQ(a.generator().state(), b.generator().state());
  EXPECT_EQ(trainer.replay_buffer().size(), restored.replay_buffer().size());
  EXPECT_EQ(trainer.replay_buffer().next_index(), restored.replay_buffer().next_index());
  EXPECT_EQ(trainer.replay_buffer().observations(), restored.replay_buffer().observations());
  EXPECT_EQ(trainer.replay_buffer().generator().state(), restored.replay_buffer().generator().state());
  ConfigFields settings = SmallConfig().td3().ToFields();
  const ConfigFields loop = SmallConfig().loop().ToFields();
  settings.insert(settings.end(), loop.begin(), loop.end());
  EXPECT_EQ(OffPolicyTrainer::ReadCheckpointFields(Path("run.ckpt")), settings);
}

// A TD3 checkpoint of the release before anchor_alpha and actor_start_steps (the same bytes
// without those two settings) resumes into today's trainer of the default settings, bit for bit.
TEST_F(CheckpointTest, ACheckpointOfTheEarlierSettingsResumes) {
  PendulumEnv env;
  OffPolicyTrainer trainer = test::MakeTd3Trainer(&env, SmallConfig());
  trainer.Train();
  trainer.SaveCheckpoint(Path("run.ckpt"));
  const ConfigFields fields = OffPolicyTrainer::ReadCheckpointFields(Path("run.ckpt"));
  ConfigFields earlier;
  for (const auto& field : fields) {
    if (field.first != "anchor_alpha" && field.first != "actor_start_steps") earlier.push_back(field);
  }
  ASSERT_EQ(earlier.size() + 2, fields.size());
  BinaryWriter current_block, earlier_block;
  WriteConfigFields(fields, &current_block);
  WriteConfigFields(earlier, &earlier_block);
  std::string payload = ReadCheckpointFile(Path("run.ckpt"), CheckpointKind::kTraining, "test");
  const size_t at = payload.find(current_block.bytes());
  ASSERT_NE(at, std::string::npos);
  payload.replace(at, current_block.bytes().size(), earlier_block.bytes());
  WriteCheckpointFile(Path("earlier.ckpt"), CheckpointKind::kTraining, payload, "test");

  PendulumEnv other_env;
  OffPolicyTrainer restored = test::MakeTd3Trainer(&other_env, SmallConfig());
  restored.LoadCheckpoint(Path("earlier.ckpt"));
  EXPECT_EQ(test::Td3Of(restored).actor().parameters(), test::Td3Of(trainer).actor().parameters());
  EXPECT_EQ(test::Td3Of(restored).generator().state(), test::Td3Of(trainer).generator().state());
  test::Td3Training anchored = SmallConfig();
  anchored.anchor_alpha = 2.5;
  OffPolicyTrainer other = test::MakeTd3Trainer(&other_env, anchored);
  EXPECT_THAT([&] { other.LoadCheckpoint(Path("earlier.ckpt")); },
              ThrowsMessage<std::runtime_error>(HasSubstr("anchor_alpha (expected 2.5, got 0)")));
}

TEST_F(CheckpointTest, TruncatedFilesAreRejected) {
  SmallPolicy().Save(Path("policy.bin"));
  const std::string bytes = ReadBytes(Path("policy.bin"));
  for (size_t length : {size_t{0}, size_t{5}, size_t{20}, size_t{31}, bytes.size() / 2, bytes.size() - 1}) {
    SCOPED_TRACE(length);
    WriteBytes(Path("cut.bin"), bytes.substr(0, length));
    EXPECT_THAT([&] { ActorPolicy::Load(Path("cut.bin")); },
                ThrowsMessage<std::runtime_error>(
                    AllOf(HasSubstr("ActorPolicy::Load: file '" + Path("cut.bin") + "'"), HasSubstr("is truncated"))));
  }
}

TEST_F(CheckpointTest, FlippedByteIsACheckSumMismatch) {
  SmallPolicy().Save(Path("policy.bin"));
  std::string bytes = ReadBytes(Path("policy.bin"));
  for (size_t offset : {size_t{30}, bytes.size() / 2, bytes.size() - 9, bytes.size() - 1}) {
    SCOPED_TRACE(offset);
    std::string damaged = bytes;
    damaged[offset] = static_cast<char>(damaged[offset] ^ 0x10);
    WriteBytes(Path("damaged.bin"), damaged);
    EXPECT_THAT(
        [&] { ActorPolicy::Load(Path("damaged.bin")); },
        ThrowsMessage<std::runtime_error>(AllOf(HasSubstr(Path("damaged.bin")), HasSubstr("checksum mismatch"))));
  }
}

// Every damaged header byte, and damaged payload bytes, give a clear error that names the file and
// says what is wrong; none computes an expectation from the damaged size or allocates from it.
TEST_F(CheckpointTest, EveryFlippedHeaderByteIsACorruptFile) {
  SmallPolicy().Save(Path("policy.bin"));
  const std::string bytes = ReadBytes(Path("policy.bin"));
  const std::string payload_bytes = std::to_string(bytes.size() - 32);
  std::vector<size_t> offsets;
  for (size_t offset = 0; offset < kCheckpointHeaderBytes; ++offset) offsets.push_back(offset);
  for (size_t offset : {size_t{24}, size_t{31}, size_t{40}, size_t{100}, bytes.size() / 2, bytes.size() - 9}) {
    offsets.push_back(offset);
  }
  for (size_t offset : offsets) {
    for (int mask : {0x01, 0x40, 0x80, 0xff}) {
      SCOPED_TRACE("offset " + std::to_string(offset) + ", mask " + std::to_string(mask));
      std::string damaged = bytes;
      damaged[offset] = static_cast<char>(damaged[offset] ^ mask);
      WriteBytes(Path("damaged.bin"), damaged);
      std::string message;
      try {
        ActorPolicy::Load(Path("damaged.bin"));
      } catch (const std::runtime_error& e) {
        message = e.what();
      }
      EXPECT_THAT(message, HasSubstr("ActorPolicy::Load: file '" + Path("damaged.bin") + "'"));
      // Kind 2 (a policy) with its low bit flipped is 3 (an imitation checkpoint), a known kind:
      // the checksum, which covers the header, catches it.
      const bool known_kind = offset == 12 && mask == 0x01;
      const bool kind_field = offset >= 12 && offset < 16 && !known_kind;
      const bool size_field = offset >= 16 && offset < 24;
      std::string expected;
      if (offset < 8) {
        expected = "is not an rcdpr checkpoint (wrong magic, expected \"RCDPRTD3\", got \"";
      } else if (offset < 12) {
        expected = "is corrupt or from another rcdpr: unsupported format version (expected 1, got ";
      } else if (kind_field) {
        expected = "is corrupt: unknown kind ";
      } else if (size_field) {
        expected = "bytes, but the file has " + payload_bytes + " bytes between header and checksum";
      } else {
        expected = "is corrupt: checksum mismatch (stored 0x";
      }
      EXPECT_THAT(message, HasSubstr(expected));
    }
  }
  // The example of the issue: the size field's fifth byte flipped by 0x40 (2^38 bytes more).
  std::string damaged = bytes;
  damaged[20] = static_cast<char>(damaged[20] ^ 0x40);
  WriteBytes(Path("damaged.bin"), damaged);
  EXPECT_THAT(
      [&] { ActorPolicy::Load(Path("damaged.bin")); },
      ThrowsMessage<std::runtime_error>(HasSubstr(
          "is truncated or corrupt: its header gives a payload of " +
          std::to_string(bytes.size() - 32 + (uint64_t{0x40} << 32)) + " bytes, but the file has " + payload_bytes +
          " bytes between header and checksum (file size " + std::to_string(bytes.size()) + ")")));
  damaged = bytes;
  damaged[16] = static_cast<char>(damaged[16] ^ 0x01);
  WriteBytes(Path("damaged.bin"), damaged);
  const bool odd = (bytes.size() - 32) % 2 == 1;
  EXPECT_THAT(
      [&] { ActorPolicy::Load(Path("damaged.bin")); },
      ThrowsMessage<std::runtime_error>(HasSubstr(odd ? "(trailing bytes, file size" : "is truncated or corrupt")));
}

TEST_F(CheckpointTest, DirectoriesAreNotCheckpoints) {
  EXPECT_THAT([&] { ActorPolicy::Load(directory_.string()); },
              ThrowsMessage<std::runtime_error>(
                  HasSubstr("file '" + directory_.string() + "' is a directory, not a checkpoint")));
  EXPECT_THAT(
      [&] { ReadCheckpointFile("/dev/null", CheckpointKind::kPolicy, "Test"); },
      ThrowsMessage<std::runtime_error>(HasSubstr("Test: file '/dev/null' is not a regular file, not a checkpoint")));
}

// A well-formed file whose network claims 2^40 parameters: rejected against the bytes left before
// anything is allocated (it used to ask Eigen for 4 TB).
TEST_F(CheckpointTest, AbsurdNetworkSizesAreBoundedByTheFile) {
  BinaryWriter writer;
  const float low = -1.0f, high = 1.0f;
  writer.WriteFloats(&low, 1);
  writer.WriteFloats(&high, 1);
  writer.WriteU64(2);
  writer.WriteU64(1 << 20);
  writer.WriteU64(1 << 20);
  writer.WriteString("tanh");
  writer.WriteFloats(&low, 1);
  WriteCheckpointFile(Path("huge.policy"), CheckpointKind::kPolicy, writer.bytes(), "Test");
  EXPECT_THAT([&] { ActorPolicy::Load(Path("huge.policy")); },
              ThrowsMessage<std::runtime_error>(HasSubstr(
                  "truncated payload: actor parameters claims 1099512676352 values of 4 bytes (only 12 bytes left)")));
}

TEST_F(CheckpointTest, WrongMagicVersionAndKindAreNamed) {
  SmallPolicy().Save(Path("policy.bin"));
  const std::string bytes = ReadBytes(Path("policy.bin"));
  std::string magic = bytes;
  magic[0] = 'X';
  WriteBytes(Path("magic.bin"), magic);
  EXPECT_THAT([&] { ActorPolicy::Load(Path("magic.bin")); },
              ThrowsMessage<std::runtime_error>(HasSubstr("is not an rcdpr checkpoint (wrong magic")));
  std::string version = bytes;
  version[8] = 2;
  WriteBytes(Path("version.bin"), version);
  EXPECT_THAT([&] { ActorPolicy::Load(Path("version.bin")); },
              ThrowsMessage<std::runtime_error>(HasSubstr("unsupported format version (expected 1, got 2)")));
  PendulumEnv env;
  OffPolicyTrainer trainer = test::MakeTd3Trainer(&env, SmallConfig());
  EXPECT_THAT([&] { trainer.LoadCheckpoint(Path("policy.bin")); },
              ThrowsMessage<std::runtime_error>(
                  HasSubstr("has the wrong kind (expected a training checkpoint, got a policy file)")));
  EXPECT_THAT(
      [&] { ActorPolicy::Load(Path("missing.bin")); },
      ThrowsMessage<std::runtime_error>(HasSubstr("missing.bin' cannot be opened (No such file or directory)")));
}

TEST_F(CheckpointTest, WrongShapeIsNamed) {
  PendulumEnv env;
  OffPolicyTrainer small = test::MakeTd3Trainer(&env, SmallConfig());
  small.SaveCheckpoint(Path("small.ckpt"));
  test::Td3Training wider = SmallConfig();
  wider.actor_hidden_sizes = {16};
  OffPolicyTrainer wide = test::MakeTd3Trainer(&env, wider);
  const Eigen::VectorXf before = test::Td3Of(wide).actor().parameters();
  EXPECT_THAT([&] { wide.LoadCheckpoint(Path("small.ckpt")); },
              ThrowsMessage<std::runtime_error>(AllOf(
                  HasSubstr("OffPolicyTrainer::LoadCheckpoint: file '" + Path("small.ckpt") + "': wrong shape"),
                  HasSubstr("actor [3, 8, 1] relu-tanh"), HasSubstr("expected 3, 1, actor [3, 16, 1] relu-tanh"))));
  EXPECT_EQ(test::Td3Of(wide).actor().parameters(), before);

  SmallPolicy().Save(Path("policy.bin"));
  EXPECT_THAT([&] { ActorPolicy::Load(Path("policy.bin"), 5, 2); },
              ThrowsMessage<std::runtime_error>(
                  HasSubstr("wrong shape: the policy maps 3 observations to 1 actions (expected 5 and 2)")));
}

// A training checkpoint whose upper action bound is longer than its lower one (found by checkpoint_fuzzer: the
// bounds were compared element-wise before their sizes were).
TEST_F(CheckpointTest, BoundsOfUnequalSizesAreAWrongShape) {
  PendulumEnv env;
  OffPolicyTrainer trainer = test::MakeTd3Trainer(&env, SmallConfig());
  BinaryWriter writer;
  writer.WriteU64(3);
  const float low[] = {-2.0f};
  const float high[] = {2.0f, 2.0f};
  writer.WriteFloats(low, 1);
  writer.WriteFloats(high, 2);
  writer.WriteString(test::Td3Of(trainer).actor().DescribeShape());
  writer.WriteString(test::Td3Of(trainer).DescribeCriticShape());
  WriteCheckpointFile(Path("uneven.ckpt"), CheckpointKind::kTraining, writer.bytes(), "test");
  EXPECT_THAT([&] { trainer.LoadCheckpoint(Path("uneven.ckpt")); },
              ThrowsMessage<std::runtime_error>(HasSubstr("wrong shape: the checkpoint has observation size 3, "
                                                          "action bounds of sizes 1 and 2")));
}

TEST_F(CheckpointTest, DifferentConfigurationIsNamedButRunLengthMayChange) {
  PendulumEnv env;
  OffPolicyTrainer trainer = test::MakeTd3Trainer(&env, SmallConfig());
  trainer.SaveCheckpoint(Path("run.ckpt"));
  test::Td3Training other = SmallConfig();
  other.batch_size = 32;
  other.discount = 0.98;
  OffPolicyTrainer mismatched = test::MakeTd3Trainer(&env, other);
  EXPECT_THAT([&] { mismatched.LoadCheckpoint(Path("run.ckpt")); },
              ThrowsMessage<std::runtime_error>(
                  HasSubstr("configuration differs from the trainer's: discount (expected 0.97999999999999998, got "
                            "0.98999999999999999), batch_size (expected 32, got 16)")));
  test::Td3Training longer = SmallConfig();
  longer.episodes = 10;
  longer.max_env_steps = 5000;
  OffPolicyTrainer extended = test::MakeTd3Trainer(&env, longer);
  EXPECT_NO_THROW(extended.LoadCheckpoint(Path("run.ckpt")));
  EXPECT_EQ(extended.config().episodes, 10);
}

TEST_F(CheckpointTest, WritesAreAtomic) {
  ActorPolicy policy = SmallPolicy();
  policy.Save(Path("policy.bin"));
  EXPECT_TRUE(fs::exists(Path("policy.bin")));
  EXPECT_FALSE(fs::exists(systems::TemporaryPathFor(Path("policy.bin"))));
  // A failed write (here: the temporary cannot be created) leaves the previous file intact.
  const std::string before = ReadBytes(Path("policy.bin"));
  fs::create_directory(systems::TemporaryPathFor(Path("policy.bin")));
  EXPECT_THAT(
      [&] { policy.Save(Path("policy.bin")); },
      ThrowsMessage<std::runtime_error>(HasSubstr("ActorPolicy::Save: cannot open '" +
                                                  systems::TemporaryPathFor(Path("policy.bin")) + "' for writing")));
  EXPECT_EQ(ReadBytes(Path("policy.bin")), before);
  EXPECT_NO_THROW(ActorPolicy::Load(Path("policy.bin")));
  // Nothing at all is created when the directory does not exist.
  EXPECT_THAT([&] { policy.Save(Path("no_such_dir/policy.bin")); },
              ThrowsMessage<std::runtime_error>(HasSubstr("cannot open")));
  EXPECT_FALSE(fs::exists(Path("no_such_dir")));
}

TEST_F(CheckpointTest, FailedLoadLeavesTrainerUnchanged) {
  PendulumEnv env;
  OffPolicyTrainer trainer = test::MakeTd3Trainer(&env, SmallConfig());
  trainer.Train();
  trainer.SaveCheckpoint(Path("run.ckpt"));
  std::string bytes = ReadBytes(Path("run.ckpt"));
  bytes[bytes.size() / 2] ^= 1;
  WriteBytes(Path("damaged.ckpt"), bytes);
  OffPolicyTrainer fresh = test::MakeTd3Trainer(&env, SmallConfig());
  EXPECT_THROW(fresh.LoadCheckpoint(Path("damaged.ckpt")), std::runtime_error);
  EXPECT_EQ(fresh.env_steps(), 0);
  EXPECT_EQ(fresh.replay_buffer().size(), 0);
}

TEST(Fnv1a64, KnownValues) {
  // Published FNV-1a 64 test vectors.
  EXPECT_EQ(Fnv1a64("", 0), 0xcbf29ce484222325ULL);
  EXPECT_EQ(Fnv1a64("a", 1), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(Fnv1a64("foobar", 6), 0x85944171f73967e8ULL);
}

}  // namespace
}  // namespace rcdpr::learning
