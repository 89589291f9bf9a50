// libFuzzer target: the CSV reader and the recorded-inputs format of simulate --inputs
// (systems::ParseRecordedInputs), then the replay block built from what it accepts and simulated
// past its last time (each row switched by its witness). Every problem must be a
// std::runtime_error naming the file; any other exception, a crash, a hang, a sanitizer report or
// a replay that does not end on the last row is a finding.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "cdpr/blocks/input_replay.h"
#include "systems/analysis/simulator.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const rcdpr::cdpr::RecordedInputs inputs = rcdpr::cdpr::ParseRecordedInputs(text, "fuzz.csv");
    // What the reader accepts, the block accepts (its own checks are a subset).
    const rcdpr::cdpr::InputReplay replay(inputs.times_s, inputs.commands);
    rcdpr::systems::Simulator simulator(replay);
    const Eigen::Index last = inputs.times_s.size() - 1;
    simulator.AdvanceTo(inputs.times_s[last] + 1.0);
    const Eigen::VectorXd& tensions = replay.GetOutputPort("tension_command").Eval(simulator.get_context());
    if (tensions != inputs.commands.row(last).head<4>().transpose()) __builtin_trap();
  } catch (const std::runtime_error&) {
  }
  return 0;
}
