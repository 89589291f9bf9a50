// libFuzzer target: the CSV reader and the recorded-inputs format of simulate --inputs
// (systems::ParseRecordedInputs), then the replay block built from what it accepts. Every problem
// must be a std::runtime_error naming the file; any other exception, a crash, a hang or a
// sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "systems/cdpr/input_replay.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const rcdpr::systems::RecordedInputs inputs = rcdpr::systems::ParseRecordedInputs(text, "fuzz.csv");
    // What the reader accepts, the block accepts (its own checks are a subset).
    const rcdpr::systems::InputReplay replay(inputs.times_s, inputs.commands);
    auto context = replay.CreateDefaultContext();
    context->SetTime(inputs.times_s[inputs.times_s.size() - 1]);
    if (!replay.GetOutputPort("tension_command").Eval(*context).allFinite()) __builtin_trap();
  } catch (const std::runtime_error&) {
  }
  return 0;
}
