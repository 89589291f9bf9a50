// libFuzzer target: the training checkpoint loader, OffPolicyTrainer::LoadCheckpoint into a TD3
// trainer of the seed's shape (so that inputs get past the shape check into the agent, optimiser,
// replay buffer and metadata), OffPolicyTrainer::ReadCheckpointFields, and CheckpointMetadata::ReadFrom on the
// raw input. Every problem must be a std::runtime_error; any other exception, a crash, a hang or a
// sanitizer report is a finding. Input: see fuzz_input.h.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "learning/common/binary_reader.h"
#include "learning/common/checkpoint.h"
#include "learning/environments/pendulum_env.h"
#include "learning/off_policy/off_policy_trainer.h"
#include "tests/fuzz/fuzz_input.h"
#include "tests/fuzz/memory_file.h"
#include "tests/test_utilities/td3_training.h"

namespace {

// A load replaces the trainer's state only after the whole file checked out, and every check is
// against the trainer's fixed configuration and shapes, so one trainer serves every input alike.
rcdpr::learning::OffPolicyTrainer& Trainer() {
  static rcdpr::learning::PendulumEnv environment;
  static rcdpr::learning::OffPolicyTrainer trainer =
      rcdpr::test::MakeTd3Trainer(&environment, rcdpr::test::TinyTd3Training());
  return trainer;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const rcdpr::fuzz::MemoryFile file(rcdpr::fuzz::FileBytes(data, size, rcdpr::learning::CheckpointKind::kTraining));
  try {
    Trainer().LoadCheckpoint(file.path());
  } catch (const std::runtime_error&) {
  }
  try {
    rcdpr::learning::OffPolicyTrainer::ReadCheckpointFields(file.path());
  } catch (const std::runtime_error&) {
  }
  try {
    rcdpr::learning::BinaryReader reader(std::string(reinterpret_cast<const char*>(data), size), "fuzz");
    rcdpr::learning::CheckpointMetadata::ReadFrom(&reader);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
