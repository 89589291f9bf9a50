#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "systems/framework/leaf_system.h"

namespace rcdpr::cdpr {

// Replays recorded actuator commands with a zero-order hold: row k of `commands` (tau1..tau4,
// ls1..ls4) holds from times[k] to times[k + 1], the last row after its time (the first also
// before its time). The combined controller block of `rcdpr simulate --controller open-loop`.
// Ports: outputs "tension_command" (4, N) and "slider_command" (4, m), reading the state only.
// State: discrete group 0, the row k held. Simulator::Initialize sets it from the start time; a
// positive-going witness t - times[k + 1] advances it, so the simulator ends a step at each
// switch, whatever its step grid (the file's times need not fall on it), and the integrator
// restarts from the switch.
class InputReplay final : public systems::LeafSystem {
 public:
  // Throws std::invalid_argument unless times increase strictly and commands has 8 columns.
  InputReplay(const Eigen::VectorXd& times_s, const Eigen::MatrixXd& commands);

 private:
  int RowAt(double time_s) const;
  int HeldRow(const systems::Context& context) const;
  void SetRowFromTime(const systems::Context& context, Eigen::Ref<Eigen::VectorXd> next) const;

  Eigen::VectorXd times_s_;
  Eigen::MatrixXd commands_;
};

// Recorded actuator commands as `rcdpr simulate --controller open-loop --inputs FILE.csv` reads
// them: a CSV file with columns t, tau1..tau4, ls1..ls4 (others are ignored), one row per time.
struct RecordedInputs {
  Eigen::VectorXd times_s;
  Eigen::MatrixXd commands;       // tau1..tau4, ls1..ls4 per row
  std::vector<int> line_numbers;  // the file line of each row
};

// A replay lasts at most this long: references are about 5 s, and an hour's log (100 samples/s
// of 33 numbers) would take 95 MB; checked before anything is allocated for the replay.
inline constexpr double kLongestReplay_s = 600.0;

// Reads recorded inputs (ReadCsv's checks, then: times that increase strictly, the last within
// kLongestReplay_s and after 0); errors are std::runtime_error naming the file and line.
RecordedInputs ReadRecordedInputs(const std::string& path);
RecordedInputs ParseRecordedInputs(const std::string& text, const std::string& path);

}  // namespace rcdpr::cdpr
