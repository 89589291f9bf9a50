// Writes the binary seeds of the policy and checkpoint fuzzers in both input forms (fuzz_input.h):
//   make_fuzz_seeds CORPUS_DIR [POLICY_FILE...]
// CORPUS_DIR/checkpoint/tiny_run.{file,payload}: the checkpoint of TinyTd3Training after its two
// episodes; CORPUS_DIR/policy/tiny.{file,payload}: that run's actor as a policy file; and
// CORPUS_DIR/policy/<name>.{file,payload} for each POLICY_FILE (e.g. examples/policies/seed-0/tau.policy).
// tests/fuzz/corpus holds its output; .ci/fuzz runs it again so that the seeds follow the format.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>

#include "learning/common/checkpoint.h"
#include "learning/environments/pendulum_env.h"
#include "learning/off_policy/off_policy_trainer.h"
#include "tests/test_utilities/td3_training.h"

namespace {

namespace fs = std::filesystem;
using rcdpr::learning::CheckpointKind;

std::string ReadBytes(const fs::path& path) {
  std::ifstream file(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

void WriteSeeds(const fs::path& file_path, CheckpointKind kind, const fs::path& directory, const std::string& name) {
  const std::string bytes = ReadBytes(file_path);
  const std::string payload = rcdpr::learning::CheckpointPayload(bytes, kind, "make_fuzz_seeds: " + file_path.string());
  fs::create_directories(directory);
  std::ofstream(directory / (name + ".file"), std::ios::binary) << '\0' << bytes;
  std::ofstream(directory / (name + ".payload"), std::ios::binary) << '\1' << payload;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: make_fuzz_seeds CORPUS_DIR [POLICY_FILE...]\n";
    return 2;
  }
  try {
    const fs::path corpus = argv[1];
    const fs::path scratch = fs::temp_directory_path() / ("rcdpr_fuzz_seeds_" + std::to_string(::getpid()));
    fs::create_directories(scratch);
    rcdpr::learning::PendulumEnv environment;
    rcdpr::learning::OffPolicyTrainer trainer =
        rcdpr::test::MakeTd3Trainer(&environment, rcdpr::test::TinyTd3Training());
    trainer.Train();
    trainer.SaveCheckpoint((scratch / "tiny.ckpt").string());
    trainer.MakePolicy({}).Save((scratch / "tiny.policy").string());
    WriteSeeds(scratch / "tiny.ckpt", CheckpointKind::kTraining, corpus / "checkpoint", "tiny_run");
    WriteSeeds(scratch / "tiny.policy", CheckpointKind::kPolicy, corpus / "policy", "tiny");
    fs::remove_all(scratch);
    for (int i = 2; i < argc; ++i) {
      WriteSeeds(argv[i], CheckpointKind::kPolicy, corpus / "policy", fs::path(argv[i]).stem().string());
    }
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
  return 0;
}
