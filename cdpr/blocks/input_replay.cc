#include "cdpr/blocks/input_replay.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "systems/io/csv_file.h"

namespace rcdpr::cdpr {

InputReplay::InputReplay(const Eigen::VectorXd& times_s, const Eigen::MatrixXd& commands)
    : systems::LeafSystem("input_replay"), times_s_(times_s), commands_(commands) {
  if (commands.cols() != 8 || commands.rows() != times_s.size() || times_s.size() == 0) {
    throw std::invalid_argument("InputReplay: needs one row of 8 commands per time, got " +
                                std::to_string(commands.rows()) + " x " + std::to_string(commands.cols()) + " for " +
                                std::to_string(times_s.size()) + " times");
  }
  for (Eigen::Index k = 1; k < times_s.size(); ++k) {
    if (!(times_s[k] > times_s[k - 1])) {
      throw std::invalid_argument("InputReplay: times must increase strictly, but row " + std::to_string(k) +
                                  " has t = " + std::to_string(times_s[k]) + " after " +
                                  std::to_string(times_s[k - 1]));
    }
  }
  const int row_group = DeclareDiscreteState(1);
  const auto set_row = [this](const systems::Context& context, Eigen::Ref<Eigen::VectorXd> next) {
    SetRowFromTime(context, next);
  };
  DeclareInitializationDiscreteUpdate(row_group, set_row);
  // Right after the crossing t is at or past times[k + 1], so the row at t is the next one (or a
  // later one, should the crossing step over several).
  DeclareWitnessFunction(
      "next_row", systems::WitnessDirection::kPositiveGoing,
      [this](const systems::Context& context) {
        const int row = HeldRow(context);
        return row + 1 < times_s_.size() ? context.get_time() - times_s_[row + 1] : -1.0;
      },
      row_group, set_row);
  DeclareVectorOutputPort(
      "tension_command", 4,
      [this](const systems::Context& context, Eigen::Ref<Eigen::VectorXd> y) {
        y = commands_.row(HeldRow(context)).head<4>().transpose();
      },
      systems::Prerequisites::DiscreteState());
  DeclareVectorOutputPort(
      "slider_command", 4,
      [this](const systems::Context& context, Eigen::Ref<Eigen::VectorXd> y) {
        y = commands_.row(HeldRow(context)).tail<4>().transpose();
      },
      systems::Prerequisites::DiscreteState());
}

int InputReplay::HeldRow(const systems::Context& context) const {
  return static_cast<int>(context.get_discrete_state(0)[0]);
}

void InputReplay::SetRowFromTime(const systems::Context& context, Eigen::Ref<Eigen::VectorXd> next) const {
  next[0] = RowAt(context.get_time());
}

int InputReplay::RowAt(double time_s) const {
  const double* begin = times_s_.data();
  const double* end = begin + times_s_.size();
  const double* after = std::upper_bound(begin, end, time_s);
  return std::max(0, static_cast<int>(after - begin) - 1);
}

namespace {

const std::vector<std::string> kColumns = {"t", "tau1", "tau2", "tau3", "tau4", "ls1", "ls2", "ls3", "ls4"};

RecordedInputs FromTable(const systems::CsvTable& table, const std::string& path) {
  RecordedInputs inputs;
  inputs.times_s = table.rows.col(table.Column("t"));
  inputs.commands.resize(table.rows.rows(), 8);
  for (int c = 0; c < 8; ++c) inputs.commands.col(c) = table.rows.col(table.Column(kColumns[c + 1]));
  inputs.line_numbers = table.line_numbers;
  const Eigen::VectorXd& times = inputs.times_s;
  const auto at = [&](Eigen::Index row) { return path + ":" + std::to_string(table.line_numbers[row]); };
  for (Eigen::Index k = 0; k < times.size(); ++k) {
    if (k > 0 && !(times[k] > times[k - 1])) {
      throw std::runtime_error(at(k) + ": t = " + systems::FormatShortest(times[k]) +
                               " s does not come after t = " + systems::FormatShortest(times[k - 1]) + " s of line " +
                               std::to_string(table.line_numbers[k - 1]) + " (times must increase)");
    }
    if (times[k] > kLongestReplay_s) {
      throw std::runtime_error(at(k) + ": t = " + systems::FormatShortest(times[k]) +
                               " s is beyond the longest replay, " + systems::FormatShortest(kLongestReplay_s) + " s");
    }
  }
  if (!(times[times.size() - 1] > 0.0)) throw std::runtime_error(path + ": the inputs must reach a time t > 0 s");
  return inputs;
}

}  // namespace

RecordedInputs ReadRecordedInputs(const std::string& path) { return FromTable(systems::ReadCsv(path, kColumns), path); }

RecordedInputs ParseRecordedInputs(const std::string& text, const std::string& path) {
  return FromTable(systems::ParseCsv(text, path, kColumns), path);
}

}  // namespace rcdpr::cdpr
