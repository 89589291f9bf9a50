#include "systems/cdpr/input_replay.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace rcdpr::systems {

InputReplay::InputReplay(const Eigen::VectorXd& times_s, const Eigen::MatrixXd& commands)
    : LeafSystem("input_replay"), times_s_(times_s), commands_(commands) {
  if (commands.cols() != 8 || commands.rows() != times_s.size() || times_s.size() == 0) {
    throw std::invalid_argument("InputReplay: needs one row of 8 commands per time, got " +
                                std::to_string(commands.rows()) + " x " + std::to_string(commands.cols()) + " for " +
                                std::to_string(times_s.size()) + " times");
  }
  for (Eigen::Index k = 1; k < times_s.size(); ++k) {
    if (!(times_s[k] > times_s[k - 1])) {
      throw std::invalid_argument("InputReplay: times must increase strictly, but row " + std::to_string(k) +
                                  " has t = " + std::to_string(times_s[k]) + " after " + std::to_string(times_s[k - 1]));
    }
  }
  DeclareVectorOutputPort(
      "tension_command", 4,
      [this](const Context& context, Eigen::Ref<Eigen::VectorXd> y) {
        y = commands_.row(RowAt(context.get_time())).head<4>().transpose();
      },
      Prerequisites::Time());
  DeclareVectorOutputPort(
      "slider_command", 4,
      [this](const Context& context, Eigen::Ref<Eigen::VectorXd> y) {
        y = commands_.row(RowAt(context.get_time())).tail<4>().transpose();
      },
      Prerequisites::Time());
}

int InputReplay::RowAt(double time_s) const {
  const double* begin = times_s_.data();
  const double* end = begin + times_s_.size();
  const double* after = std::upper_bound(begin, end, time_s);
  return std::max(0, static_cast<int>(after - begin) - 1);
}

}  // namespace rcdpr::systems
