// libFuzzer target: the policy loader, ActorPolicy::Load (checkpoint file layer, action bounds,
// network, metadata), then one action of a policy that loads. Every problem must be a
// std::runtime_error naming the file; any other exception, a crash, a hang or a sanitizer report
// is a finding. Input: see fuzz_input.h.
#include <cstddef>
#include <cstdint>
#include <stdexcept>

#include <Eigen/Core>

#include "learning/networks/actor_policy.h"
#include "tests/fuzz/fuzz_input.h"
#include "tests/fuzz/memory_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const rcdpr::fuzz::MemoryFile file(rcdpr::fuzz::FileBytes(data, size, rcdpr::learning::CheckpointKind::kPolicy));
  try {
    rcdpr::learning::ActorPolicy policy = rcdpr::learning::ActorPolicy::Load(file.path());
    const Eigen::VectorXf observation = Eigen::VectorXf::Zero(policy.observation_size());
    Eigen::VectorXf action(policy.action_size());
    policy.CalcAction(observation, action);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
